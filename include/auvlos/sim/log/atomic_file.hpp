/// @file
/// A file that appears complete or not at all: written to a temporary of its own in the same
/// folder, `<path>.tmp.XXXXXX` (mkstemp: unique, so two writers never share one), renamed
/// over `<path>` by `commit()`. Destroyed without `commit()` (an exception, an interrupted or
/// failed run), it removes the temporary and leaves any earlier `<path>` untouched.
#pragma once

#include <fstream>
#include <string>

namespace auvlos::sim {

class AtomicFile {
 public:
  /// Create a fresh temporary `<path>.tmp.XXXXXX` for writing.
  /// @throws OutputError (a std::runtime_error) when the temporary cannot be created
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to (the temporary).
  std::ofstream& stream() { return out_; }
  /// Flush, close and rename the temporary over the final path.
  /// @throws OutputError when writing or renaming failed (the temporary is removed)
  void commit();
  /// Close and remove the temporary; the final path is not touched.
  void discard() noexcept;

  const std::string& path() const { return path_; }
  /// The temporary being written (empty once it could not be created).
  const std::string& tempPath() const { return temp_path_; }

 private:
  std::string path_;       ///< final path
  std::string temp_path_;  ///< the unique temporary beside it
  std::ofstream out_;      ///< the temporary
  bool done_{false};       ///< committed or discarded
};

}  // namespace auvlos::sim
