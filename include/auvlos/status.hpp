/// @file
/// The one error channel of the core: `Status` values, never exceptions or NaN.
#pragma once

#include <cstdint>

namespace auvlos {

/// Outcome of a core call. Returned by setters and carried in every output struct.
/// When an update reports anything but `kOk`/`kFinished`, its output holds the last
/// valid command (finite), so a caller that ignores the status still steers sanely.
enum class Status : std::uint8_t {
  kOk = 0,               ///< valid result
  kNonFiniteInput,       ///< an input was NaN or infinite; output held
  kInvalidParameter,     ///< a parameter is out of its documented range; nothing changed
  kDegenerateSegment,    ///< two waypoints closer than the minimum segment length
  kCapacityExceeded,     ///< a fixed-capacity container is full; nothing changed
  kPathTooShort,         ///< following needs at least two waypoints
  kFinished,             ///< the last waypoint has been reached; output holds the final leg
  kLocalMinimum,         ///< a potential-field local minimum away from the goal
  kNoProgress,           ///< an iteration stopped making progress
  kNotConverged,         ///< an iterative solver did not converge within its budget
  kNotInitialized,       ///< the object has no valid parameters or path yet
  kIndexOutOfRange,      ///< an index beyond the current size
  kFeatureNotBuilt,      ///< the parameters select a stage this build's feature set leaves out
                         ///< (features.hpp); nothing changed
};

/// Short, stable, human-readable name of a status (for logs and error messages).
constexpr const char* toString(Status s) noexcept {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNonFiniteInput: return "non_finite_input";
    case Status::kInvalidParameter: return "invalid_parameter";
    case Status::kDegenerateSegment: return "degenerate_segment";
    case Status::kCapacityExceeded: return "capacity_exceeded";
    case Status::kPathTooShort: return "path_too_short";
    case Status::kFinished: return "finished";
    case Status::kLocalMinimum: return "local_minimum";
    case Status::kNoProgress: return "no_progress";
    case Status::kNotConverged: return "not_converged";
    case Status::kNotInitialized: return "not_initialized";
    case Status::kIndexOutOfRange: return "index_out_of_range";
    case Status::kFeatureNotBuilt: return "feature_not_built";
  }
  return "unknown";
}

/// True for statuses after which the output is a fresh, valid result.
constexpr bool isValid(Status s) noexcept { return s == Status::kOk || s == Status::kFinished; }

}  // namespace auvlos
