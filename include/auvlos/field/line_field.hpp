/// @file
/// Straight-line path vector field with proven convergence (Nelson et al. 2007), made 3-D by
/// a vertical LOS on depth (`path_field_common.hpp`).
///
/// Reference: D. R. Nelson, D. B. Barber, T. W. McLain, R. W. Beard, "Vector field path
/// following for miniature air vehicles", IEEE Trans. Robotics 23(3), 2007 (straight-line field).
///
///   chi_d = chi_q - chi_inf (2/pi) atan(k e_y)
///
/// Sign check in NED (x north, y east, course clockwise from north, seen from above): the line
/// runs along (cos chi_q, sin chi_q); its starboard normal is (-sin chi_q, cos chi_q), so
/// e_y = -sin(chi_q) dx + cos(chi_q) dy is > 0 to starboard (the LOS path-frame convention).
/// A vehicle to starboard (e_y > 0) must turn to port, i.e. to a smaller course: chi_d < chi_q,
/// which the minus sign gives; far away chi_d -> chi_q - chi_inf (starboard side) or
/// chi_q + chi_inf (port side), and on the line chi_d = chi_q. Nelson et al. prove convergence
/// for 0 < chi_inf <= pi/2 and k > 0.
#pragma once

#include <cmath>

#include "auvlos/field/path_field_common.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Parameters of the straight-line field.
template <class T>
struct LineFieldParams {
  T approach_angle_rad{kPi<T> / T(3)};  ///< chi_inf, course offset far from the line, in (0, pi/2] [rad]
  T gain_per_m{T(0.05)};                ///< k > 0, sharpness of the transition [1/m]
  VerticalLosParams<T> vertical{};      ///< depth keeping
};

/// Signed horizontal cross-track error of a point from a line, > 0 to starboard [m].
/// @param offset_ned point minus a point of the line, NED [m] (z ignored)
/// @param course_rad course of the line chi_q [rad]
template <class T>
T lineCrossTrack(const Vec3<T>& offset_ned, T course_rad) noexcept {
  using std::cos;
  using std::sin;
  return -sin(course_rad) * offset_ned.x() + cos(course_rad) * offset_ned.y();
}

/// Course of the straight-line field (Nelson et al. 2007).
/// @param line_course_rad chi_q [rad]
/// @param cross_track_m e_y, > 0 to starboard [m]
/// @param approach_angle_rad chi_inf in (0, pi/2] [rad]
/// @param gain_per_m k > 0 [1/m]
/// @return chi_d wrapped to [-pi, pi) [rad]
template <class T>
T lineFieldCourse(T line_course_rad, T cross_track_m, T approach_angle_rad, T gain_per_m) noexcept {
  using std::atan;
  return ssa(line_course_rad - approach_angle_rad * (T(2) / kPi<T>)*atan(gain_per_m * cross_track_m));
}

/// Straight, horizontal line field: the line passes through `origin_ned` with course chi_q, at
/// the origin's depth.
template <class T>
class LineField {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  using Params = LineFieldParams<T>;
  using Output = PathFieldOutput<T>;

  /// @return kOk, kNonFiniteInput or kInvalidParameter (nothing changed).
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    if (!allFinite(p.approach_angle_rad, p.gain_per_m)) {
      return Status::kNonFiniteInput;
    }
    if (!(p.approach_angle_rad > T(0)) || !(p.approach_angle_rad <= kPi<T> / T(2)) || !(p.gain_per_m > T(0))) {
      return Status::kInvalidParameter;
    }
    const Status vertical = validateVerticalLos(p.vertical);
    if (vertical != Status::kOk) {
      return vertical;
    }
    params_ = p;
    return Status::kOk;
  }

  /// Set the line to follow.
  /// @param origin_ned a point of the line; its z is the desired depth, NED [m]
  /// @param course_rad course of the line chi_q, clockwise from north [rad]
  /// @return kOk or kNonFiniteInput (nothing changed)
  [[nodiscard]] Status setLine(const Vec3<T>& origin_ned, T course_rad) noexcept {
    if (!isFinite(origin_ned) || !isFinite(course_rad)) {
      return Status::kNonFiniteInput;
    }
    origin_ned_ = origin_ned;
    course_rad_ = ssa(course_rad);
    has_line_ = true;
    return Status::kOk;
  }

  /// Commanded course and pitch at the vehicle position. On bad input the previous valid
  /// command is returned with the error status.
  /// @param pos_ned vehicle position, NED [m]
  [[nodiscard]] Output compute(const Vec3<T>& pos_ned) noexcept {
    return detail::computePathField(has_line_, pos_ned, origin_ned_.z(), params_.vertical, last_,
                                    [this](const Vec3<T>& pos, Output& out) noexcept {
                                      out.cross_track_m = lineCrossTrack<T>(pos - origin_ned_, course_rad_);
                                      out.course_rad = lineFieldCourse(course_rad_, out.cross_track_m,
                                                                       params_.approach_angle_rad, params_.gain_per_m);
                                    });
  }

  [[nodiscard]] const Params& params() const noexcept { return params_; }
  [[nodiscard]] const Vec3<T>& origin() const noexcept { return origin_ned_; }
  [[nodiscard]] T lineCourse() const noexcept { return course_rad_; }

 private:
  Params params_{};                        ///< valid parameters
  Vec3<T> origin_ned_{Vec3<T>::Zero()};    ///< point of the line, NED [m]
  T course_rad_{T(0)};                     ///< chi_q [rad]
  bool has_line_{false};                   ///< a line has been set
  Output last_{};                          ///< last valid command
};

}  // namespace auvlos
