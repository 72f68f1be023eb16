// The firmware images' guidance-and-control tick (the core Mission with the firmware
// parameters, common/gnc_config.hpp) against hand-worked geometry of the demo mission
// (w0 = (0,0,5), w1 = (40,0,5), w2 = (40,40,10), w3 = (0,40,10); look-ahead 8 m on both
// axes, pitch commands within 0.35 rad).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "common/gnc_table.hpp"

using namespace auvlos::firmware;
using Catch::Matchers::WithinAbs;

namespace {

template <class T>
GncMission<T> demoLoop() {
  static MissionPath<T> mission;  // static: the test is about the loop, not stack usage
  REQUIRE(makeDemoMission(mission) == auvlos::Status::kOk);
  GncMission<T> loop;
  // The probes below jump about the mission to test the geometry; the navigation check
  // (tested in tests/mission) is opened far enough to take every probe as a fix.
  auvlos::MissionParams<T> p = tableParams<T>();
  p.navigation.max_speed_mps = T(1e4);
  REQUIRE(loop.setParams(p) == auvlos::Status::kOk);
  REQUIRE(loop.setPath(mission) == auvlos::Status::kOk);
  return loop;
}

/// One tick at the firmware period, flattened for the checks below.
template <class T>
struct TickResult {
  T rudder_rad, stern_plane_rad, propeller_rpm, heading_cmd_rad, pitch_cmd_rad;
  T cross_track_m, vertical_track_m, lyapunov;
  std::size_t segment;
  auvlos::Status status;
};

template <class T>
TickResult<T> tick(GncMission<T>& loop, const auvlos::NavState<T>& nav) {
  const auvlos::MissionOutput<T> o = loop.update(nav, kControlPeriodS<T>);
  return TickResult<T>{o.command.rudder_rad,       o.command.stern_plane_rad, o.command.rpm,
                 o.guidance.heading_rad,     o.guidance.pitch_rad,      o.guidance.cross_track_m,
                 o.guidance.vertical_track_m, o.guidance.lyapunov,      o.guidance.segment,
                 o.status};
}

template <class T>
auvlos::NavState<T> at(T north, T east, T down) {
  auvlos::NavState<T> nav;
  nav.pos_ned = auvlos::Vec3<T>(north, east, down);
  nav.surge_mps = T(1.3);
  return nav;
}

}  // namespace

TEMPLATE_TEST_CASE("on the first leg the commands follow the LOS geometry", "[firmware]", float,
                   double) {
  using T = TestType;
  GncMission<T> loop = demoLoop<T>();
  const double tol = 1e-5;

  const TickResult<T> on_path = tick(loop, at(T(10), T(0), T(5)));
  CHECK(on_path.status == auvlos::Status::kOk);
  CHECK(on_path.segment == 0);
  CHECK_THAT(static_cast<double>(on_path.cross_track_m), WithinAbs(0.0, tol));
  CHECK_THAT(static_cast<double>(on_path.heading_cmd_rad), WithinAbs(0.0, tol));
  CHECK_THAT(static_cast<double>(on_path.pitch_cmd_rad), WithinAbs(0.0, tol));

  // 8 m to starboard with an 8 m look-ahead: steer 45 degrees to port.
  const TickResult<T> starboard = tick(loop, at(T(10), T(8), T(5)));
  CHECK_THAT(static_cast<double>(starboard.cross_track_m), WithinAbs(8.0, tol));
  CHECK_THAT(static_cast<double>(starboard.heading_cmd_rad), WithinAbs(-std::atan(1.0), tol));
  CHECK_THAT(static_cast<double>(starboard.lyapunov), WithinAbs(32.0, 1e-4));

  // 8 m below the path: nose up by atan(1), limited to the 0.35 rad pitch command.
  const TickResult<T> below = tick(loop, at(T(10), T(0), T(13)));
  CHECK_THAT(static_cast<double>(below.vertical_track_m), WithinAbs(8.0, tol));
  CHECK_THAT(static_cast<double>(below.pitch_cmd_rad), WithinAbs(0.35, tol));
}

TEMPLATE_TEST_CASE("a non-finite sample holds the last command", "[firmware]", float, double) {
  using T = TestType;
  GncMission<T> loop = demoLoop<T>();
  const TickResult<T> good = tick(loop, at(T(12), T(3), T(6)));
  const TickResult<T> bad = tick(loop, at(std::numeric_limits<T>::quiet_NaN(), T(3), T(6)));
  CHECK(bad.status == auvlos::Status::kNonFiniteInput);
  CHECK(bad.rudder_rad == good.rudder_rad);
  CHECK(bad.stern_plane_rad == good.stern_plane_rad);
  CHECK(bad.propeller_rpm == good.propeller_rpm);
  CHECK(bad.heading_cmd_rad == good.heading_cmd_rad);
}

TEMPLATE_TEST_CASE("crossing end planes switches one segment per tick then finishes",
                   "[firmware]", float, double) {
  using T = TestType;
  GncMission<T> loop = demoLoop<T>();
  // Past w1 and even past the end plane of leg 1 -> 2: still only one switch.
  CHECK(tick(loop, at(T(41), T(41), T(10))).segment == 1);
  CHECK(tick(loop, at(T(41), T(41), T(10))).segment == 2);
  const TickResult<T> last = tick(loop, at(T(-1), T(40), T(10)));
  CHECK(last.segment == 2);
  CHECK(last.status == auvlos::Status::kFinished);
  // The last leg heads west.
  CHECK_THAT(std::fabs(static_cast<double>(last.heading_cmd_rad)), WithinAbs(std::acos(-1.0), 1e-5));
}

TEMPLATE_TEST_CASE("every table row gives commands within the actuator limits", "[firmware]",
                   float, double) {
  using T = TestType;
  GncMission<T> loop = demoLoop<T>();
  const auvlos::MissionParams<T> limits = firmwareParams<T>();
  for (const TableInput& row : kTableInputs) {
    const TickResult<T> out = tick(loop, toNavState<T>(row));
    CHECK(std::fabs(out.rudder_rad) <= limits.control.heading_smc.rudder_limit_rad);
    CHECK(std::fabs(out.stern_plane_rad) <= limits.control.pitch.stern_plane_limit_rad);
    CHECK(std::fabs(out.propeller_rpm) <= limits.control.speed.rpm_limit);
    CHECK(std::fabs(out.pitch_cmd_rad) <= limits.guidance.max_pitch_rad);
    CHECK(std::isfinite(out.heading_cmd_rad));
  }
}
