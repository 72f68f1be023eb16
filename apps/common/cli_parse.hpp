/// @file
/// The command-line handling the host tools share (CLI11): --help exits 0, anything CLI11
/// refuses is one line and exit code 2, and output paths are checked before use.
#pragma once

#include <cstdlib>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "auvlos/sim/log/safe_name.hpp"
#include "exit_codes.hpp"
#include "tool_main.hpp"

namespace auvlos::apps {

/// Bad command line: one line on stderr, exit code 2.
[[noreturn]] inline void usageError(const char* tool, const std::string& what) {
  sim::printError(tool, what + " (see --help)");
  std::exit(sim::kExitBadInput);
}

/// `app.parse(args)` (CLI11 order: last argument first); --help prints and exits 0.
inline void parseOrExit(CLI::App& app, std::vector<std::string>& args, const char* tool) {
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help
      std::exit(app.exit(e));
    }
    usageError(tool, e.what());
  }
}

/// argv[first..argc) in the order CLI11 takes them.
inline std::vector<std::string> argsOf(int argc, char** argv, int first = 1) {
  std::vector<std::string> args;
  for (int i = argc - 1; i >= first; --i) {
    args.emplace_back(argv[i]);
  }
  return args;
}

/// An option's path that must be usable (no control characters, valid UTF-8); else exit 2.
inline void requireUsablePath(const char* tool, const char* option, const std::string& path) {
  if (const std::string problem = sim::pathProblem(path); !path.empty() && !problem.empty()) {
    usageError(tool, std::string(option) + " '" + path + "' " + problem);
  }
}

}  // namespace auvlos::apps
