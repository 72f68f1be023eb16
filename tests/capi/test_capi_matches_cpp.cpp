// The C API against the C++ core: the same mission, parameters and navigation inputs go
// through auvlos_step and through Mission directly; every output must be bit-equal.
// The C++ parameters are set here by hand from the C field names, so the test also checks
// the C API's parameter mapping.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "auvlos/auvlos.h"
#include "auvlos/mission/mission.hpp"

namespace {

using Real = auvlos_real_t;
using Follower = auvlos::Mission<Real, AUVLOS_MAX_WAYPOINTS>;
using Params = auvlos::MissionParams<Real>;

struct Waypoint {
  Real north_m, east_m, down_m, speed_mps;
};
constexpr Waypoint kMission[] = {
    {Real(0), Real(0), Real(5), Real(0)},   {Real(50), Real(0), Real(5), Real(0)},
    {Real(50), Real(50), Real(12), Real(1.6)}, {Real(-10), Real(60), Real(8), Real(0)}};

/// Navigation of tick k: a deterministic wander around the mission (no simulation needed:
/// both sides see the same numbers), with a NaN sample and a zero dt now and then.
auvlos_nav_t navOf(int k) {
  const double t = 0.37 * k;
  auvlos_nav_t n{};
  n.north_m = static_cast<Real>(0.6 * k - 40.0 * std::floor(k / 160.0) + 3.0 * std::sin(t));
  n.east_m = static_cast<Real>(0.25 * k * (k > 80 ? 1.0 : 0.1) + 4.0 * std::cos(1.3 * t));
  n.down_m = static_cast<Real>(6.0 + 2.0 * std::sin(0.7 * t));
  n.roll_rad = static_cast<Real>(0.02 * std::sin(t));
  n.pitch_rad = static_cast<Real>(0.1 * std::cos(0.5 * t));
  n.heading_rad = static_cast<Real>(3.0 * std::sin(0.05 * k));
  n.surge_mps = static_cast<Real>(1.2 + 0.2 * std::sin(0.11 * k));
  n.pitch_rate_radps = static_cast<Real>(0.02 * std::cos(t));
  n.yaw_rate_radps = static_cast<Real>(0.05 * std::sin(0.9 * t));
  n.sway_mps = static_cast<Real>(0.1 * std::sin(0.3 * t));
  if (k % 37 == 36) {
    n.east_m = std::numeric_limits<Real>::quiet_NaN();
  }
  return n;
}

Real dtOf(int k) { return k % 53 == 52 ? Real(0) : Real(0.1); }

auvlos::NavState<Real> toCpp(const auvlos_nav_t& n) {
  auvlos::NavState<Real> s;
  s.pos_ned = auvlos::Vec3<Real>(n.north_m, n.east_m, n.down_m);
  s.roll_rad = n.roll_rad;
  s.pitch_rad = n.pitch_rad;
  s.heading_rad = n.heading_rad;
  s.surge_mps = n.surge_mps;
  s.pitch_rate_radps = n.pitch_rate_radps;
  s.yaw_rate_radps = n.yaw_rate_radps;
  s.sway_mps = n.sway_mps;
  return s;
}

/// Every C output field equals the C++ field it reports, bit for bit.
void requireSame(const auvlos_output_t& c, const auvlos::MissionOutput<Real>& o, int k) {
  INFO("tick " << k);
  const auvlos::LosOutput<Real>& g = o.guidance;
  const auvlos::ActuatorCommand<Real>& a = o.command;
  REQUIRE(static_cast<int>(c.status) == static_cast<int>(o.status));
  REQUIRE(c.heading_cmd_rad == g.heading_rad);
  REQUIRE(c.los_pitch_cmd_rad == g.pitch_rad);
  REQUIRE(c.pitch_cmd_rad == a.pitch_cmd_rad);
  REQUIRE(c.depth_cmd_m == o.reference.depth_m);
  REQUIRE(c.speed_cmd_mps == g.speed_mps);
  REQUIRE(c.rudder_rad == a.rudder_rad);
  REQUIRE(c.stern_plane_rad == a.stern_plane_rad);
  REQUIRE(c.propeller_rpm == a.rpm);
  REQUIRE(c.along_track_m == g.along_track_m);
  REQUIRE(c.cross_track_m == g.cross_track_m);
  REQUIRE(c.vertical_track_m == g.vertical_track_m);
  REQUIRE(c.lyapunov_m2 == g.lyapunov);
  REQUIRE(c.lyapunov_rate_m2ps == g.lyapunov_rate);
  REQUIRE(c.segment == g.segment);
  REQUIRE((c.switched != 0) == g.switched);
  REQUIRE((c.finished != 0) == g.finished);
  REQUIRE((c.diverged != 0) == (g.track_error_exceeded || g.progress_stalled));
  REQUIRE(((c.saturated & 1u) != 0) == a.rudder_saturated);
  REQUIRE(((c.saturated & 2u) != 0) == a.stern_plane_saturated);
  REQUIRE(((c.saturated & 4u) != 0) == a.rpm_saturated);
}

/// Fly the same inputs through both; returns how many ticks were valid (kOk or kFinished).
int compareRun(const auvlos_params_t& c_params, const Params& cpp_params) {
  static auvlos_state_t state;  // static: 2 or 4 KiB, not on the test's stack
  REQUIRE(auvlos_init(&state) == AUVLOS_OK);
  REQUIRE(auvlos_set_params(&state, &c_params) == AUVLOS_OK);
  Follower follower;
  REQUIRE(follower.setParams(cpp_params) == auvlos::Status::kOk);
  auvlos::WaypointPath<Real, AUVLOS_MAX_WAYPOINTS> path;
  for (const Waypoint& w : kMission) {
    REQUIRE(auvlos_add_waypoint(&state, w.north_m, w.east_m, w.down_m, w.speed_mps) == AUVLOS_OK);
    const auvlos::Vec3<Real> p(w.north_m, w.east_m, w.down_m);
    REQUIRE((w.speed_mps > Real(0) ? path.add(p, w.speed_mps) : path.add(p)) == auvlos::Status::kOk);
  }
  REQUIRE(auvlos_start(&state) == AUVLOS_OK);
  REQUIRE(follower.setPath(path) == auvlos::Status::kOk);
  int valid = 0;
  for (int k = 0; k < 600; ++k) {
    const auvlos_nav_t nav = navOf(k);
    auvlos_output_t out;
    const auvlos_status_t s = auvlos_step(&state, &nav, dtOf(k), &out);
    const auvlos::MissionOutput<Real> ref = follower.update(toCpp(nav), dtOf(k));
    REQUIRE(s == out.status);
    requireSame(out, ref, k);
    valid += auvlos::isValid(ref.status) ? 1 : 0;
  }
  return valid;
}

}  // namespace

TEST_CASE("the C API gives bit-equal outputs to Mission with the default parameters",
          "[capi]") {
  auvlos_params_t c;
  auvlos_default_params(&c);
  const int valid = compareRun(c, Params{});
  CHECK(valid > 500);  // most ticks are valid: the comparison is not of held outputs only
}

TEST_CASE("the C API gives bit-equal outputs to Mission with ILOS ALOS LQR and depth hold",
          "[capi]") {
  auvlos_params_t c;
  auvlos_default_params(&c);
  c.horizontal_law = AUVLOS_LOS_INTEGRAL;
  c.integral_gain_h_mps = Real(0.4);
  c.vertical_law = AUVLOS_LOS_ADAPTIVE;
  c.adaptive_gain_v = Real(0.02);
  c.crab_bound_v_rad = Real(0.3);
  c.vertical_mode = AUVLOS_VERTICAL_DECOUPLED;
  c.switch_rule = AUVLOS_SWITCH_ACCEPTANCE_SPHERE;
  c.switch_radius_m = Real(4);
  c.heading_law = AUVLOS_HEADING_LQR;
  c.lqr_sample_time_s = Real(0.1);
  c.lqr_q_integral = Real(0.05);
  c.rudder_limit_rad = Real(0.3);
  c.vertical_control = AUVLOS_VERTICAL_CONTROL_DEPTH;
  c.depth_look_ahead_m = Real(6);
  c.smc_tanh_boundary_layer = 1;
  c.rpm_limit = Real(1400);

  Params p;
  p.guidance.horizontal.law = auvlos::LosLaw::kIntegral;
  p.guidance.horizontal.integral_gain = Real(0.4);
  p.guidance.vertical.law = auvlos::LosLaw::kAdaptive;
  p.guidance.vertical.adaptive_gain = Real(0.02);
  p.guidance.vertical.crab_bound_rad = Real(0.3);
  p.guidance.vertical_mode = auvlos::VerticalMode::kDecoupled;
  p.guidance.switch_rule = auvlos::SwitchRule::kAcceptanceSphere;
  p.guidance.switch_radius_m = Real(4);
  p.control.heading_law = auvlos::HeadingLaw::kLqr;
  p.control.heading_lqr.sample_time_s = Real(0.1);
  p.control.heading_lqr.q_integral_per_rad2s2 = Real(0.05);
  p.control.heading_lqr.rudder_limit_rad = Real(0.3);
  p.control.heading_smc.rudder_limit_rad = Real(0.3);
  p.control.vertical = auvlos::VerticalControl::kDepth;
  p.control.depth.look_ahead_m = Real(6);
  p.control.heading_smc.boundary_layer = auvlos::BoundaryLayer::kTanh;
  p.control.pitch.boundary_layer = auvlos::BoundaryLayer::kTanh;
  p.control.speed.rpm_limit = Real(1400);
  const int valid = compareRun(c, p);
  CHECK(valid > 500);
}

TEST_CASE("the C defaults are the C++ defaults", "[capi]") {
  auvlos_params_t c;
  auvlos_default_params(&c);
  const Params p{};
  CHECK(c.lookahead_h_m == p.guidance.lookahead_h_m);
  CHECK(c.max_pitch_rad == p.guidance.max_pitch_rad);
  CHECK(c.default_speed_mps == p.guidance.default_speed_mps);
  CHECK(c.heading_lambda_radps == p.control.heading_smc.lambda_radps);
  CHECK(c.pitch_restoring_1ps2 == p.control.pitch.restoring_1ps2);
  CHECK(c.rpm_limit == p.control.speed.rpm_limit);
  CHECK(c.heading_law == AUVLOS_HEADING_SMC);
  CHECK(c.vertical_control == AUVLOS_VERTICAL_CONTROL_PITCH);
  CHECK(c.switch_rule == AUVLOS_SWITCH_ALONG_TRACK_FRACTION);
}
