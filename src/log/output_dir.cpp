/// @file
/// Output folders: mkdir -p with clear messages, and an flock(2) on the folder itself.
#include "auvlos/sim/log/output_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "auvlos/sim/log/safe_name.hpp"

namespace auvlos::sim {

void makeDirs(const std::string& dir) {
  if (const std::string problem = pathProblem(dir); !problem.empty()) {
    throw OutputError("output folder '" + printable(dir) + "' " + problem);
  }
  for (std::size_t at = 1; at <= dir.size(); ++at) {
    if (at != dir.size() && dir[at] != '/') {
      continue;
    }
    const std::string part = dir.substr(0, at);
    if (::mkdir(part.c_str(), 0755) == 0) {
      continue;
    }
    const int mkdir_errno = errno;
    struct stat st {};
    if (::stat(part.c_str(), &st) != 0) {
      throw OutputError("cannot create the output folder " + printable(part) + ": " + std::strerror(mkdir_errno));
    }
    if (!S_ISDIR(st.st_mode)) {
      throw OutputError("cannot create the output folder " + printable(dir) + ": " + printable(part) +
                        " is a file, not a folder");
    }
  }
}

OutputLock::OutputLock(const std::string& dir) {
  makeDirs(dir);
  fd_ = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd_ < 0) {
    throw OutputError("cannot open the output folder " + printable(dir) + ": " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int lock_errno = errno;
    ::close(fd_);
    fd_ = -1;
    if (lock_errno == EWOULDBLOCK) {
      throw OutputError("the output folder " + printable(dir) +
                        " is in use by another run (locked); wait for it or choose another folder");
    }
    throw OutputError("cannot lock the output folder " + printable(dir) + ": " + std::strerror(lock_errno));
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) {
    ::close(fd_);  // closing the last descriptor releases the lock
  }
}

}  // namespace auvlos::sim
