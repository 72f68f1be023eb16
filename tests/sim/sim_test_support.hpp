// Helpers shared by the simulator tests: the source tree, whole files, and running an app.
#pragma once

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <fcntl.h>
#include <filesystem>
#include <spawn.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX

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
  std::filesystem::remove_all(dir);
  REQUIRE(std::filesystem::create_directories(dir));
  return dir;
}

/// What a command printed and its exit code (-1 when it did not exit normally).
struct CommandRun {
  int exit_code{-1};
  std::string out;
  std::string err;
};

/// Runs `argv` (argv[0] an absolute path) without a shell, in the folder `cwd` (unless it is
/// empty), with its stdout and stderr captured in temporary files named after `stem`: every
/// argument reaches the program byte for byte.
inline CommandRun runArgs(const std::vector<std::string>& argv, const std::string& stem, const std::string& cwd = "") {
  const std::string base = "/tmp/" + stem + "_" + std::to_string(::getpid());
  posix_spawn_file_actions_t actions;
  REQUIRE(::posix_spawn_file_actions_init(&actions) == 0);
  ::posix_spawn_file_actions_addopen(&actions, 1, (base + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::posix_spawn_file_actions_addopen(&actions, 2, (base + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (!cwd.empty()) {
    ::posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  }
  std::vector<char*> args;
  for (const std::string& a : argv) {
    args.push_back(const_cast<char*>(a.c_str()));
  }
  args.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  REQUIRE(spawned == 0);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  CommandRun r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readAll(base + ".out");
  r.err = readAll(base + ".err");
  std::remove((base + ".out").c_str());
  std::remove((base + ".err").c_str());
  return r;
}

/// Runs `command`, split at blanks into the program and its arguments (no quoting: each
/// word arrives as it is written), like runArgs.
inline CommandRun runCaptured(const std::string& command, const std::string& stem) {
  std::vector<std::string> argv;
  std::istringstream words(command);
  for (std::string w; words >> w;) {
    argv.push_back(w);
  }
  return runArgs(argv, stem);
}

}  // namespace sim_test
