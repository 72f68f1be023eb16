// The submerged share of a hull section at the free surface (see
// include/auvlos/sim/plant/free_surface.hpp).
#include "auvlos/sim/plant/free_surface.hpp"

#include <cmath>

namespace auvlos::sim {

double submergedFraction(double depth_m, double radius_m) noexcept {
  constexpr double kPi = 3.141592653589793238462643383279502884;
  if (depth_m >= radius_m) {
    return 1.0;  // the common case: no trigonometry
  }
  if (depth_m <= -radius_m) {
    return 0.0;
  }
  if (!std::isfinite(depth_m)) {
    return depth_m;  // NaN stays NaN
  }
  const double h = depth_m / radius_m;
  return (std::acos(-h) + h * std::sqrt(1.0 - h * h)) / kPi;
}

SurfaceImmersion surfaceImmersion(double centre_depth_m, double tail_depth_m, double radius_m) noexcept {
  return SurfaceImmersion{submergedFraction(centre_depth_m, radius_m), submergedFraction(tail_depth_m, radius_m)};
}

}  // namespace auvlos::sim
