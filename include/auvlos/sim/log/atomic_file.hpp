/// @file
/// A file that appears complete or not at all: written to `<path>.tmp`, renamed over
/// `<path>` by `commit()`. Destroyed without `commit()` (an exception, an interrupted or
/// failed run), it removes the temporary and leaves any earlier `<path>` untouched.
#pragma once

#include <fstream>
#include <string>

namespace auvlos::sim {

class AtomicFile {
 public:
  /// Open `<path>.tmp` for writing (truncating a stale one).
  /// @throws std::runtime_error when the temporary cannot be created
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to (the temporary).
  std::ofstream& stream() { return out_; }
  /// Flush, close and rename the temporary over the final path.
  /// @throws std::runtime_error when writing or renaming failed (the temporary is removed)
  void commit();
  /// Close and remove the temporary; the final path is not touched.
  void discard() noexcept;

  const std::string& path() const { return path_; }
  std::string tempPath() const { return path_ + ".tmp"; }

 private:
  std::string path_;       ///< final path
  std::ofstream out_;      ///< the temporary
  bool done_{false};       ///< committed or discarded
};

}  // namespace auvlos::sim
