// Helpers shared by the guidance tests: path builders and the kinematic vehicle.
#pragma once

#include <cmath>
#include <cstddef>
#include <initializer_list>

#include "auvlos/guidance/los_guidance.hpp"

namespace guidance_test {

/// π in double, for expected values.
inline constexpr double kPiD = auvlos::kPi<double>;

template <class T>
using Vec3 = auvlos::Vec3<T>;

/// A path through the given points; every add must succeed.
template <class T, std::size_t N>
auvlos::WaypointPath<T, N> makePath(std::initializer_list<Vec3<T>> points) {
  auvlos::WaypointPath<T, N> path;
  for (const Vec3<T>& p : points) {
    const auvlos::Status s = path.add(p);
    if (s != auvlos::Status::kOk) {
      path.clear();
      return path;
    }
  }
  return path;
}

template <class T>
Vec3<T> v3(double x, double y, double z) {
  return Vec3<T>(T(x), T(y), T(z));
}

/// Kinematic vehicle: flies at speed u along heading psi and pitch theta (theta > 0 climbs,
/// so z decreases), plus a constant current, for one step of dt (exact for constant angles).
template <class T>
Vec3<T> kinematicStep(const Vec3<T>& pos_ned, T heading_rad, T pitch_rad, T speed_mps, T dt_s,
                      const Vec3<T>& current_ned) {
  using std::cos;
  using std::sin;
  const Vec3<T> dir(cos(heading_rad) * cos(pitch_rad), sin(heading_rad) * cos(pitch_rad),
                    -sin(pitch_rad));
  return pos_ned + dt_s * (speed_mps * dir + current_ned);
}

}  // namespace guidance_test
