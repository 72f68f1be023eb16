/// @file
/// What every auvlos tool's `main` shares: one-line error messages, and the catch-all that
/// turns any exception escaping the tool into one such line and the documented exit code.
#pragma once

#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "auvlos/sim/log/safe_name.hpp"
#include "exit_codes.hpp"

namespace auvlos::sim {

/// Longest error message printed [bytes]; longer ones are cut with "...".
inline constexpr std::size_t kMaxMessageBytes = 2000;

/// Print `message` as one line on stderr, prefixed with `tool: ` unless it is empty.
inline void printError(const char* tool, const std::string& message) {
  std::cerr << (tool != nullptr && tool[0] != '\0' ? std::string(tool) + ": " : std::string())
            << printable(message, kMaxMessageBytes) << '\n';
}

/// Call `body()` (returning the exit code); anything it throws is printed as one line and
/// exits with kExitOutputError: the tool could not do its job (out of memory, a system error).
template <class Body>
int guardedMain(const char* tool, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::bad_alloc&) {
    printError(tool, "out of memory");
  } catch (const std::exception& e) {
    printError(tool, e.what());
  } catch (...) {
    printError(tool, "unexpected error");
  }
  return kExitOutputError;
}

}  // namespace auvlos::sim
