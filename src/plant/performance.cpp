// Open-loop manoeuvring trials of the plant (see include/auvlos/sim/plant/performance.hpp).
#include "auvlos/sim/plant/performance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "auvlos/sim/plant/vehicle.hpp"

namespace auvlos::sim {
namespace {

constexpr double kTrialStep_s = 0.02;        // RK4 step of the trials [s] (the scenarios' sim.dt_s)
constexpr double kAverageWindow_s = 20.0;    // the turn's figures: mean over the last 20 s [s]
constexpr double kSpeedTolerance_mps = 1e-6; // bisection ends within this [m/s]

// Fly `command` from `state` for `duration_s`; the mean horizontal speed and yaw rate over the
// last kAverageWindow_s.
struct TrialEnd {
  Vec6<double> nu;
  double speed_mps;
  double yaw_rate_radps;
};

TrialEnd fly(const VehicleConfig& vehicle, double start_speed_mps, const ActuatorCommand& command,
             double duration_s) {
  VehiclePlant plant(vehicle, IntegratorOptions{});
  Vec6<double> nu = Vec6<double>::Zero();
  nu[0] = start_speed_mps;
  if (plant.setState(Vec6<double>::Zero(), nu) != PlantStatus::kOk) {
    throw std::runtime_error("performance trial: the plant refused the start state");
  }
  const auto steps = static_cast<long>(std::lround(duration_s / kTrialStep_s));
  const auto window = static_cast<long>(std::lround(kAverageWindow_s / kTrialStep_s));
  double speed_sum = 0.0;
  double rate_sum = 0.0;
  for (long k = 0; k < steps; ++k) {
    const PlantStatus st = plant.step(command, Current{}, kTrialStep_s);
    if (st != PlantStatus::kOk) {
      throw std::runtime_error(std::string("performance trial: the plant refused a step (") + toString(st) + ")");
    }
    if (k >= steps - window) {
      const Vec6<double>& v = plant.nu();
      speed_sum += std::hypot(v[0], v[1]);  // |(u, v)|, level: the horizontal speed
      rate_sum += v[5];
    }
  }
  const double n = static_cast<double>(std::min(window, steps));
  return TrialEnd{plant.nu(), speed_sum / n, rate_sum / n};
}

}  // namespace

SteadySpeed measureSteadySpeed(const VehicleConfig& vehicle, double rpm) {
  const double limit = vehicle.params.rpm_limit;
  const double n = std::clamp(rpm, -limit, limit);
  ActuatorCommand c;
  c.rpm = n;
  const TrialEnd end = fly(vehicle, 0.0, c, kPerformanceSettleTime_s);
  return SteadySpeed{n, end.nu[0]};
}

double rpmForSteadySpeed(const VehicleConfig& vehicle, double speed_mps) {
  const double top = measureSteadySpeed(vehicle, vehicle.params.rpm_limit).speed_mps;
  if (!(speed_mps > 0.0 && speed_mps <= top)) {
    throw std::invalid_argument("speed " + std::to_string(speed_mps) + " m/s: not in (0, " + std::to_string(top) +
                                "], the steady speed range of the plant");
  }
  double lo = 0.0;
  double hi = vehicle.params.rpm_limit;
  while (hi - lo > 1e-3) {  // the speed is monotonic in rpm; 1e-3 rpm is far below 1e-6 m/s
    const double mid = 0.5 * (lo + hi);
    const double u = measureSteadySpeed(vehicle, mid).speed_mps;
    (u < speed_mps ? lo : hi) = mid;
    if (std::fabs(u - speed_mps) < kSpeedTolerance_mps) {
      return mid;
    }
  }
  return 0.5 * (lo + hi);
}

SteadyTurn measureFullRudderTurn(const VehicleConfig& vehicle, double approach_speed_mps) {
  SteadyTurn t;
  t.approach_speed_mps = approach_speed_mps;
  t.rpm = rpmForSteadySpeed(vehicle, approach_speed_mps);
  t.rudder_rad = vehicle.params.rudder_limit_rad;
  ActuatorCommand c;
  c.rpm = t.rpm;
  c.rudder_rad = t.rudder_rad;
  const TrialEnd end = fly(vehicle, approach_speed_mps, c, kPerformanceSettleTime_s);
  t.speed_mps = end.speed_mps;
  t.yaw_rate_radps = end.yaw_rate_radps;
  t.radius_m = end.speed_mps / std::fabs(end.yaw_rate_radps);
  return t;
}

}  // namespace auvlos::sim
