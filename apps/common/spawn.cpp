/// @file
/// posix_spawn + waitpid: helper programs started with an argument vector, never a shell.
#include "spawn.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>

extern char** environ;  // NOLINT(readability-redundant-declaration): POSIX, not declared by spawn.h everywhere

namespace auvlos::sim {

int runProgram(const std::vector<std::string>& argv) {
  if (argv.empty() || argv.front().empty() || argv.front()[0] != '/') {
    return -1;
  }
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) {
    args.push_back(const_cast<char*>(a.c_str()));  // posix_spawn does not modify them
  }
  args.push_back(nullptr);
  pid_t pid = 0;
  if (::posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), environ) != 0) {
    return -1;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      return -1;
    }
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace auvlos::sim
