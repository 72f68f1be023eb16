/// @file
/// Waypoint-switching predicates for LOS guidance (seed Algorithm 1 steps 6-8, corrected;
/// Fossen 2021, §12.4.1 on circles of acceptance; turn anticipation: the wheel-over point of
/// ship autopilots, Fossen 2021 §12.4.1, "wheel-over point", a distance R tan(Δχ/2) before
/// the waypoint for a turn of Δχ on a circle of radius R tangent to both legs).
///
/// Whatever rule is chosen, crossing the end plane of the segment (p* >= 1) always switches,
/// so a waypoint passed with an offset larger than the radius is never missed.
#pragma once

#include <cmath>
#include <cstdint>

#include "auvlos/types.hpp"

namespace auvlos {

/// When the active leg ends.
enum class SwitchRule : std::uint8_t {
  kAlongTrackFraction,  ///< p* >= 1, the seed's rule (default)
  kAlongTrackDistance,  ///< remaining along-track distance L_k - x_e <= R
  kAcceptanceSphere,    ///< |p - w_{k+1}| <= R
  kWheelOver,           ///< turn anticipation: L_k - x_e <= R_turn tan(Δχ/2), at most L_k / 2
};

/// Distance before the waypoint at which a turn of `turn_angle_rad` onto the next leg starts,
/// so that a circle of `turn_radius_m` tangent to both legs is flown: R tan(Δχ/2) [m], capped
/// at half the leg (`segment_length_m` / 2) so that a sharp turn never starts in the first half
/// of its leg (nor switches a leg away as soon as it is entered).
/// @param turn_angle_rad |Δχ|, the course change at the waypoint, in [0, π] [rad]
template <class T>
T wheelOverDistance(T turn_angle_rad, T turn_radius_m, T segment_length_m) noexcept {
  using std::tan;
  const T half_leg = T(0.5) * segment_length_m;
  const T half_angle = T(0.5) * turn_angle_rad;
  // tan grows without bound towards a U-turn: compare before it does (tan(x) >= y <=> x >= atan(y)).
  using std::atan;
  if (half_angle >= atan(half_leg / turn_radius_m)) {
    return half_leg;
  }
  return turn_radius_m * tan(half_angle);
}

/// True once the position has crossed the end plane of the segment: p* >= 1.
/// @param fraction along-track fraction p* [1]
template <class T>
constexpr bool passedEndPlane(T fraction) noexcept {
  return fraction >= T(1);
}

/// True when the remaining along-track distance L_k - x_e is at most R.
/// @param along_track_m x_e [m]; @param segment_length_m L_k [m]; @param radius_m R [m]
template <class T>
constexpr bool withinAlongTrackRadius(T along_track_m, T segment_length_m, T radius_m) noexcept {
  return segment_length_m - along_track_m <= radius_m;
}

/// True when the position lies inside the sphere of radius R around the next waypoint.
template <class T>
bool withinAcceptanceSphere(const Vec3<T>& pos_ned, const Vec3<T>& next_ned, T radius_m) noexcept {
  return (pos_ned - next_ned).squaredNorm() <= radius_m * radius_m;
}

/// The switching decision of a rule, always including the end-plane test.
/// @param fraction p* [1]; @param along_track_m x_e [m]; @param segment_length_m L_k [m]
/// @param pos_ned position [m]; @param next_ned w_{k+1} [m]; @param radius_m R [m] (the
///        leg's wheelOverDistance for kWheelOver)
template <class T>
bool shouldSwitch(SwitchRule rule, T fraction, T along_track_m, T segment_length_m,
                  const Vec3<T>& pos_ned, const Vec3<T>& next_ned, T radius_m) noexcept {
  if (passedEndPlane(fraction)) {
    return true;
  }
  switch (rule) {
    case SwitchRule::kAlongTrackDistance:
      return withinAlongTrackRadius(along_track_m, segment_length_m, radius_m);
    case SwitchRule::kAcceptanceSphere: return withinAcceptanceSphere(pos_ned, next_ned, radius_m);
    case SwitchRule::kWheelOver:  // radius_m is the leg's wheel-over distance
      return withinAlongTrackRadius(along_track_m, segment_length_m, radius_m);
    case SwitchRule::kAlongTrackFraction: break;
  }
  return false;
}

}  // namespace auvlos
