// Tests of the seeded Gauss–Markov ocean current.
#include <cmath>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "auvlos/sim/plant/current.hpp"

namespace {

using auvlos::sim::Current;
using auvlos::sim::CurrentModel;
using auvlos::sim::CurrentModelParams;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

CurrentModelParams varying(std::uint64_t seed) {
  CurrentModelParams p;
  p.mean_speed_mps = 0.4;
  p.mean_direction_rad = 1.0;
  p.time_constant_s = 50.0;
  p.speed_stddev_mps = 0.05;
  p.direction_stddev_rad = 0.1;
  p.max_speed_deviation_mps = 10.0;  // effectively unbounded for the statistics
  p.max_direction_deviation_rad = 10.0;
  p.seed = seed;
  return p;
}

std::vector<Current> samples(CurrentModel& model, int count, double dt_s) {
  std::vector<Current> out;
  out.reserve(std::size_t(count));
  for (int k = 0; k < count; ++k) {
    out.push_back(model.sample(dt_s));
  }
  return out;
}

}  // namespace

TEST_CASE("the same seed gives the same current and another seed a different one", "[current]") {
  CurrentModel a(varying(7));
  CurrentModel b(varying(7));
  CurrentModel c(varying(8));
  const auto sa = samples(a, 1000, 0.5);
  const auto sb = samples(b, 1000, 0.5);
  const auto sc = samples(c, 1000, 0.5);
  int differing = 0;
  for (std::size_t k = 0; k < sa.size(); ++k) {
    CHECK(sa[k].speed_mps == sb[k].speed_mps);
    CHECK(sa[k].direction_rad == sb[k].direction_rad);
    differing += sa[k].speed_mps != sc[k].speed_mps ? 1 : 0;
  }
  CHECK(differing > 990);
  // reset() replays the sequence from the start.
  a.reset();
  CHECK(a.current().speed_mps == 0.4);
  CHECK(a.sample(0.5).speed_mps == sa[0].speed_mps);
}

TEST_CASE("without noise the current is the constant mean", "[current]") {
  CurrentModelParams p;
  p.mean_speed_mps = 0.3;
  p.mean_direction_rad = -2.0;
  CurrentModel model(p);
  for (const Current& c : samples(model, 100, 1.0)) {
    CHECK(c.speed_mps == 0.3);
    CHECK(c.direction_rad == -2.0);
  }
}

TEST_CASE("the varying current stays within its bounds and never reverses", "[current]") {
  CurrentModelParams p = varying(42);
  p.mean_speed_mps = 0.1;
  p.speed_stddev_mps = 0.5;  // far wider than the bounds: clipping is exercised
  p.direction_stddev_rad = 1.0;
  p.max_speed_deviation_mps = 0.2;
  p.max_direction_deviation_rad = 0.3;
  CurrentModel model(p);
  int at_speed_bound = 0;
  for (const Current& c : samples(model, 20000, 5.0)) {
    CHECK(c.speed_mps >= 0.0);
    CHECK(c.speed_mps <= 0.3 + 1e-12);
    CHECK(std::abs(c.direction_rad - p.mean_direction_rad) <= 0.3 + 1e-12);
    at_speed_bound += (c.speed_mps == 0.0 || std::abs(c.speed_mps - 0.3) < 1e-12) ? 1 : 0;
  }
  CHECK(at_speed_bound > 100);
}

TEST_CASE("the current has the Gauss-Markov spread and correlation", "[current]") {
  // Stationary std σ and lag-1 autocorrelation e^{-dt/τ} of a first-order Gauss–Markov
  // process; with 100000 samples of correlation 0.905 the estimates hold to a few percent.
  CurrentModel model(varying(2024));
  const double dt = 5.0;
  const int n = 100000;
  const auto s = samples(model, n, dt);
  double sum = 0.0;
  double sum2 = 0.0;
  double lag = 0.0;
  for (int k = 0; k < n; ++k) {
    const double x = s[std::size_t(k)].speed_mps - 0.4;
    sum += x;
    sum2 += x * x;
    if (k > 0) {
      lag += x * (s[std::size_t(k - 1)].speed_mps - 0.4);
    }
  }
  const double mean = sum / n;
  const double var = sum2 / n;
  CHECK_THAT(mean, WithinAbs(0.0, 0.003));
  CHECK_THAT(std::sqrt(var), WithinRel(0.05, 0.05));
  CHECK_THAT(lag / (n - 1) / var, WithinAbs(std::exp(-dt / 50.0), 0.01));
}

TEST_CASE("a bad time step leaves the current unchanged", "[current]") {
  CurrentModel model(varying(3));
  const Current first = model.sample(1.0);
  CHECK(model.sample(0.0).speed_mps == first.speed_mps);
  CHECK(model.sample(-1.0).speed_mps == first.speed_mps);
  CHECK(model.sample(std::nan("")).direction_rad == first.direction_rad);
}

TEST_CASE("invalid current parameters are rejected with the field name", "[current]") {
  CurrentModelParams p;
  p.time_constant_s = 0.0;
  CHECK_THROWS_WITH(CurrentModel(p), Catch::Contains("time_constant_s"));
  p = CurrentModelParams{};
  p.mean_speed_mps = -0.1;
  CHECK_THROWS_WITH(CurrentModel(p), Catch::Contains("mean_speed_mps"));
  p = CurrentModelParams{};
  p.speed_stddev_mps = std::nan("");
  CHECK_THROWS_AS(CurrentModel(p), std::invalid_argument);
}
