// BasicPlant's definitions (see include/auvlos/sim/plant/plant.hpp), included by the file of
// each vehicle model that instantiates it.
#pragma once

#include <cmath>
#include <exception>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

#include "auvlos/sim/plant/plant.hpp"

namespace auvlos::sim {
namespace plant_detail {

namespace odeint = boost::numeric::odeint;

// The ODE right-hand side with the command and current held over the step.
template <class Vehicle>
struct HeldInputSystem {
  const typename Vehicle::Model* model;
  typename Vehicle::Command command;
  Current current;

  // The derivative at x, given the trigonometry of its Euler angles x(3..5).
  void operator()(const typename Vehicle::Vector& x, typename Vehicle::Vector& dxdt,
                  const AttitudeTrig& trig) const noexcept {
    dxdt = Vehicle::toVector(Vehicle::derivative(*model, Vehicle::fromVector(x), command, current, trig));
  }
  // Odeint's signature: the trigonometry by libm.
  void operator()(const typename Vehicle::Vector& x, typename Vehicle::Vector& dxdt, double /*t*/) const noexcept {
    (*this)(x, dxdt, attitudeTrig(x.template head<6>()));
  }
};

// One classical Runge–Kutta step of x over dt with the system's inputs held, written out in
// the operation order of Boost.Odeint's runge_kutta4 (vector_space_algebra), without its
// stage bookkeeping and copies:
//   k1 = f(x), k2 = f(x + (dt/2) k1), k3 = f(x + (dt/2) k2), k4 = f(x + dt k3),
//   x + (dt/6) k1 + (dt/3) k2 + (dt/3) k3 + (dt/6) k4 (odeint's 0 · k terms add nothing).
// The attitude's trigonometry is taken from libm at x and carried to the three other stages
// by angle addition (attitudeTrigNear): within a few ulp of libm's, so the step equals
// odeint's within rounding.
template <class System, class Vector>
void rk4Step(const System& system, Vector& x, double dt) noexcept {
  const double half = 0.5 * dt;
  const double sixth = (1.0 / 6.0) * dt;
  const double third = (1.0 / 3.0) * dt;
  const Vec6<double> eta = x.template head<6>();
  const AttitudeTrig trig = attitudeTrig(eta);
  const auto stage = [&](const Vector& y, Vector& k) {
    system(y, k, attitudeTrigNear(trig, eta, y.template head<6>()));
  };
  Vector k1;
  Vector k2;
  Vector k3;
  Vector k4;
  system(x, k1, trig);
  stage(x + half * k1, k2);
  stage(x + half * k2, k3);
  stage(x + dt * k3, k4);
  x = x + sixth * k1 + third * k2 + third * k3 + sixth * k4;
}

template <class Vector>
bool pitchSingular(const Vector& x) {
  return !(std::abs(x(4)) < kPitchSingularLimitRad);
}

}  // namespace plant_detail

template <class Vehicle>
BasicPlant<Vehicle>::BasicPlant(const Model& model, const IntegratorOptions& options)
    : model_(model), options_(options) {
  const auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (options.method == Integrator::kDopri5 &&
      !(positive(options.abs_tolerance) && positive(options.rel_tolerance))) {
    throw std::invalid_argument("IntegratorOptions: dopri5 tolerances must be finite and > 0");
  }
}

template <class Vehicle>
PlantStatus BasicPlant<Vehicle>::setState(const State& state) noexcept {
  const typename Vehicle::Vector x = Vehicle::toVector(state);
  if (!x.allFinite()) {
    return PlantStatus::kNonFiniteInput;
  }
  if (plant_detail::pitchSingular(x)) {
    return PlantStatus::kPitchSingular;
  }
  state_ = state;
  return PlantStatus::kOk;
}

template <class Vehicle>
PlantStatus BasicPlant<Vehicle>::step(const Command& command, const Current& current, double dt_s) noexcept {
  namespace odeint = plant_detail::odeint;
  using Vector = typename Vehicle::Vector;
  using std::isfinite;
  if (!(Vehicle::finite(command) && isfinite(current.speed_mps) && isfinite(current.direction_rad) &&
        isfinite(dt_s))) {
    return PlantStatus::kNonFiniteInput;
  }
  if (!(dt_s > 0.0)) {
    return PlantStatus::kInvalidParameter;
  }
  const plant_detail::HeldInputSystem<Vehicle> system{&model_, command, current};
  Vector x = Vehicle::toVector(state_);
  if (options_.method == Integrator::kRk4) {
    plant_detail::rk4Step(system, x, dt_s);
  } else {
    try {
      // odeint copies its freshly constructed (deliberately uninitialised) work vectors here;
      // GCC flags that copy although every vector is written before it is read.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
      using Dopri5 = odeint::runge_kutta_dopri5<Vector, double, Vector, double, odeint::vector_space_algebra>;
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
  if (plant_detail::pitchSingular(x)) {
    return PlantStatus::kPitchSingular;
  }
  state_ = Vehicle::fromVector(x);
  time_s_ += dt_s;
  return PlantStatus::kOk;
}

}  // namespace auvlos::sim
