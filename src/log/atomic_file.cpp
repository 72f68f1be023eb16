/// @file
/// AtomicFile: temporary + rename (POSIX rename replaces the target atomically).
#include "auvlos/sim/log/atomic_file.hpp"

#include <cstdio>
#include <stdexcept>

namespace auvlos::sim {

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  out_.open(tempPath(), std::ios::binary | std::ios::trunc);
  if (!out_) {
    throw std::runtime_error("cannot create " + tempPath());
  }
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::commit() {
  if (done_) {
    throw std::runtime_error("commit of a closed file " + path_);
  }
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail()) {
    discard();
    throw std::runtime_error("writing " + tempPath() + " failed");
  }
  if (std::rename(tempPath().c_str(), path_.c_str()) != 0) {
    discard();
    throw std::runtime_error("cannot rename " + tempPath() + " to " + path_);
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
  std::remove(tempPath().c_str());
}

}  // namespace auvlos::sim
