/// @file
/// Shared pieces of the path vector fields (`line_field.hpp`, `orbit_field.hpp`):
/// the output struct and the vertical LOS on depth that makes them 3-D.
///
/// Vertical LOS on depth (decoupled form; T. I. Fossen, "Handbook of Marine Craft
/// Hydrodynamics and Motion Control", 2nd ed., Wiley 2021):
///   theta_d = atan2(z - z_d, Delta_v), limited to +-theta_max.
/// Sign check in NED (z down, theta > 0 nose up): a vehicle below the desired depth has
/// z - z_d > 0, so theta_d > 0 and it climbs; above it, theta_d < 0 and it dives.
#pragma once

#include <cmath>

#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Vertical guidance of a path field: LOS on depth.
template <class T>
struct VerticalLosParams {
  T lookahead_m{T(10)};                       ///< Delta_v, finite and > 0 [m]
  T max_pitch_rad{kPi<T> / T(6)};             ///< |theta_d| limit, in (0, pi/2) [rad]
};

/// Command of a path vector field at one point.
template <class T>
struct PathFieldOutput {
  T course_rad{T(0)};       ///< desired course chi_d, clockwise from north, in [-pi, pi) [rad]
  T pitch_rad{T(0)};        ///< desired pitch theta_d, > 0 nose up (climb) [rad]
  T cross_track_m{T(0)};    ///< line: e_y, > 0 to starboard of the line; orbit: d - rho, > 0 outside [m]
  T depth_error_m{T(0)};    ///< z - z_d, > 0 below the path [m]
  Status status{Status::kNotInitialized};  ///< kOk, kNonFiniteInput (output held), kNotInitialized
};

/// Desired pitch from the depth error by LOS (see the file comment).
/// @param depth_error_m z - z_d, > 0 when the vehicle is below the desired depth [m]
/// @param lookahead_m Delta_v > 0 [m]
/// @param max_pitch_rad limit > 0 [rad]
/// @return theta_d in [-max_pitch_rad, max_pitch_rad], > 0 nose up [rad]
template <class T>
T depthLosPitch(T depth_error_m, T lookahead_m, T max_pitch_rad) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  using std::atan2;
  return saturate(atan2(depth_error_m, lookahead_m), max_pitch_rad);
}

/// Heading that makes good a desired course. The fields command the course chi_d (direction of
/// the velocity over ground); the autopilot steers the heading psi. With the crab angle
/// beta_c = atan2(v, u) of the body-frame velocity over ground (sideslip in a turn, plus the
/// drift of a current), chi = psi + beta_c, so psi_d = ssa(chi_d - beta_c)
/// (T. I. Fossen, "Handbook of Marine Craft Hydrodynamics and Motion Control", 2nd ed.,
/// Wiley 2021, §2.5: course, heading and crab angle).
/// @param course_rad chi_d [rad]
/// @param surge_mps u, body-x velocity over ground [m/s]
/// @param sway_mps v, body-y velocity over ground, > 0 to starboard [m/s]
/// @param min_speed_mps below this horizontal speed beta_c is taken as 0 (undefined at rest) [m/s]
/// @return psi_d in [-pi, pi) [rad]; chi_d wrapped when an input is not finite
template <class T>
T headingForCourse(T course_rad, T surge_mps, T sway_mps, T min_speed_mps = T(0.1)) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  using std::atan2;
  const bool usable = allFinite(surge_mps, sway_mps) && surge_mps * surge_mps + sway_mps * sway_mps >= min_speed_mps * min_speed_mps;
  return ssa(course_rad - (usable ? atan2(sway_mps, surge_mps) : T(0)));
}

/// @return kOk, kNonFiniteInput or kInvalidParameter for vertical LOS parameters.
template <class T>
Status validateVerticalLos(const VerticalLosParams<T>& p) noexcept {
  if (!allFinite(p.lookahead_m, p.max_pitch_rad)) {
    return Status::kNonFiniteInput;
  }
  if (!(p.lookahead_m > T(0)) || !(p.max_pitch_rad > T(0)) || !(p.max_pitch_rad < kPi<T> / T(2))) {
    return Status::kInvalidParameter;
  }
  return Status::kOk;
}

namespace detail {

/// The pipeline every path field runs: refuse until configured; hold the last valid command
/// on non-finite input; otherwise let `horizontal(pos_ned, out)` set the course and the
/// cross-track error, add the vertical LOS on depth, and remember the result in `last`.
template <class T, class Horizontal>
PathFieldOutput<T> computePathField(bool configured, const Vec3<T>& pos_ned, T desired_depth_m,
                                    const VerticalLosParams<T>& vertical, PathFieldOutput<T>& last,
                                    Horizontal&& horizontal) noexcept {
  if (!configured) {
    last.status = Status::kNotInitialized;
    return last;
  }
  if (!isFinite(pos_ned)) {
    last.status = Status::kNonFiniteInput;
    return last;
  }
  PathFieldOutput<T> out;
  horizontal(pos_ned, out);
  out.depth_error_m = pos_ned.z() - desired_depth_m;
  out.pitch_rad = depthLosPitch(out.depth_error_m, vertical.lookahead_m, vertical.max_pitch_rad);
  out.status = Status::kOk;
  last = out;
  return out;
}

}  // namespace detail

}  // namespace auvlos
