// Tests of the free surface (include/auvlos/sim/plant/free_surface.hpp) and of the plant at it:
// the submerged share of the hull's section against a numerical integral of its chords, a
// buoyant vehicle floating where its submerged share carries its weight, no thrust and no fin
// force out of the water.
#include <algorithm>
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "auvlos/sim/plant/free_surface.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/plant/torpedo.hpp"

namespace {

using auvlos::sim::ActuatorCommand;
using auvlos::sim::Current;
using auvlos::sim::makeRemus100;
using auvlos::sim::Plant;
using auvlos::sim::PlantState;
using auvlos::sim::PlantStatus;
using auvlos::sim::Remus100Params;
using auvlos::sim::submergedFraction;
using Catch::Matchers::WithinAbs;

constexpr double kPi = 3.141592653589793;

/// The share of a circle of radius r, centre at depth z, below the surface z = 0: the chords
/// 2 sqrt(r^2 - y^2) at depths z + y > 0 summed (midpoint rule), over pi r^2.
double chordIntegral(double depth_m, double r) {
  constexpr int kSteps = 200000;
  const double dy = 2.0 * r / kSteps;
  double area = 0.0;
  for (int i = 0; i < kSteps; ++i) {
    const double y = -r + (i + 0.5) * dy;  // > 0 below the centre
    if (depth_m + y > 0.0) {
      area += 2.0 * std::sqrt(r * r - y * y) * dy;
    }
  }
  return area / (kPi * r * r);
}

}  // namespace

TEST_CASE("the submerged share of the hull section is the circular segment under water", "[plant][surface]") {
  const double r = 0.095;
  CHECK(submergedFraction(r, r) == 1.0);   // top of the hull at the surface
  CHECK(submergedFraction(10.0, r) == 1.0);
  CHECK(submergedFraction(-r, r) == 0.0);  // bottom of the hull at the surface
  CHECK(submergedFraction(-1.0, r) == 0.0);
  CHECK_THAT(submergedFraction(0.0, r), WithinAbs(0.5, 1e-15));
  for (const double z : {-0.09, -0.05, -0.01, 0.02, 0.057, 0.08, 0.094}) {
    INFO("depth " << z << " m");
    // The integral cuts its strips at the waterline to one strip: 2r/N x 2r / (pi r^2) < 1e-5.
    CHECK_THAT(submergedFraction(z, r), WithinAbs(chordIntegral(z, r), 1e-5));
    CHECK_THAT(submergedFraction(z, r) + submergedFraction(-z, r), WithinAbs(1.0, 1e-12));  // symmetric
  }
  CHECK(std::isnan(submergedFraction(std::numeric_limits<double>::quiet_NaN(), r)));
}

TEST_CASE("a buoyant vehicle floats where its submerged share carries its weight", "[plant][surface]") {
  // +50 N net buoyancy, at rest 1 m deep: it rises, breaks the surface and settles where the
  // buoyancy f B equals the weight W. The heave mode is lightly damped (linear damping,
  // T = 20 s): the mean depth over the last 40 s is the equilibrium. Never fully out of the
  // water (buoyancy vanishes as the hull leaves it).
  Remus100Params p;
  p.net_buoyancy_n = 50.0;
  Plant plant(makeRemus100(p));
  PlantState x;
  x.eta(2) = 1.0;
  REQUIRE(plant.setState(x) == PlantStatus::kOk);
  const double r = 0.5 * p.diameter_m;
  const double share = plant.model().weight_n / plant.model().buoyancy_n;
  double lo = -r;  // the depth where the chord integral equals W / B, by bisection
  double hi = r;
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chordIntegral(mid, r) < share ? lo : hi) = mid;
  }
  const double z_float = 0.5 * (lo + hi);
  double shallowest = 1.0;
  double sum = 0.0;
  int n = 0;
  for (int k = 0; k < 20000; ++k) {  // 400 s
    REQUIRE(plant.step(ActuatorCommand{}, Current{}, 0.02) == PlantStatus::kOk);
    shallowest = std::min(shallowest, plant.state().eta(2));
    if (k >= 18000) {
      sum += plant.state().eta(2);
      ++n;
    }
  }
  INFO("float depth " << sum / n << " m, expected " << z_float << " m; shallowest " << shallowest << " m");
  CHECK(z_float > 0.0);          // W/B = 0.86 > 1/2: the centre stays under water
  CHECK(z_float < r);            // and the hull's top is out
  CHECK_THAT(sum / n, WithinAbs(z_float, 2e-3));
  CHECK(shallowest > -r);
}

TEST_CASE("out of the water the propeller pushes nothing and the rudder turns nothing", "[plant][surface]") {
  const auto model = makeRemus100();
  PlantState x;
  x.nu(0) = 1.3;
  x.rpm = 1000.0;
  x.rudder_rad = 0.2;
  const ActuatorCommand c{0.2, 0.0, 1000.0};
  PlantState idle = x;
  idle.rpm = 0.0;
  idle.rudder_rad = 0.0;
  const ActuatorCommand idle_c{};
  // Deep: thrust and rudder act (surge and yaw accelerations differ from the idle state's).
  x.eta(2) = idle.eta(2) = 10.0;
  auto a = auvlos::sim::stateDerivative(model, x, c, Current{});
  auto b = auvlos::sim::stateDerivative(model, idle, idle_c, Current{});
  CHECK(a.nu(0) - b.nu(0) > 0.05);
  CHECK(std::fabs(a.nu(5) - b.nu(5)) > 0.05);
  // Hull (and tail) a diameter above the surface: no difference at all.
  x.eta(2) = idle.eta(2) = -0.2;
  a = auvlos::sim::stateDerivative(model, x, c, Current{});
  b = auvlos::sim::stateDerivative(model, idle, idle_c, Current{});
  CHECK(a.nu(0) == b.nu(0));
  CHECK(a.nu(5) == b.nu(5));
}

TEST_CASE("out of the water the torpedo's fins lift nothing and under water they do", "[plant][surface][torpedo]") {
  const auto model = auvlos::sim::makeTorpedo();
  auvlos::sim::TorpedoState x;
  x.nu(0) = 1.3;
  x.fin_rad = {0.2, -0.2, 0.0, 0.0};  // a rudder pair deflected: a yaw moment under water
  auvlos::sim::TorpedoState idle = x;
  idle.fin_rad = {};
  const auvlos::sim::TorpedoCommand c{};
  x.eta(2) = idle.eta(2) = 10.0;
  auto a = auvlos::sim::stateDerivative(model, x, c, Current{});
  auto b = auvlos::sim::stateDerivative(model, idle, c, Current{});
  CHECK(std::fabs(a.nu(5) - b.nu(5)) > 0.05);
  // The whole hull, fins included, a diameter above the surface: the fins give nothing.
  x.eta(2) = idle.eta(2) = -0.2;
  a = auvlos::sim::stateDerivative(model, x, c, Current{});
  b = auvlos::sim::stateDerivative(model, idle, c, Current{});
  CHECK(a.nu == b.nu);
}
