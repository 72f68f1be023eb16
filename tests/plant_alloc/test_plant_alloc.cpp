// Proof that stepping a vehicle's plant never allocates (vehicle.hpp: "allocation-free per
// step"): every global operator new and malloc-family call in this executable is counted
// while each registered model flies 10,000 RK4 steps and 200 dopri5 steps with its allocation.
#include "support/alloc_count.hpp"

#include <catch2/catch.hpp>

#include "auvlos/sim/plant/vehicle.hpp"

namespace {

using auvlos::Vec6;
using auvlos::sim::ActuatorCommand;
using auvlos::sim::Current;
using auvlos::sim::Integrator;
using auvlos::sim::IntegratorOptions;
using auvlos::sim::PlantStatus;
using auvlos::sim::VehicleConfig;
using auvlos::sim::VehicleModel;
using auvlos::sim::VehiclePlant;

/// Steps of a manoeuvre (rudder and stern plane varying, a current) on one model.
Counts flyCounted(VehicleModel model, Integrator method, int steps) {
  VehicleConfig config;
  config.model = model;
  IntegratorOptions options;
  options.method = method;
  VehiclePlant plant(config, options);  // constructing allocates: not counted
  Vec6<double> eta = Vec6<double>::Zero();
  eta(2) = 10.0;
  Vec6<double> nu = Vec6<double>::Zero();
  nu(0) = 1.3;
  REQUIRE(plant.setState(eta, nu) == PlantStatus::kOk);
  int failures = 0;
  double sink = 0.0;
  const Counts counts = countAllocations([&] {
    for (int k = 0; k < steps; ++k) {
      const double s = std::sin(0.01 * k);
      const ActuatorCommand cmd{0.2 * s, -0.1 * s, 900.0};
      failures += plant.step(cmd, Current{0.3, 1.0}, 0.02) == PlantStatus::kOk ? 0 : 1;
      sink += plant.actuators(cmd).fin_rad[0] + plant.eta()(5);
    }
  });
  CHECK(failures == 0);
  CHECK(std::isfinite(sink));
  return counts;
}

}  // namespace

TEST_CASE("a plant step allocates nothing for every vehicle and integrator", "[plant][alloc]") {
  for (const VehicleModel model : {VehicleModel::kRemus100, VehicleModel::kTorpedo}) {
    INFO(auvlos::sim::toString(model));
    CHECK(flyCounted(model, Integrator::kRk4, 10000).allocations == 0);
    CHECK(flyCounted(model, Integrator::kDopri5, 200).allocations == 0);
  }
  // The counter works: an allocation inside the window is seen (operator new and its malloc).
  const Counts seen = countAllocations([] { delete new int(1); });
  CHECK(seen.allocations >= 1);
}
