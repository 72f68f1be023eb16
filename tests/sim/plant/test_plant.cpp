// Tests of the integrated REMUS 100 plant: published steady speeds, RK4 order, depth
// holding, buoyancy, drift with a current, turn and dive directions, and the guards.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
#include <catch2/catch.hpp>

#include "auvlos/sim/plant/plant.hpp"

namespace {

using auvlos::sim::ActuatorCommand;
using auvlos::sim::Current;
using auvlos::sim::Integrator;
using auvlos::sim::IntegratorOptions;
using auvlos::sim::kPitchSingularLimitRad;
using auvlos::sim::makeRemus100;
using auvlos::sim::Plant;
using auvlos::sim::PlantState;
using auvlos::sim::PlantStatus;
using auvlos::sim::PlantVector;
using auvlos::sim::Remus100Model;
using auvlos::sim::Remus100Params;
using auvlos::sim::fromVector;
using auvlos::sim::stateDerivative;
using auvlos::sim::toVector;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kDegToRad = 3.141592653589793 / 180.0;

PlantState levelAt(double depth_m, double u_mps, double rpm) {
  PlantState s;
  s.eta << 0.0, 0.0, depth_m, 0.0, 0.0, 0.0;
  s.nu << u_mps, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.rpm = rpm;
  return s;
}

// Run a plant for duration_s with a constant command; REQUIREs every step to succeed.
void run(Plant& plant, const ActuatorCommand& cmd, const Current& current, double dt_s, double duration_s) {
  const int steps = int(std::lround(duration_s / dt_s));
  for (int k = 0; k < steps; ++k) {
    const PlantStatus status = plant.step(cmd, current, dt_s);
    if (status != PlantStatus::kOk) {
      FAIL("step " << k << " returned " << auvlos::sim::toString(status));
    }
  }
}

// A manoeuvre with fins and propeller varying, commands piecewise constant on a 0.04 s grid
// so every step size below sees the same input; returns the final state vector.
PlantVector manoeuvre(const IntegratorOptions& options, double dt_s) {
  Plant plant(makeRemus100(), options);
  REQUIRE(plant.setState(levelAt(10.0, 1.4, 900.0)) == PlantStatus::kOk);
  constexpr double kHold = 0.04;
  const int steps = int(std::lround(20.0 / dt_s));
  for (int k = 0; k < steps; ++k) {
    const double t = std::floor(k * dt_s / kHold + 1e-9) * kHold;
    const ActuatorCommand cmd{0.1 * std::sin(0.3 * t), 0.08 * std::sin(0.2 * t + 0.5),
                              1000.0 + 200.0 * std::sin(0.1 * t)};
    REQUIRE(plant.step(cmd, Current{0.3, 1.0}, dt_s) == PlantStatus::kOk);
  }
  return toVector(plant.state());
}

}  // namespace

TEST_CASE("777 rpm gives the mission speed of 1.30 m/s", "[plant]") {
  Plant plant(makeRemus100());
  REQUIRE(plant.setState(levelAt(10.0, 0.0, 777.0)) == PlantStatus::kOk);
  run(plant, ActuatorCommand{0.0, 0.0, 777.0}, Current{}, 0.05, 300.0);
  CHECK_THAT(plant.state().nu(0), WithinRel(1.30, 0.01));
  CHECK_THAT(plant.time_s(), WithinAbs(300.0, 1e-9));
}

TEST_CASE("steady speeds match the published rpm table", "[plant]") {
  // Published steady speeds of the reference remus100 model (fins at zero, no current).
  const auto [rpm, speed] = GENERATE(table<double, double>({{400.0, 0.660},
                                                            {600.0, 1.001},
                                                            {777.0, 1.2996},
                                                            {800.0, 1.338},
                                                            {1000.0, 1.674},
                                                            {1200.0, 2.009},
                                                            {1525.0, 2.554}}));
  INFO("rpm " << rpm);
  Plant plant(makeRemus100());
  REQUIRE(plant.setState(levelAt(10.0, speed, rpm)) == PlantStatus::kOk);
  run(plant, ActuatorCommand{0.0, 0.0, rpm}, Current{}, 0.05, 200.0);
  CHECK_THAT(plant.state().nu(0), WithinRel(speed, 0.01));
  // Steady: the surge acceleration has died out.
  const auto rate = auvlos::sim::stateDerivative(plant.model(), plant.state(),
                                                 ActuatorCommand{0.0, 0.0, rpm}, Current{});
  CHECK(std::abs(rate.nu(0)) < 1e-4);
}

TEST_CASE("RK4 error shrinks about sixteen times when the step halves", "[plant]") {
  const PlantVector reference = manoeuvre(IntegratorOptions{Integrator::kDopri5, 1e-13, 1e-13}, 0.04);
  const double err_coarse = (manoeuvre(IntegratorOptions{}, 0.02) - reference).cwiseAbs().maxCoeff();
  const double err_fine = (manoeuvre(IntegratorOptions{}, 0.01) - reference).cwiseAbs().maxCoeff();
  INFO("errors " << err_coarse << " " << err_fine);
  CHECK(err_coarse < 1e-6);  // far below the reference's forward-Euler drift
  const double ratio = err_coarse / err_fine;
  CHECK(ratio > 12.0);  // fourth order: 2^4 = 16
  CHECK(ratio < 21.0);
}

TEST_CASE("an RK4 step is Boost.Odeint's runge_kutta4 step of the derivative", "[plant]") {
  namespace odeint = boost::numeric::odeint;
  const Remus100Model model = makeRemus100();
  const double dt_s = 0.05;
  // Turning, rolling and pitching at the same time, in a current, fins and rpm moving.
  PlantState s = levelAt(8.0, 1.5, 1100.0);
  s.eta(3) = 0.1;
  s.eta(4) = -0.2;
  s.eta(5) = 3.0;
  s.nu << 1.5, 0.2, -0.1, 0.3, -0.2, 0.4;
  s.rudder_rad = 0.1;
  s.stern_plane_rad = -0.05;
  const ActuatorCommand cmd{-0.2, 0.15, 1400.0};
  const Current current{0.4, 2.0};
  for (int k = 0; k < 50; ++k) {
    const auto system = [&](const PlantVector& x, PlantVector& dxdt, double /*t*/) {
      dxdt = toVector(stateDerivative(model, fromVector(x), cmd, current));
    };
    PlantVector want = toVector(s);
    odeint::runge_kutta4<PlantVector, double, PlantVector, double, odeint::vector_space_algebra>().do_step(
        system, want, 0.0, dt_s);
    Plant plant(model);
    REQUIRE(plant.setState(s) == PlantStatus::kOk);
    REQUIRE(plant.step(cmd, current, dt_s) == PlantStatus::kOk);
    const PlantVector got = toVector(plant.state());
    for (int i = 0; i < got.size(); ++i) {
      INFO("step " << k << ", state element " << i);
      CHECK_THAT(got(i), WithinAbs(want(i), 1e-13 * (1.0 + std::abs(want(i)))));
    }
    s = fromVector(want);
  }
}

TEST_CASE("dopri5 and RK4 agree on a manoeuvre", "[plant]") {
  const PlantVector rk4 = manoeuvre(IntegratorOptions{}, 0.02);
  const PlantVector dopri = manoeuvre(IntegratorOptions{Integrator::kDopri5, 1e-9, 1e-9}, 0.04);
  CHECK((rk4 - dopri).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE("a neutrally buoyant vehicle holds its depth without thrust", "[plant]") {
  SECTION("at rest") {
    Plant plant(makeRemus100());
    REQUIRE(plant.setState(levelAt(20.0, 0.0, 0.0)) == PlantStatus::kOk);
    run(plant, ActuatorCommand{}, Current{}, 0.05, 100.0);
    CHECK_THAT(plant.state().eta(2), WithinAbs(20.0, 1e-12));
    CHECK(plant.state().nu.cwiseAbs().maxCoeff() < 1e-12);
  }
  SECTION("released with a roll and pitch disturbance") {
    // No net vertical force: the CO only moves as the hull swings about its CG 2 cm
    // below, at most 0.02 (1 − cos 11°) ≈ 0.4 mm vertically; the attitude rights itself.
    Plant plant(makeRemus100());
    PlantState s = levelAt(20.0, 0.0, 0.0);
    s.eta(3) = 10.0 * kDegToRad;
    s.eta(4) = 5.0 * kDegToRad;
    REQUIRE(plant.setState(s) == PlantStatus::kOk);
    double max_dz = 0.0;
    for (int k = 0; k < 4000; ++k) {
      REQUIRE(plant.step(ActuatorCommand{}, Current{}, 0.05) == PlantStatus::kOk);
      max_dz = std::max(max_dz, std::abs(plant.state().eta(2) - 20.0));
    }
    CHECK(max_dz < 1e-3);
    CHECK(std::abs(plant.state().eta(3)) < 1e-6);
    CHECK(std::abs(plant.state().eta(4)) < 1e-6);
  }
}

TEST_CASE("positive buoyancy makes the vehicle rise and negative makes it sink", "[plant]") {
  Remus100Params p;
  p.net_buoyancy_n = 2.0;
  Plant light(makeRemus100(p));
  p.net_buoyancy_n = -2.0;
  Plant heavy(makeRemus100(p));
  REQUIRE(light.setState(levelAt(20.0, 0.0, 0.0)) == PlantStatus::kOk);
  REQUIRE(heavy.setState(levelAt(20.0, 0.0, 0.0)) == PlantStatus::kOk);
  run(light, ActuatorCommand{}, Current{}, 0.05, 30.0);
  run(heavy, ActuatorCommand{}, Current{}, 0.05, 30.0);
  CHECK(light.state().eta(2) < 19.5);
  CHECK(heavy.state().eta(2) > 20.5);
  // Nearly mirror images: the same ±2 N against the same drag (the hull-lift term at
  // α = ±90° pushes forward both ways, so the two paths differ slightly).
  CHECK_THAT(20.0 - light.state().eta(2), WithinRel(heavy.state().eta(2) - 20.0, 0.01));
}

TEST_CASE("a vehicle at rest drifts with the current", "[plant]") {
  const double speed = 0.5;
  const double direction = 135.0 * kDegToRad;  // toward the south-east, against the bow
  const Current current{speed, direction};
  Plant plant(makeRemus100());
  REQUIRE(plant.setState(levelAt(10.0, 0.0, 0.0)) == PlantStatus::kOk);
  run(plant, ActuatorCommand{}, current, 0.05, 400.0);
  const auto rate = auvlos::sim::stateDerivative(plant.model(), plant.state(), ActuatorCommand{}, current);
  // Ground velocity (NED) -> the current's velocity; the vehicle is at rest in the water.
  CHECK_THAT(rate.eta(0), WithinAbs(speed * std::cos(direction), 1e-4));
  CHECK_THAT(rate.eta(1), WithinAbs(speed * std::sin(direction), 1e-4));
  CHECK_THAT(rate.eta(2), WithinAbs(0.0, 1e-4));
  CHECK(plant.state().eta(0) < -100.0);
  CHECK(plant.state().eta(1) > 100.0);
}

TEST_CASE("positive rudder turns to starboard and positive stern plane dives", "[plant]") {
  SECTION("rudder") {
    Plant plant(makeRemus100());
    REQUIRE(plant.setState(levelAt(10.0, 1.3, 777.0)) == PlantStatus::kOk);
    run(plant, ActuatorCommand{10.0 * kDegToRad, 0.0, 777.0}, Current{}, 0.02, 10.0);
    CHECK(plant.state().nu(5) > 0.0);  // r > 0
    CHECK(plant.state().eta(5) > 0.2);  // heading increased (clockwise seen from above)
  }
  SECTION("stern plane") {
    Plant plant(makeRemus100());
    REQUIRE(plant.setState(levelAt(10.0, 1.3, 777.0)) == PlantStatus::kOk);
    run(plant, ActuatorCommand{0.0, 5.0 * kDegToRad, 777.0}, Current{}, 0.02, 5.0);
    CHECK(plant.state().eta(4) < 0.0);  // θ < 0: nose down
    CHECK(plant.state().eta(2) > 10.0);  // deeper
  }
}

TEST_CASE("actuator states follow their lags and never pass their limits", "[plant]") {
  Plant plant(makeRemus100());
  REQUIRE(plant.setState(levelAt(10.0, 1.3, 777.0)) == PlantStatus::kOk);
  const double limit = plant.model().params.rudder_limit_rad;
  run(plant, ActuatorCommand{1.0, -1.0, 3000.0}, Current{}, 0.02, 0.1);  // one fin time constant
  // First-order lag towards the clipped command: 1 − e^{-1} of the way after T_δ.
  CHECK_THAT(plant.state().rudder_rad, WithinRel(limit * (1.0 - std::exp(-1.0)), 1e-4));
  run(plant, ActuatorCommand{1.0, -1.0, 3000.0}, Current{}, 0.02, 20.0);
  CHECK(plant.state().rudder_rad <= limit);
  CHECK(plant.state().stern_plane_rad >= -plant.model().params.stern_plane_limit_rad);
  CHECK(plant.state().rpm <= plant.model().params.rpm_limit);
  CHECK_THAT(plant.state().rpm, WithinRel(plant.model().params.rpm_limit, 1e-6));
}

TEST_CASE("a step into the pitch singularity is refused and the state kept", "[plant]") {
  Plant plant(makeRemus100());
  PlantState s = levelAt(10.0, 1.0, 0.0);
  s.eta(4) = kPitchSingularLimitRad - 0.001;
  s.nu(4) = 1.0;  // pitching up at 1 rad/s
  REQUIRE(plant.setState(s) == PlantStatus::kOk);
  const PlantVector before = toVector(plant.state());
  CHECK(plant.step(ActuatorCommand{}, Current{}, 0.02) == PlantStatus::kPitchSingular);
  CHECK((toVector(plant.state()) - before).cwiseAbs().maxCoeff() == 0.0);
  CHECK(plant.time_s() == 0.0);
  // Asking again gives the same answer; it never produces a row past the limit.
  CHECK(plant.step(ActuatorCommand{}, Current{}, 0.02) == PlantStatus::kPitchSingular);
  // A state at the limit is refused outright.
  PlantState vertical = s;
  vertical.eta(4) = 89.0 * kDegToRad;
  CHECK(plant.setState(vertical) == PlantStatus::kPitchSingular);
  vertical.eta(4) = -89.0 * kDegToRad;
  CHECK(plant.setState(vertical) == PlantStatus::kPitchSingular);
  CHECK((toVector(plant.state()) - before).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("non-finite inputs and states are refused and the state kept", "[plant]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  Plant plant(makeRemus100());
  REQUIRE(plant.setState(levelAt(10.0, 1.3, 777.0)) == PlantStatus::kOk);
  run(plant, ActuatorCommand{0.05, 0.0, 777.0}, Current{}, 0.02, 1.0);
  const PlantVector before = toVector(plant.state());
  const double t_before = plant.time_s();
  CHECK(plant.step(ActuatorCommand{nan, 0.0, 777.0}, Current{}, 0.02) == PlantStatus::kNonFiniteInput);
  CHECK(plant.step(ActuatorCommand{0.0, 0.0, inf}, Current{}, 0.02) == PlantStatus::kNonFiniteInput);
  CHECK(plant.step(ActuatorCommand{}, Current{nan, 0.0}, 0.02) == PlantStatus::kNonFiniteInput);
  CHECK(plant.step(ActuatorCommand{}, Current{}, nan) == PlantStatus::kNonFiniteInput);
  CHECK(plant.step(ActuatorCommand{}, Current{}, 0.0) == PlantStatus::kInvalidParameter);
  CHECK(plant.step(ActuatorCommand{}, Current{}, -0.02) == PlantStatus::kInvalidParameter);
  PlantState bad = plant.state();
  bad.nu(2) = nan;
  CHECK(plant.setState(bad) == PlantStatus::kNonFiniteInput);
  CHECK((toVector(plant.state()) - before).cwiseAbs().maxCoeff() == 0.0);
  CHECK(plant.time_s() == t_before);

  // A finite but absurd speed overflows the quadratic drag: the step is refused.
  PlantState absurd = levelAt(10.0, 1e160, 0.0);
  REQUIRE(plant.setState(absurd) == PlantStatus::kOk);
  const PlantVector absurd_vec = toVector(plant.state());
  CHECK(plant.step(ActuatorCommand{}, Current{}, 0.02) == PlantStatus::kNonFiniteState);
  CHECK((toVector(plant.state()) - absurd_vec).cwiseAbs().maxCoeff() == 0.0);
  CHECK(toVector(plant.state()).allFinite());
}

TEST_CASE("dopri5 tolerances must be positive", "[plant]") {
  CHECK_THROWS_AS(Plant(makeRemus100(), IntegratorOptions{Integrator::kDopri5, 0.0, 1e-9}),
                  std::invalid_argument);
  CHECK_THROWS_AS(Plant(makeRemus100(), IntegratorOptions{Integrator::kDopri5, 1e-9, -1.0}),
                  std::invalid_argument);
  CHECK_NOTHROW(Plant(makeRemus100(), IntegratorOptions{Integrator::kDopri5, 1e-9, 1e-9}));
}
