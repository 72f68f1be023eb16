// Odeint stepping of the REMUS 100 plant (see include/auvlos/sim/plant/plant.hpp).
#include "auvlos/sim/plant/plant.hpp"

#include <cmath>
#include <exception>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

namespace auvlos::sim {
namespace {

namespace odeint = boost::numeric::odeint;

using Rk4 = odeint::runge_kutta4<PlantVector, double, PlantVector, double,
                                 odeint::vector_space_algebra>;
using Dopri5 = odeint::runge_kutta_dopri5<PlantVector, double, PlantVector, double,
                                          odeint::vector_space_algebra>;

// The ODE right-hand side with the command and current held over the step.
struct HeldInputSystem {
  const Remus100Model* model;
  ActuatorCommand command;
  Current current;

  void operator()(const PlantVector& x, PlantVector& dxdt, double /*t*/) const noexcept {
    dxdt = toVector(stateDerivative(*model, fromVector(x), command, current));
  }
};

bool pitchSingular(const PlantVector& x) { return !(std::abs(x(4)) < kPitchSingularLimitRad); }

}  // namespace

Plant::Plant(const Remus100Model& model, const IntegratorOptions& options)
    : model_(model), options_(options) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (options.method == Integrator::kDopri5 &&
      !(positive(options.abs_tolerance) && positive(options.rel_tolerance))) {
    throw std::invalid_argument("IntegratorOptions: dopri5 tolerances must be finite and > 0");
  }
}

PlantStatus Plant::setState(const PlantState& state) noexcept {
  const PlantVector x = toVector(state);
  if (!x.allFinite()) {
    return PlantStatus::kNonFiniteInput;
  }
  if (pitchSingular(x)) {
    return PlantStatus::kPitchSingular;
  }
  state_ = state;
  return PlantStatus::kOk;
}

PlantStatus Plant::step(const ActuatorCommand& command, const Current& current, double dt_s) noexcept {
  using std::isfinite;
  if (!(isfinite(command.rudder_rad) && isfinite(command.stern_plane_rad) && isfinite(command.rpm) &&
        isfinite(current.speed_mps) && isfinite(current.direction_rad) && isfinite(dt_s))) {
    return PlantStatus::kNonFiniteInput;
  }
  if (!(dt_s > 0.0)) {
    return PlantStatus::kInvalidParameter;
  }
  const HeldInputSystem system{&model_, command, current};
  PlantVector x = toVector(state_);
  if (options_.method == Integrator::kRk4) {
    Rk4 stepper;
    stepper.do_step(system, x, time_s_, dt_s);
  } else {
    try {
      // odeint copies its freshly constructed (deliberately uninitialised) work vectors here;
      // GCC flags that copy although every vector is written before it is read.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
      auto stepper = odeint::make_controlled(options_.abs_tolerance, options_.rel_tolerance, Dopri5());
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
      odeint::integrate_adaptive(stepper, system, x, time_s_, time_s_ + dt_s, dt_s);
    } catch (const std::exception&) {
      return PlantStatus::kIntegratorFailed;
    }
  }
  if (!x.allFinite()) {
    return PlantStatus::kNonFiniteState;
  }
  if (pitchSingular(x)) {
    return PlantStatus::kPitchSingular;
  }
  state_ = fromVector(x);
  time_s_ += dt_s;
  return PlantStatus::kOk;
}

}  // namespace auvlos::sim
