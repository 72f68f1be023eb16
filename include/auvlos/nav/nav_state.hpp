/// @file
/// The navigation state one guidance-and-control tick needs, as a navigation filter delivers
/// it. The bottom of the data flow (docs/architecture.md): guidance, control and the navigation-health
/// check all read it; it depends on nothing above it.
#pragma once

#include "auvlos/math/finite.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// One navigation sample: NED position, ZYX attitude, body-frame velocity over ground and
/// the rates the controllers damp with.
template <class T>
struct NavState {
  Vec3<T> pos_ned{Vec3<T>::Zero()};  ///< position in NED [m]
  T roll_rad{T(0)};                  ///< phi [rad]
  T pitch_rad{T(0)};                 ///< theta, > 0 nose up [rad]
  T heading_rad{T(0)};               ///< psi, 0 north, > 0 clockwise from above [rad]
  T surge_mps{T(0)};                 ///< u, body-x velocity over ground [m/s]
  T sway_mps{T(0)};                  ///< v, body-y velocity over ground, > 0 to starboard [m/s]
                                     ///< (vector-field missions turn course into heading with it)
  T pitch_rate_radps{T(0)};          ///< q, body pitch rate [rad/s]
  T yaw_rate_radps{T(0)};            ///< r, body yaw rate [rad/s]
};

/// True when every field of a navigation state is finite.
template <class T>
bool isFinite(const NavState<T>& nav) noexcept {
  return allFinite(nav.pos_ned.x(), nav.pos_ned.y(), nav.pos_ned.z(), nav.roll_rad, nav.pitch_rad, nav.heading_rad,
                   nav.surge_mps, nav.sway_mps, nav.pitch_rate_radps, nav.yaw_rate_radps);
}

}  // namespace auvlos
