/// @file
/// Principal rotations and the ZYX Euler rotation {b} -> {n} (Fossen 2021, eq. 2.18).
/// Naming: `ned_R_body` maps body-frame vectors into NED: v_ned = ned_R_body * v_body.
#pragma once

#include <cmath>

#include "auvlos/types.hpp"

namespace auvlos {

/// Rotation about the z axis (yaw) by psi [rad].
template <class T>
Mat3<T> rotZ(T psi_rad) noexcept {
  using std::cos;
  using std::sin;
  const T c = cos(psi_rad);
  const T s = sin(psi_rad);
  Mat3<T> r;
  r << c, -s, T(0), s, c, T(0), T(0), T(0), T(1);
  return r;
}

/// Rotation about the y axis (pitch) by theta [rad]; theta > 0 is nose up.
template <class T>
Mat3<T> rotY(T theta_rad) noexcept {
  using std::cos;
  using std::sin;
  const T c = cos(theta_rad);
  const T s = sin(theta_rad);
  Mat3<T> r;
  r << c, T(0), s, T(0), T(1), T(0), -s, T(0), c;
  return r;
}

/// Rotation about the x axis (roll) by phi [rad].
template <class T>
Mat3<T> rotX(T phi_rad) noexcept {
  using std::cos;
  using std::sin;
  const T c = cos(phi_rad);
  const T s = sin(phi_rad);
  Mat3<T> r;
  r << T(1), T(0), T(0), T(0), c, -s, T(0), s, c;
  return r;
}

/// ZYX Euler rotation ned_R_body = Rz(psi) Ry(theta) Rx(phi).
template <class T>
Mat3<T> rotZyx(T phi_rad, T theta_rad, T psi_rad) noexcept {
  return rotZ(psi_rad) * rotY(theta_rad) * rotX(phi_rad);
}

}  // namespace auvlos
