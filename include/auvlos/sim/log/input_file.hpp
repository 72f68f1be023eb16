/// @file
/// Reading an input file whole, with a size limit checked before anything is parsed, and a
/// message that says what failed (missing, a folder, unreadable, too large).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace auvlos::sim {

/// Raised when an input file cannot be read; `what()` is the complete, user-facing message.
class InputFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The bytes of the file at `path`, at most `max_bytes` of them.
/// @param what the kind of file for messages, e.g. "scenario file"
/// @throws InputFileError "PATH: cannot open the scenario file: No such file or directory",
///         "PATH: is a folder, not a scenario file", "PATH: larger than the 256 KiB limit
///         of a scenario file", "PATH: read error: ..."
std::string readInputFile(const std::string& path, std::size_t max_bytes, const char* what);

/// "256 KiB", "512 MiB": a byte count as messages and docs give it.
std::string sizeText(std::size_t bytes);

}  // namespace auvlos::sim
