/// @file
/// Starting a helper program (the plot scripts) without a shell: the program and each
/// argument are passed as they are, so no text in them is ever interpreted.
#pragma once

#include <string>
#include <vector>

namespace auvlos::sim {

/// Run `argv[0]` (an absolute path; PATH is not searched) with the arguments `argv`, wait
/// for it, and return its exit code; -1 when it could not be started or did not exit
/// normally (killed by a signal).
int runProgram(const std::vector<std::string>& argv);

}  // namespace auvlos::sim
