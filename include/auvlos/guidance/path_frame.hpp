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
///    axis lies on the segment. docs/architecture.md and this geometry agree; the seed's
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
/// @note Fossen & Aguiar (2024), eq. for pi_h and pi_v; docs/architecture.md, "Path frame".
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

/// The same rotation from the segment direction, without trigonometry: with h = |(dx, dy)|
/// and L = |delta|, cos pi_h = dx / h, sin pi_h = dy / h, cos pi_v = h / L, sin pi_v = -dz / L
/// (a vertical segment, h = 0, takes pi_h = 0 as `pathAngles` does).
/// Precondition: |delta| > 0.
template <class T>
Mat3<T> nedRotationPath(const Vec3<T>& delta_ned) noexcept {
  using std::sqrt;
  const T horizontal = sqrt(delta_ned.x() * delta_ned.x() + delta_ned.y() * delta_ned.y());
  const T length = sqrt(horizontal * horizontal + delta_ned.z() * delta_ned.z());
  const T cos_h = horizontal > T(0) ? delta_ned.x() / horizontal : T(1);
  const T sin_h = horizontal > T(0) ? delta_ned.y() / horizontal : T(0);
  const T cos_v = horizontal / length;
  const T sin_v = -delta_ned.z() / length;
  Mat3<T> r;
  r << cos_h * cos_v, -sin_h, cos_h * sin_v,  //
      sin_h * cos_v, cos_h, sin_h * sin_v,    //
      -sin_v, T(0), cos_v;
  return r;
}

/// Path-frame errors eps = ned_R_path^T (p - w_k).
/// @param pos_ned vehicle position in NED [m]
/// @param start_ned segment start w_k in NED [m]
/// @param ned_R_path the segment's rotation, `nedRotationPath` of its PathAngles
template <class T>
PathErrors<T> pathErrors(const Vec3<T>& pos_ned, const Vec3<T>& start_ned,
                         const Mat3<T>& ned_R_path) noexcept {
  const Vec3<T> eps = ned_R_path.transpose() * (pos_ned - start_ned);
  return PathErrors<T>{eps.x(), eps.y(), eps.z()};
}

/// Path-frame errors from the segment's angles (builds ned_R_path; guidance caches it per leg
/// and calls the overload above).
template <class T>
PathErrors<T> pathErrors(const Vec3<T>& pos_ned, const Vec3<T>& start_ned,
                         const PathAngles<T>& angles) noexcept {
  return pathErrors(pos_ned, start_ned, nedRotationPath(angles));
}

/// Along-track fraction p* = (p - w_k)^T delta / |delta|^2: 0 at w_k, 1 at the end plane.
/// @param delta_ned w_{k+1} - w_k [m]; @param squared_length_m2 |delta|^2 [m^2]
/// Precondition: |delta| > 0 (the guidance rejects degenerate segments before calling this).
/// @note seed Algorithm 1 step 6, corrected: divided by |delta|^2, not |delta|.
template <class T>
T alongTrackFraction(const Vec3<T>& pos_ned, const Vec3<T>& start_ned, const Vec3<T>& delta_ned,
                     T squared_length_m2) noexcept {
  return (pos_ned - start_ned).dot(delta_ned) / squared_length_m2;
}

/// Along-track fraction from the segment's end points (see the overload above, whose delta
/// and |delta|^2 guidance caches per leg).
template <class T>
T alongTrackFraction(const Vec3<T>& pos_ned, const Vec3<T>& start_ned,
                     const Vec3<T>& end_ned) noexcept {
  const Vec3<T> delta = end_ned - start_ned;
  return alongTrackFraction(pos_ned, start_ned, delta, delta.squaredNorm());
}

}  // namespace auvlos
