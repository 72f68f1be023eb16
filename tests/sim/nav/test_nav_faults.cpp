// Navigation faults: the seeded injector's four fault types and noise, and closed-loop runs
// with each fault: no non-finite command, the fault reported, the mission completed.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "auvlos/sim/nav/nav_faults.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

using auvlos::NavState;
using auvlos::Vec3;
using auvlos::sim::NavFault;
using auvlos::sim::NavFaultInjector;
using auvlos::sim::NavFaultType;
using auvlos::sim::NavigationConfig;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

NavState<double> truthAt(double t_s) {
  NavState<double> s;
  s.pos_ned = Vec3<double>(1.3 * t_s, 0.0, 5.0);
  s.heading_rad = 0.01 * t_s;
  s.surge_mps = 1.3;
  return s;
}

NavigationConfig withFault(NavFaultType type, Vec3<double> offset = Vec3<double>::Zero()) {
  NavigationConfig c;
  NavFault f;
  f.type = type;
  f.t_s = 1.0;
  f.duration_s = 0.5;
  f.offset_m = offset;
  c.faults.push_back(f);
  return c;
}

struct Capture : auvlos::sim::Observer {
  void onSample(const auvlos::sim::TickSample& s) override { samples.push_back(s); }
  std::vector<auvlos::sim::TickSample> samples;
};

}  // namespace

TEST_CASE("a drop repeats the last delivered sample whole", "[nav]") {
  NavFaultInjector inj(withFault(NavFaultType::kDrop), 1);
  const auto before = inj.sample(0.9, truthAt(0.9));
  for (const double t : {1.0, 1.2, 1.49}) {
    const auto s = inj.sample(t, truthAt(t));
    CHECK(s.pos_ned == before.pos_ned);
    CHECK(s.heading_rad == before.heading_rad);
    CHECK(inj.faultActive(t));
  }
  CHECK(inj.sample(1.5, truthAt(1.5)).pos_ned == truthAt(1.5).pos_ned);  // [t_s, t_s + duration_s)
  CHECK_FALSE(inj.faultActive(1.5));
}

TEST_CASE("a freeze sticks the position and keeps the attitude live", "[nav]") {
  NavFaultInjector inj(withFault(NavFaultType::kFreeze), 1);
  const auto first = inj.sample(1.0, truthAt(1.0));
  CHECK(first.pos_ned == truthAt(1.0).pos_ned);
  const auto later = inj.sample(1.4, truthAt(1.4));
  CHECK(later.pos_ned == truthAt(1.0).pos_ned);
  CHECK(later.heading_rad == truthAt(1.4).heading_rad);
}

TEST_CASE("a nan fault corrupts the position and a jump offsets it", "[nav]") {
  NavFaultInjector nan_inj(withFault(NavFaultType::kNan), 1);
  CHECK(std::isnan(nan_inj.sample(1.2, truthAt(1.2)).pos_ned.x()));
  CHECK(std::isfinite(nan_inj.sample(2.0, truthAt(2.0)).pos_ned.x()));
  NavFaultInjector jump_inj(withFault(NavFaultType::kJump, Vec3<double>(0, 8, -1)), 1);
  const Vec3<double> d = jump_inj.sample(1.2, truthAt(1.2)).pos_ned - truthAt(1.2).pos_ned;
  CHECK(d == Vec3<double>(0, 8, -1));
}

TEST_CASE("navigation noise is reproducible for a seed and has its standard deviation", "[nav]") {
  NavigationConfig c;
  c.noise_pos_m = 0.5;
  c.noise_heading_rad = 0.01;
  NavFaultInjector a(c, 3);
  NavFaultInjector b(c, 3);
  NavFaultInjector other(c, 4);
  double sum_sq = 0.0;
  double heading_sq = 0.0;
  bool differs = false;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    const double t = 0.02 * k;
    const auto sa = a.sample(t, truthAt(t));
    const auto sb = b.sample(t, truthAt(t));
    REQUIRE(sa.pos_ned == sb.pos_ned);
    differs = differs || other.sample(t, truthAt(t)).pos_ned != sa.pos_ned;
    sum_sq += (sa.pos_ned - truthAt(t).pos_ned).squaredNorm();
    heading_sq += std::pow(sa.heading_rad - truthAt(t).heading_rad, 2);
  }
  CHECK(differs);
  // Per axis 0.5 m: E|noise|^2 = 3 * 0.25; 60,000 draws give a relative error well below 3 %.
  CHECK_THAT(sum_sq / n, WithinRel(0.75, 0.03));
  CHECK_THAT(std::sqrt(heading_sq / n), WithinRel(0.01, 0.03));
}

TEST_CASE("without noise the truth is delivered as it is, and one channel's noise does not depend on the other's",
          "[nav]") {
  NavFaultInjector quiet(NavigationConfig{}, 3);
  NavigationConfig both;
  both.noise_pos_m = 0.5;
  both.noise_heading_rad = 0.01;
  NavigationConfig position_only = both;
  position_only.noise_heading_rad = 0.0;
  NavigationConfig heading_only = both;
  heading_only.noise_pos_m = 0.0;
  NavFaultInjector a(both, 3);
  NavFaultInjector b(position_only, 3);
  NavFaultInjector c(heading_only, 3);
  for (int k = 0; k < 1000; ++k) {
    const double t = 0.02 * k;
    const NavState<double> truth = truthAt(t);
    const auto q = quiet.sample(t, truth);
    REQUIRE(q.pos_ned == truth.pos_ned);
    REQUIRE(q.heading_rad == truth.heading_rad);
    const auto sa = a.sample(t, truth);
    const auto sb = b.sample(t, truth);
    const auto sc = c.sample(t, truth);
    // The same draws in the same order whichever deviation is zero.
    REQUIRE(sb.pos_ned == sa.pos_ned);
    REQUIRE(sb.heading_rad == truth.heading_rad);
    REQUIRE(sc.heading_rad == sa.heading_rad);
    REQUIRE(sc.pos_ned == truth.pos_ned);
    REQUIRE(sa.pos_ned != truth.pos_ned);
  }
}

TEST_CASE("each navigation fault is reported and flown through without a non-finite command", "[nav]") {
  struct Case {
    const char* fault;
    const char* health;  // what the log must show during it
  };
  const auto c = GENERATE(Case{"{type: drop, t_s: 30, duration_s: 3}", "stale"},
                          Case{"{type: freeze, t_s: 30, duration_s: 3}", "stale"},
                          Case{"{type: nan, t_s: 30, duration_s: 1}", "non_finite"},
                          Case{"{type: jump, t_s: 30, duration_s: 20, offset_m: [0, 6, 0]}", "jump"});
  CAPTURE(c.fault);
  const std::string text = std::string(R"(initial: {position_ned_m: [0, 0, 5], speed_mps: 1.3}
waypoints: [[0, 0, 5], [120, 0, 5]]
navigation:
  noise_pos_m: 0.1
  faults: [)") + c.fault + "]\nsim: {t_max_s: 300, log_rate_hz: 50}\n";
  const auto s = auvlos::sim::loadScenarioFromString(text, "faults.yaml");
  Capture cap;
  const auto r = auvlos::sim::runScenario(s, cap);
  CHECK(r.status == auvlos::sim::MissionStatus::kCompleted);
  int reported = 0;
  int held = 0;
  for (const auto& smp : cap.samples) {
    REQUIRE(std::isfinite(smp.commands[0]));
    REQUIRE(std::isfinite(smp.commands[1]));
    REQUIRE(std::isfinite(smp.commands[2]));
    REQUIRE(std::isfinite(smp.psi_d_rad));
    reported += std::string(smp.nav_health) == c.health ? 1 : 0;
    held += std::string(smp.nav_action) == "hold" ? 1 : 0;
    if (smp.t_s < 30.0 - 1e-9) {
      REQUIRE(std::string(smp.nav_health) == "ok");  // noise alone raises nothing
    }
  }
  CHECK(reported > 0);
  const auto& sum = r.summary;
  CHECK(sum.nav_fault_ticks > 0);
  if (std::string(c.health) == "non_finite") {
    CHECK(held == 50);  // 1 s at 50 Hz, every tick logged
    CHECK(sum.nav_non_finite_ticks == 50);
    CHECK(sum.nav_held_ticks == 50);
  } else if (std::string(c.health) == "stale") {
    // Dead-reckoned from the first repeated fix; stale after 1 s of the 3 s fault.
    CHECK(sum.nav_dead_reckoned_ticks >= 149);
    CHECK(sum.nav_stale_ticks >= 99);
    CHECK(sum.nav_stale_ticks <= 101);
  } else {
    // The jump and its end are each taken over after 10 consistent fixes.
    CHECK(sum.nav_jumps_accepted == 2);
    CHECK(sum.nav_jump_ticks == 18);
  }
}
