// Shared helpers for the controller tests: random inputs, closed-loop runs on the nominal plants.
#pragma once

#include <cmath>
#include <random>

#include "plants.hpp"

namespace auvlos_test {

struct StepResponse {
  double final_error{0};   // y(t_end) − set point
  double overshoot{0};     // max over set point in the step direction (>= 0 means past it)
  double max_abs_cmd{0};   // largest |command| seen
  bool all_finite{true};
};

/// Heading controller C (HeadingSmc or LqrHeading) on a Nomoto plant, step to psi_d.
template <class C>
StepResponse runHeadingStep(C& ctrl, NomotoPlant plant, double psi_d, double t_end_s, double dt_s = 0.02) {
  using T = decltype(ctrl.params().rudder_limit_rad);
  StepResponse res;
  double peak = plant.psi_rad;
  const double dir = psi_d >= plant.psi_rad ? 1.0 : -1.0;
  const int n = static_cast<int>(t_end_s / dt_s);
  for (int i = 0; i < n; ++i) {
    const auto o = ctrl.update(T(psi_d), T(plant.psi_rad), T(plant.r_radps), T(dt_s));
    res.all_finite = res.all_finite && std::isfinite(double(o.rudder_rad));
    res.max_abs_cmd = std::fmax(res.max_abs_cmd, std::fabs(double(o.rudder_rad)));
    plant.step(double(o.rudder_rad), dt_s);
    peak = dir > 0 ? std::fmax(peak, plant.psi_rad) : std::fmin(peak, plant.psi_rad);
  }
  res.final_error = plant.psi_rad - psi_d;
  res.overshoot = dir * (peak - psi_d);
  return res;
}

inline std::mt19937& rng() {
  static std::mt19937 gen(20240613);
  return gen;
}
inline double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng()); }

}  // namespace auvlos_test
