// Helpers shared by the simulator tests: the source tree, whole files, and running an app.
#pragma once

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace sim_test {

/// The repository root (AUVLOS_SOURCE_DIR, set by ctest).
inline std::string sourceDir() {
  const char* dir = std::getenv("AUVLOS_SOURCE_DIR");
  REQUIRE(dir != nullptr);
  return dir;
}

/// The whole file as bytes ("" when it cannot be read).
inline std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// An empty folder /tmp/<stem>_<pid>, made afresh.
inline std::string freshDir(const std::string& stem) {
  const std::string dir = "/tmp/" + stem + "_" + std::to_string(::getpid());
  REQUIRE(std::system(("rm -rf '" + dir + "' && mkdir -p '" + dir + "'").c_str()) == 0);
  return dir;
}

/// What a command printed and its exit code (-1 when it did not exit normally).
struct CommandRun {
  int exit_code{-1};
  std::string out;
  std::string err;
};

/// Runs `command` through the shell with its stdout and stderr captured in temporary files
/// named after `stem` and this process.
inline CommandRun runCaptured(const std::string& command, const std::string& stem) {
  const std::string base = "/tmp/" + stem + "_" + std::to_string(::getpid());
  const int status = std::system((command + " > " + base + ".out 2> " + base + ".err").c_str());
  CommandRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readAll(base + ".out");
  r.err = readAll(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

}  // namespace sim_test
