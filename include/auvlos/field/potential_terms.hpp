/// @file
/// The terms of the artificial potential field, one formula per function (seed §2, eq. 1–2).
///
/// References:
///  [1] O. Khatib, "Real-time obstacle avoidance for manipulators and mobile robots",
///      Int. J. Robotics Research 5(1), 1986.
///  [2] H. Choset et al., "Principles of Robot Motion", MIT Press 2005, ch. 4
///      (attractive potential quadratic near the goal and conic far from it; repulsive
///      potential with an influence distance).
///
/// Conventions: positions in NED [m]. The potential U is in arbitrary units [-]; the force
/// F = -grad U is then in [1/m]. With distances in metres the gains are: zeta [1/m^2] for the
/// attractive term and eta [m^2] for the repulsive one. Only the direction of F matters to
/// the planner; the gains set the balance between attraction and repulsion.
#pragma once

#include <cmath>

#include "auvlos/types.hpp"

namespace auvlos {

/// Attractive potential of a goal at distance d [m] (Choset et al. 2005, §4.1):
/// U = ½ zeta d² for d <= d*, U = d* zeta d - ½ zeta d*² beyond (conic).
/// Value and gradient are continuous at d = d*.
/// @param distance_m d = |q - q_goal| >= 0 [m]
/// @param zeta gain > 0 [1/m^2]
/// @param switch_distance_m d* > 0 [m]
/// @return U_att [-]
template <class T>
T attractivePotential(T distance_m, T zeta, T switch_distance_m) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  if (distance_m <= switch_distance_m) {
    return T(0.5) * zeta * distance_m * distance_m;
  }
  return switch_distance_m * zeta * distance_m - T(0.5) * zeta * switch_distance_m * switch_distance_m;
}

/// Gradient of the attractive potential (Choset et al. 2005, §4.1):
/// grad U = zeta (q - q_goal) for d <= d*, d* zeta (q - q_goal)/d beyond.
/// @param offset_ned q - q_goal [m]
/// @return grad U_att [1/m]
template <class T>
Vec3<T> attractiveGradient(const Vec3<T>& offset_ned, T zeta, T switch_distance_m) noexcept {
  const T d = offset_ned.norm();
  if (d <= switch_distance_m) {
    return zeta * offset_ned;
  }
  return (switch_distance_m * zeta / d) * offset_ned;
}

/// Distance from q to the surface of a sphere (negative inside) [m].
/// @param offset_ned q - centre [m]
/// @param radius_m sphere radius > 0 [m]
template <class T>
T surfaceDistance(const Vec3<T>& offset_ned, T radius_m) noexcept {
  return offset_ned.norm() - radius_m;
}

/// Repulsive potential of one obstacle (Khatib 1986; Choset et al. 2005, §4.2):
/// U = ½ eta (1/rho - 1/rho0)² for rho <= rho0, 0 beyond.
/// @param surface_distance_m rho > 0, distance to the obstacle's surface [m]
/// @param eta gain > 0 [m^2]
/// @param influence_distance_m rho0 > 0 [m]
/// Precondition: rho > 0 (callers clamp it, see `PotentialField::kMinSurfaceDistance`).
template <class T>
T repulsivePotential(T surface_distance_m, T eta, T influence_distance_m) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  if (surface_distance_m > influence_distance_m) {
    return T(0);
  }
  const T s = T(1) / surface_distance_m - T(1) / influence_distance_m;
  return T(0.5) * eta * s * s;
}

/// Magnitude of the repulsive force -dU/drho = eta (1/rho - 1/rho0) / rho² (>= 0), 0 beyond rho0.
/// The force points along grad rho, away from the obstacle's centre.
/// Precondition: rho > 0.
template <class T>
T repulsiveForceMagnitude(T surface_distance_m, T eta, T influence_distance_m) noexcept {
  if (surface_distance_m > influence_distance_m) {
    return T(0);
  }
  const T s = T(1) / surface_distance_m - T(1) / influence_distance_m;
  return eta * s / (surface_distance_m * surface_distance_m);
}

}  // namespace auvlos
