/// @file
/// The output folder of a tool run: created with its parents, then locked for the run, so a
/// second run into the same folder is refused instead of interleaving its files.
#pragma once

#include <stdexcept>
#include <string>

namespace auvlos::sim {

/// Raised when an output cannot be created, locked or written; `what()` is the complete,
/// user-facing message (the tools exit with kExitOutputError).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `mkdir -p dir`. @throws OutputError naming the part that is not a folder or cannot be made
void makeDirs(const std::string& dir);

/// An exclusive advisory lock (flock) on an output folder, held for the object's lifetime
/// and released by the kernel when the process ends, however it ends.
class OutputLock {
 public:
  /// Create `dir` (with its parents) and lock it.
  /// @throws OutputError when it cannot be made, or another run holds the lock
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_{-1};  ///< the folder, opened read-only, holding the lock
};

}  // namespace auvlos::sim
