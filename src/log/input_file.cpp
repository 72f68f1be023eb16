/// @file
/// Size-limited whole-file reads with messages that name what failed.
#include "auvlos/sim/log/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "auvlos/sim/log/safe_name.hpp"

namespace auvlos::sim {
namespace {

/// Closes a descriptor on every way out.
struct Fd {
  int fd{-1};
  ~Fd() {
    if (fd >= 0) {
      ::close(fd);
    }
  }
};

}  // namespace

std::string sizeText(std::size_t bytes) {
  constexpr std::size_t kKiB = 1024;
  if (bytes % (kKiB * kKiB) == 0) {
    return std::to_string(bytes / (kKiB * kKiB)) + " MiB";
  }
  if (bytes % kKiB == 0) {
    return std::to_string(bytes / kKiB) + " KiB";
  }
  return std::to_string(bytes) + " bytes";
}

std::string readInputFile(const std::string& path, std::size_t max_bytes, const char* what) {
  const std::string shown = printable(path);
  Fd f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (f.fd < 0) {
    throw InputFileError(shown + ": cannot open the " + what + ": " + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) {
    throw InputFileError(shown + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) {
    throw InputFileError(shown + ": is a folder, not a " + what);
  }
  const std::string limit = "larger than the " + sizeText(max_bytes) + " limit of a " + what;
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > max_bytes) {
    throw InputFileError(shown + ": " + limit + " (" + std::to_string(st.st_size) + " bytes)");
  }
  std::string text;
  char buf[65536];
  for (;;) {
    const ssize_t n = ::read(f.fd, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      throw InputFileError(shown + ": cannot read the " + what + ": " + std::strerror(errno));
    }
    if (n == 0) {
      return text;
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes) {
      throw InputFileError(shown + ": " + limit);  // a pipe or a file that grew
    }
    text.append(buf, static_cast<std::size_t>(n));
  }
}

}  // namespace auvlos::sim
