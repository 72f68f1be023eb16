/// @file
/// Checks that turn a bad value into the simulator's exception (internal to auvlos::sim;
/// its edges throw, the core it wraps returns a Status).
#pragma once

#include <stdexcept>
#include <string>

#include "auvlos/status.hpp"

namespace auvlos::sim::detail {

/// Throws std::invalid_argument "<owner>.<field> <rule>" unless `ok`.
inline void requireParam(bool ok, const char* owner, const char* field, const char* rule) {
  if (!ok) {
    throw std::invalid_argument(std::string(owner) + "." + field + " " + rule);
  }
}

/// Throws std::invalid_argument "<what>: <status>" unless `s` is kOk.
inline void requireOk(Status s, const char* what) {
  if (s != Status::kOk) {
    throw std::invalid_argument(std::string(what) + ": " + toString(s));
  }
}

}  // namespace auvlos::sim::detail
