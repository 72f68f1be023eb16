/// @file
/// Orbit (circle) path vector field with proven convergence (Nelson et al. 2007), made 3-D by
/// a vertical LOS on depth (`path_field_common.hpp`).
///
/// Reference: D. R. Nelson, D. B. Barber, T. W. McLain, R. W. Beard, "Vector field path
/// following for miniature air vehicles", IEEE Trans. Robotics 23(3), 2007 (orbit field).
///
///   chi_d = gamma + lambda (pi/2 + atan(k (d - rho) / rho))
///
/// gamma = atan2(y - c_y, x - c_x) is the bearing from the centre to the vehicle, d the
/// horizontal distance to the centre, rho the radius, k > 0 dimensionless.
/// Sign check in NED seen from above (x north up, y east right, course clockwise from north):
/// at gamma = 0 (vehicle due north of the centre) clockwise motion heads east, course pi/2 =
/// gamma + pi/2, so lambda = +1 is clockwise and lambda = -1 counter-clockwise. Far outside,
/// atan -> pi/2 and chi_d -> gamma + lambda pi = gamma + pi, pointing at the centre (inward);
/// at the centre (d = 0) chi_d = gamma + lambda (pi/2 - atan k), turned outward from the tangent.
#pragma once

#include <cmath>
#include <cstdint>

#include "auvlos/field/path_field_common.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Direction of travel on the orbit, seen from above in NED; the value is lambda.
enum class OrbitDirection : std::int8_t {
  kClockwise = 1,          ///< lambda = +1
  kCounterClockwise = -1,  ///< lambda = -1
};

/// Parameters of the orbit field.
template <class T>
struct OrbitFieldParams {
  T gain{T(2)};                     ///< k > 0, sharpness of the transition [-]
  VerticalLosParams<T> vertical{};  ///< depth keeping
};

/// Course of the orbit field (Nelson et al. 2007).
/// @param bearing_rad gamma, bearing from the centre to the vehicle [rad]
/// @param distance_m d >= 0, horizontal distance to the centre [m]
/// @param radius_m rho > 0 [m]
/// @param direction lambda
/// @param gain k > 0 [-]
/// @return chi_d wrapped to [-pi, pi) [rad]
template <class T>
T orbitFieldCourse(T bearing_rad, T distance_m, T radius_m, OrbitDirection direction, T gain) noexcept {
  using std::atan;
  const T lambda = direction == OrbitDirection::kClockwise ? T(1) : T(-1);
  return ssa(bearing_rad + lambda * (kPi<T> / T(2) + atan(gain * (distance_m - radius_m) / radius_m)));
}

/// Horizontal circular orbit around `centre_ned` at the centre's depth.
template <class T>
class OrbitField {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  using Params = OrbitFieldParams<T>;
  using Output = PathFieldOutput<T>;

  /// Closer to the centre the bearing gamma is undefined; gamma = 0 is used there [m].
  static constexpr T kMinCentreDistance{T(1e-6)};

  /// @return kOk, kNonFiniteInput or kInvalidParameter (nothing changed).
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    if (!isFinite(p.gain)) {
      return Status::kNonFiniteInput;
    }
    if (!(p.gain > T(0))) {
      return Status::kInvalidParameter;
    }
    const Status vertical = validateVerticalLos(p.vertical);
    if (vertical != Status::kOk) {
      return vertical;
    }
    params_ = p;
    return Status::kOk;
  }

  /// Set the orbit to follow.
  /// @param centre_ned centre; its z is the desired depth, NED [m]
  /// @param radius_m rho, finite and > 0 [m]
  /// @param direction clockwise (lambda = +1) or counter-clockwise (lambda = -1) seen from above
  /// @return kOk, kNonFiniteInput or kInvalidParameter (nothing changed)
  [[nodiscard]] Status setOrbit(const Vec3<T>& centre_ned, T radius_m, OrbitDirection direction) noexcept {
    if (!isFinite(centre_ned) || !isFinite(radius_m)) {
      return Status::kNonFiniteInput;
    }
    if (!(radius_m > T(0)) ||
        (direction != OrbitDirection::kClockwise && direction != OrbitDirection::kCounterClockwise)) {
      return Status::kInvalidParameter;
    }
    centre_ned_ = centre_ned;
    radius_m_ = radius_m;
    direction_ = direction;
    has_orbit_ = true;
    return Status::kOk;
  }

  /// Commanded course and pitch at the vehicle position. On bad input the previous valid
  /// command is returned with the error status.
  /// @param pos_ned vehicle position, NED [m]
  [[nodiscard]] Output compute(const Vec3<T>& pos_ned) noexcept {
    return detail::computePathField(has_orbit_, pos_ned, centre_ned_.z(), params_.vertical, last_,
                                    [this](const Vec3<T>& pos, Output& out) noexcept { horizontal(pos, out); });
  }

  [[nodiscard]] const Params& params() const noexcept { return params_; }
  [[nodiscard]] const Vec3<T>& centre() const noexcept { return centre_ned_; }
  [[nodiscard]] T radius() const noexcept { return radius_m_; }
  [[nodiscard]] OrbitDirection direction() const noexcept { return direction_; }

 private:
  void horizontal(const Vec3<T>& pos_ned, Output& out) const noexcept {
    using std::atan2;
    using std::sqrt;
    const T dx = pos_ned.x() - centre_ned_.x();
    const T dy = pos_ned.y() - centre_ned_.y();
    const T distance = sqrt(dx * dx + dy * dy);
    const T bearing = distance > kMinCentreDistance ? atan2(dy, dx) : T(0);
    out.cross_track_m = distance - radius_m_;
    out.course_rad = orbitFieldCourse(bearing, distance, radius_m_, direction_, params_.gain);
  }

  Params params_{};                                   ///< valid parameters
  Vec3<T> centre_ned_{Vec3<T>::Zero()};               ///< orbit centre, NED [m]
  T radius_m_{T(1)};                                  ///< rho [m]
  OrbitDirection direction_{OrbitDirection::kClockwise};  ///< lambda
  bool has_orbit_{false};                             ///< an orbit has been set
  Output last_{};                                     ///< last valid command
};

}  // namespace auvlos
