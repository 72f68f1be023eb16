/// @file
/// Fixed-size Eigen aliases used throughout auvlos, and the scalar constraints.
///
/// Conventions (stated once here and in the README):
///  - NED frame {n}: x north, y east, z down (depth) [m]; body frame {b}: x forward,
///    y starboard, z down. SI units, radians inside the code.
///  - Euler angles ZYX: phi roll, theta pitch (> 0 nose up), psi yaw (> 0 clockwise
///    seen from above, 0 = north).
#pragma once

#include <type_traits>

#include <Eigen/Core>

namespace auvlos {

template <class T>
using Vec2 = Eigen::Matrix<T, 2, 1>;
template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Vec6 = Eigen::Matrix<T, 6, 1>;
template <class T>
using Mat2 = Eigen::Matrix<T, 2, 2>;
template <class T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <class T>
using Mat6 = Eigen::Matrix<T, 6, 6>;

/// True for the scalars the core is built for (`float` on firmware, `double` on host).
template <class T>
inline constexpr bool kIsScalar = std::is_floating_point<T>::value;

/// pi in the precision of T.
template <class T>
inline constexpr T kPi = T(3.141592653589793238462643383279502884L);

/// Degrees to radians, for the edges of the library (scenario files, printing).
template <class T>
constexpr T degToRad(T deg) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  return deg * (kPi<T> / T(180));
}

/// Radians to degrees, for the edges of the library.
template <class T>
constexpr T radToDeg(T rad) noexcept {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  return rad * (T(180) / kPi<T>);
}

}  // namespace auvlos
