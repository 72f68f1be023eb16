/// @file
/// The plot scripts of the host tools, found relative to the running tool: next to its
/// executable in a build tree (the build copies them there), in <prefix>/share/auvlos/ for a
/// tool installed in <prefix>/bin/. The source tree is never consulted, so a tool moved with
/// its install prefix, or run from another directory, finds its own scripts.
#pragma once

#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

#include "spawn.hpp"
#include "tool_main.hpp"

namespace auvlos::apps {

/// Debian's interpreter, which has matplotlib (cmake/deps.sh plots).
inline constexpr const char* kPlotPython = "/usr/bin/python3";

/// The script `name` of the running tool, or "" when there is none.
inline std::string findPlotScript(const std::string& name) {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    return {};
  }
  const std::filesystem::path dir = exe.parent_path();
  for (const auto& candidate : {dir / name, dir.parent_path() / "share" / "auvlos" / name}) {
    if (std::filesystem::is_regular_file(candidate, ec)) {
      return candidate.string();
    }
  }
  return {};
}

/// Run `/usr/bin/python3 SCRIPT [OPTIONS...] OUT_DIR` (no shell); a missing script or
/// interpreter is a note (on the line `what`, e.g. "plots"), a failing script one error line
/// naming `what_is_complete`.
inline void runPlotScript(const char* tool, const std::string& name, const std::string& out_dir, bool quiet,
                          const std::string& what_is_complete, const std::string& what = "plots",
                          const std::vector<std::string>& options = {}) {
  const std::string script = findPlotScript(name);
  std::error_code ec;
  if (script.empty() || !std::filesystem::exists(kPlotPython, ec)) {
    if (!quiet) {
      std::cout << what << std::string(what.size() < 16 ? 16 - what.size() : 1, ' ') << "skipped (no " << kPlotPython
                << " or no " << name << " beside " << tool << " or in ../share/auvlos)\n";
    }
    return;
  }
  const std::string folder = out_dir[0] == '-' ? "./" + out_dir : out_dir;  // never read as an option
  std::vector<std::string> argv{kPlotPython, script};
  argv.insert(argv.end(), options.begin(), options.end());
  argv.push_back(folder);
  if (sim::runProgram(argv) != 0) {
    sim::printError(tool, "the " + (what == "plots" ? std::string("plot") : what) + " script failed (" +
                              what_is_complete + " complete)");
  }
}

/// Write the run's or campaign's page view.html (apps/view/auvview.py): a missing library is a
/// note, not an error.
inline void runViewScript(const char* tool, const std::string& out_dir, bool quiet, const std::string& what_is_complete) {
  std::vector<std::string> options{"--skip-missing-libraries"};
  if (quiet) {
    options.emplace_back("--quiet");
  }
  runPlotScript(tool, "auvview.py", out_dir, quiet, what_is_complete, "view", options);
}

}  // namespace auvlos::apps
