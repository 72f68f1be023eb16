/// @file
/// UTF-8 and file-name checks, one-line printing of untrusted text.
#include "auvlos/sim/log/safe_name.hpp"

#include <cstdio>

namespace auvlos::sim {
namespace {

/// Length of the valid UTF-8 sequence starting at `at`, 0 when it is not one (RFC 3629).
std::size_t utf8Length(const std::string& s, std::size_t at) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(s[i]); };
  const unsigned char c = byte(at);
  if (c < 0x80) {
    return 1;
  }
  std::size_t len = 0;
  unsigned lo = 0x80;  // bounds of the second byte
  unsigned hi = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    len = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    len = 3;
    lo = c == 0xE0 ? 0xA0 : 0x80;  // no overlong forms
    hi = c == 0xED ? 0x9F : 0xBF;  // no surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    len = 4;
    lo = c == 0xF0 ? 0x90 : 0x80;
    hi = c == 0xF4 ? 0x8F : 0xBF;  // at most U+10FFFF
  } else {
    return 0;
  }
  if (at + len > s.size() || byte(at + 1) < lo || byte(at + 1) > hi) {
    return 0;
  }
  for (std::size_t i = 2; i < len; ++i) {
    if (byte(at + i) < 0x80 || byte(at + i) > 0xBF) {
      return 0;
    }
  }
  return len;
}

std::string hexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(c));
  return buf;
}

std::string controlProblem(const std::string& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == 0) {
      return "contains a NUL byte at byte " + std::to_string(i);
    }
    if (c < 0x20 || c == 0x7F) {
      return "contains a control character (" + hexByte(c) + ") at byte " + std::to_string(i);
    }
  }
  return utf8Problem(s);
}

}  // namespace

std::string utf8Problem(const std::string& text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t len = utf8Length(text, i);
    if (len == 0) {
      return "is not valid UTF-8 (byte " + std::to_string(i) + " is " + hexByte(static_cast<unsigned char>(text[i])) +
             ")";
    }
    i += len;
  }
  return "";
}

std::string fileNameProblem(const std::string& name) {
  if (name.empty()) {
    return "is empty";
  }
  if (name == "." || name == "..") {
    return "is '" + name + "', which names a folder, not a file";
  }
  const auto slash = name.find('/');
  if (slash != std::string::npos) {
    return "contains a path separator '/' at byte " + std::to_string(slash);
  }
  return controlProblem(name);
}

std::string pathProblem(const std::string& path) {
  if (path.empty()) {
    return "is empty";
  }
  return controlProblem(path);
}

std::string printable(const std::string& text, std::size_t max_bytes) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (out.size() >= max_bytes) {
      return out + "...";
    }
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t len = utf8Length(text, i);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (len == 0 || c < 0x20 || c == 0x7F) {
      out += hexByte(c);
    } else {
      out.append(text, i, len);
      i += len;
      continue;
    }
    ++i;
  }
  return out;
}

}  // namespace auvlos::sim
