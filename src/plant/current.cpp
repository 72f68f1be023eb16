// Seeded first-order Gauss–Markov ocean current (see include/auvlos/sim/plant/current.hpp).
#include "auvlos/sim/plant/current.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "../detail/checks.hpp"

namespace auvlos::sim {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559005768;

void requireCurrentParam(bool ok, const char* field, const char* rule) { detail::requireParam(ok, "CurrentModelParams", field, rule); }

// x_{k+1} = φ x_k + σ √(1 − φ²) N, φ = e^{−dt/τ}: exact for ẋ = −x/τ + w.
double gaussMarkovStep(double x, double phi, double stddev, double normal) {
  return phi * x + stddev * std::sqrt(1.0 - phi * phi) * normal;
}

}  // namespace

CurrentModel::CurrentModel(const CurrentModelParams& params) : params_(params) {
  const auto nonneg = [](double x) { return std::isfinite(x) && x >= 0.0; };
  requireCurrentParam(nonneg(params.mean_speed_mps), "mean_speed_mps", "must be finite and >= 0");
  requireCurrentParam(std::isfinite(params.mean_direction_rad), "mean_direction_rad", "must be finite");
  requireCurrentParam(std::isfinite(params.time_constant_s) && params.time_constant_s > 0.0, "time_constant_s",
          "must be finite and > 0");
  requireCurrentParam(nonneg(params.speed_stddev_mps), "speed_stddev_mps", "must be finite and >= 0");
  requireCurrentParam(nonneg(params.direction_stddev_rad), "direction_stddev_rad", "must be finite and >= 0");
  requireCurrentParam(nonneg(params.max_speed_deviation_mps), "max_speed_deviation_mps", "must be finite and >= 0");
  requireCurrentParam(nonneg(params.max_direction_deviation_rad), "max_direction_deviation_rad",
          "must be finite and >= 0");
  reset();
}

void CurrentModel::reset() noexcept {
  rng_.seed(params_.seed);
  speed_dev_mps_ = 0.0;
  direction_dev_rad_ = 0.0;
  spare_normal_ = 0.0;
  has_spare_ = false;
}

// Box–Muller: two uniforms u1 in (0, 1], u2 in [0, 1) from 53-bit mantissas give two
// independent N(0, 1) variates √(−2 ln u1) cos(2π u2) and √(−2 ln u1) sin(2π u2).
double CurrentModel::standardNormal() noexcept {
  if (has_spare_) {
    has_spare_ = false;
    return spare_normal_;
  }
  constexpr double kTwoPow53Inv = 1.0 / 9007199254740992.0;
  const double u1 = (double(rng_() >> 11) + 1.0) * kTwoPow53Inv;
  const double u2 = double(rng_() >> 11) * kTwoPow53Inv;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  spare_normal_ = radius * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return radius * std::cos(kTwoPi * u2);
}

Current CurrentModel::sample(double dt_s) noexcept {
  if (!(std::isfinite(dt_s) && dt_s > 0.0)) {
    return current();
  }
  if (params_.speed_stddev_mps == 0.0 && params_.direction_stddev_rad == 0.0) {
    return current();  // constant current: the deviations stay zero, nothing to draw
  }
  const double phi = std::exp(-dt_s / params_.time_constant_s);
  const double n_speed = standardNormal();
  const double n_direction = standardNormal();
  speed_dev_mps_ = gaussMarkovStep(speed_dev_mps_, phi, params_.speed_stddev_mps, n_speed);
  direction_dev_rad_ =
      gaussMarkovStep(direction_dev_rad_, phi, params_.direction_stddev_rad, n_direction);
  // Bounds (Fossen 2021 §8.3 keeps V_c within [V_min, V_max]); speed never negative.
  speed_dev_mps_ = std::clamp(speed_dev_mps_,
                              std::max(-params_.max_speed_deviation_mps, -params_.mean_speed_mps),
                              params_.max_speed_deviation_mps);
  direction_dev_rad_ = std::clamp(direction_dev_rad_, -params_.max_direction_deviation_rad,
                                  params_.max_direction_deviation_rad);
  return current();
}

Current CurrentModel::current() const noexcept {
  return Current{params_.mean_speed_mps + speed_dev_mps_, params_.mean_direction_rad + direction_dev_rad_};
}

}  // namespace auvlos::sim
