/// @file
/// AtomicFile: a unique temporary (mkstemp) beside the target + rename (POSIX rename replaces
/// the target atomically).
#include "auvlos/sim/log/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "auvlos/sim/log/output_dir.hpp"
#include "auvlos/sim/log/safe_name.hpp"

namespace auvlos::sim {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (const std::string problem = pathProblem(path_); !problem.empty()) {
    throw OutputError("output file '" + printable(path_) + "' " + problem);
  }
  std::vector<char> name(path_.begin(), path_.end());
  for (const char c : std::string(".tmp.XXXXXX")) {
    name.push_back(c);
  }
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) {
    throw OutputError("cannot create a temporary file beside " + printable(path_) + ": " + std::strerror(errno));
  }
  temp_path_ = name.data();
  // mkstemp makes the file 0600; the finished file gets the permissions of a plain create.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  const int chmod_result = ::fchmod(fd, 0666 & ~mask);
  ::close(fd);
  out_.open(temp_path_, std::ios::binary | std::ios::trunc);
  if (chmod_result != 0 || !out_) {
    discard();
    throw OutputError("cannot create " + printable(temp_path_));
  }
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::commit() {
  if (done_) {
    throw OutputError("commit of a closed file " + printable(path_));
  }
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) {
    discard();
    throw OutputError("writing " + printable(path_) + " failed (disk full?); the earlier file is kept");
  }
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const int rename_errno = errno;
    discard();
    throw OutputError("cannot replace " + printable(path_) + ": " + std::strerror(rename_errno));
  }
  done_ = true;
}

void AtomicFile::discard() noexcept {
  if (done_) {
    return;
  }
  done_ = true;
  if (out_.is_open()) {
    out_.close();
  }
  if (!temp_path_.empty()) {
    std::remove(temp_path_.c_str());
  }
}

}  // namespace auvlos::sim
