/// @file
/// Path-frame geometry of a straight segment for 3-D LOS guidance.
///
/// References: [1] Breivik & Fossen (2005), "Principles of guidance-based path following in
/// 2D and 3D"; [2] Fossen (2021), Handbook of Marine Craft Hydrodynamics and Motion Control,
/// 2nd ed., §12.4; [3] Fossen & Aguiar (2024), "A uniform semiglobal exponential stable ALOS
/// guidance law for 3-D path following", Automatica.
///
/// Conventions (NED, z down; theta > 0 nose up):
///  - Segment k runs from w_k to w_{k+1}; delta = w_{k+1} - w_k.
///  - Azimuth pi_h = atan2(dy, dx); elevation pi_v = atan2(-dz, sqrt(dx^2 + dy^2)), so a
///    climbing segment (dz < 0) has pi_v > 0, matching theta > 0 = nose up.
///  - ned_R_path = Rz(pi_h) Ry(pi_v). With Ry of `auvlos/math/rotation.hpp`,
///    Ry(t) [1 0 0]^T = [cos t, 0, -sin t]^T, hence ned_R_path [1 0 0]^T =
///    [cos pi_h cos pi_v, sin pi_h cos pi_v, -sin pi_v]^T = delta / |delta|: the path's forward
///    axis lies on the segment. design.md and this geometry agree; the seed's
///    "rotation about the z- and x-axes" is read as z and y.
///  - Errors eps = ned_R_path^T (p - w_k) = [x_e, y_e, z_e]: along-track (> 0 ahead of w_k),
///    cross-track (> 0 to starboard of the path), vertical-track (> 0 below the path).
#pragma once

#include <cmath>

#include "auvlos/math/rotation.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Direction of a straight segment.
template <class T>
struct PathAngles {
  T azimuth_rad{T(0)};    ///< pi_h, path heading from north, > 0 towards east [rad]
  T elevation_rad{T(0)};  ///< pi_v, path climb angle, > 0 climbing (dz < 0) [rad]
};

/// Path-frame errors of a position relative to segment k.
template <class T>
struct PathErrors {
  T along_track_m{T(0)};     ///< x_e, distance along the segment from w_k [m]
  T cross_track_m{T(0)};     ///< y_e, > 0 to starboard of the path [m]
  T vertical_track_m{T(0)};  ///< z_e, > 0 below the path [m]
};

/// Azimuth and elevation of a segment direction.
/// @param delta_ned w_{k+1} - w_k in NED [m]
/// @note Fossen & Aguiar (2024), eq. for pi_h and pi_v; design.md "Guidance".
template <class T>
PathAngles<T> pathAngles(const Vec3<T>& delta_ned) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  using std::atan2;
  using std::sqrt;
  const T horizontal = sqrt(delta_ned.x() * delta_ned.x() + delta_ned.y() * delta_ned.y());
  return PathAngles<T>{atan2(delta_ned.y(), delta_ned.x()), atan2(-delta_ned.z(), horizontal)};
}

/// Rotation from the path frame into NED: ned_R_path = Rz(pi_h) Ry(pi_v).
template <class T>
Mat3<T> nedRotationPath(const PathAngles<T>& angles) noexcept {
  return rotZ(angles.azimuth_rad) * rotY(angles.elevation_rad);
}

/// Path-frame errors eps = ned_R_path^T (p - w_k).
/// @param pos_ned vehicle position in NED [m]
/// @param start_ned segment start w_k in NED [m]
/// @param angles the segment's PathAngles
template <class T>
PathErrors<T> pathErrors(const Vec3<T>& pos_ned, const Vec3<T>& start_ned,
                         const PathAngles<T>& angles) noexcept {
  const Vec3<T> eps = nedRotationPath(angles).transpose() * (pos_ned - start_ned);
  return PathErrors<T>{eps.x(), eps.y(), eps.z()};
}

/// Along-track fraction p* = (p - w_k)^T delta / |delta|^2: 0 at w_k, 1 at the end plane.
/// Precondition: |delta| > 0 (the guidance rejects degenerate segments before calling this).
/// @note seed Algorithm 1 step 6, corrected: divided by |delta|^2, not |delta|.
template <class T>
T alongTrackFraction(const Vec3<T>& pos_ned, const Vec3<T>& start_ned,
                     const Vec3<T>& end_ned) noexcept {
  const Vec3<T> delta = end_ned - start_ned;
  return (pos_ned - start_ned).dot(delta) / delta.squaredNorm();
}

}  // namespace auvlos
