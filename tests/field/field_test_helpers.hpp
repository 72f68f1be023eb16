// Small helpers shared by the field tests.
#pragma once

#include "auvlos/math/angles.hpp"

namespace field_test {

/// Smallest signed difference a - b of two angles, as double [rad].
template <class T>
double angleDiff(T a, T b) {
  return double(auvlos::ssa(a - b));
}

}  // namespace field_test
