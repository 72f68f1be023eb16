/// @file
/// The exit codes every auvlos tool uses (docs/exit-codes.md). Mission outcomes (0, 1) are
/// kept apart from refusals of the input (2) and failures to write the output (3).
#pragma once

namespace auvlos::sim {

inline constexpr int kExitCompleted = 0;   ///< the mission (or the tool's job) completed
inline constexpr int kExitMissionFailed = 1;  ///< a mission outcome other than completed, or interrupted
inline constexpr int kExitBadInput = 2;    ///< command line, scenario or input file refused; no output touched
inline constexpr int kExitOutputError = 3;  ///< the output could not be written (folder, lock, disk, memory)

}  // namespace auvlos::sim
