// The divergence monitor against a kinematic vehicle whose heading follows the LOS command at
// a limited turn rate: it never aborts a vehicle that converges (far and behind starts,
// U-turns on short legs, default limits), and it catches the three kinds of real divergence
// (a current faster than the vehicle, a stuck rudder, a fin sign error) within a time stated
// from the limits.
#include <catch2/catch.hpp>

#include <cmath>

#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/math/angles.hpp"
#include "guidance_support.hpp"

using guidance_test::v3;
using guidance_test::Vec3;

namespace {

constexpr double kDeg = guidance_test::kPiD / 180.0;
constexpr double kSpeed = 1.3;             // REMUS 100 cruise [m/s]
constexpr double kTurnRate = 3.0 * kDeg;   // heading reference rate limit of the autopilot [rad/s]
constexpr double kDt = 0.1;                // control period [s]

/// How the vehicle's heading responds to the command.
enum class Fault { kNone, kStuckRudder, kSignError };

struct Flight {
  bool finished{false};
  bool flagged{false};
  double time_s{0.0};  ///< time of the end (finish, flag or limit) [s]
};

/// Fly the kinematic vehicle under default LosParams until the path is finished, a divergence
/// flag is raised, or t_max.
template <std::size_t N>
Flight fly(const auvlos::WaypointPath<double, N>& path, Vec3<double> pos, double heading_rad, double t_max_s,
           Fault fault = Fault::kNone, const Vec3<double>& current = Vec3<double>::Zero()) {
  auvlos::LosGuidance<double, N> g;
  REQUIRE(g.setParams(auvlos::LosParams<double>{}) == auvlos::Status::kOk);
  REQUIRE(g.setPath(path) == auvlos::Status::kOk);
  Flight f;
  for (double t = 0.0; t <= t_max_s; t += kDt) {
    const auto out = g.update(pos, kDt);
    f.time_s = t;
    if (out.finished) {
      f.finished = true;
      return f;
    }
    if (out.track_error_exceeded || out.progress_stalled) {
      f.flagged = true;
      return f;
    }
    const double err = auvlos::ssa(out.heading_rad - heading_rad);
    double rate = std::fmax(-kTurnRate, std::fmin(kTurnRate, err / 2.0));  // first-order, rate limited
    if (fault == Fault::kStuckRudder) {
      rate = 3.4 * kDeg;  // full rudder: the plant's measured turn rate
    } else if (fault == Fault::kSignError) {
      rate = -rate;
    }
    heading_rad += rate * kDt;
    pos = guidance_test::kinematicStep(pos, heading_rad, out.pitch_rad, kSpeed, kDt, current);
  }
  return f;
}

}  // namespace

TEST_CASE("starts 100-500 m off the path at every heading complete with the default monitor", "[guidance][monitor]") {
  // LOS is UGAS (seed eq. 9-10): each of these converges, so no flag may stop it. The leg is
  // long enough to be captured from 500 m off; time limit: the slowest case turns 180 deg
  // (60 s), closes 500 m and flies 800 m at 1.3 m/s, under 1200 s.
  const auto path = guidance_test::makePath<double, 4>({v3<double>(0, 0, 10), v3<double>(800, 0, 10)});
  for (double offset : {100.0, 300.0, 500.0}) {
    for (double side : {-1.0, 1.0}) {
      for (int h = 0; h < 12; ++h) {
        const double heading = h * 30.0 * kDeg;
        const Flight f = fly(path, v3<double>(0, side * offset, 10), heading, 1200.0);
        INFO("offset " << side * offset << " m, heading " << h * 30 << " deg, end at " << f.time_s << " s");
        CHECK(f.finished);
        CHECK_FALSE(f.flagged);
      }
    }
  }
}

TEST_CASE("a start behind the first waypoint and U-turns on short legs complete", "[guidance][monitor]") {
  // Behind: 100 m before w_0, heading away from the leg.
  const auto leg = guidance_test::makePath<double, 4>({v3<double>(0, 0, 10), v3<double>(300, 0, 10)});
  const Flight behind = fly(leg, v3<double>(-100, 0, 10), 180.0 * kDeg, 900.0);
  CHECK(behind.finished);
  CHECK_FALSE(behind.flagged);
  // U-turns of 150 and 170 deg onto legs of 30 and 40 m: the vehicle overshoots by about its
  // turning circle (2 x 25 m at 1.3 m/s and 3 deg/s) while the transient phase runs.
  for (double turn_deg : {150.0, 160.0, 170.0}) {
    for (double short_leg : {30.0, 40.0}) {
      const double back = (180.0 - turn_deg) * kDeg;
      const Vec3<double> w2 = v3<double>(200 - short_leg * std::cos(back), short_leg * std::sin(back), 10);
      const Vec3<double> w3 = w2 + v3<double>(200 * std::cos(back - (180.0 - turn_deg) * kDeg + 0.0), 0, 0);
      const auto path = guidance_test::makePath<double, 5>(
          {v3<double>(0, 0, 10), v3<double>(200, 0, 10), w2, v3<double>(w3.x() + 200, w2.y(), 10)});
      const Flight f = fly(path, v3<double>(0, 0, 10), 0.0, 1200.0);
      INFO("turn " << turn_deg << " deg, leg " << short_leg << " m, end at " << f.time_s << " s");
      CHECK(f.finished);
      CHECK_FALSE(f.flagged);
    }
  }
}

TEST_CASE("real divergence is caught within the time the limits state", "[guidance][monitor]") {
  const auto path = guidance_test::makePath<double, 4>({v3<double>(0, 0, 10), v3<double>(2000, 0, 10)});
  const auvlos::DivergenceLimits<double> lim;
  SECTION("a cross current faster than the vehicle") {
    // 2 m/s across a 1.3 m/s vehicle: even crabbing at 90 deg |e| grows at >= 0.7 m/s, so it
    // passes the limit by max_track_error_m / 0.7 and is flagged one window later.
    const double bound = lim.max_track_error_m / 0.7 + lim.track_error_time_s + 1.0;
    const Flight f = fly(path, v3<double>(0, 0, 10), 0.0, 2 * bound, Fault::kNone, v3<double>(0, 2.0, 0));
    CHECK(f.flagged);
    CHECK(f.time_s < bound);
  }
  SECTION("a rudder stuck at its limit") {
    // Circling at 3.4 deg/s (period 106 s) gains no progress after its first turn: flagged
    // at most progress_time_s after that.
    const double bound = 2 * guidance_test::kPiD / (3.4 * kDeg) + lim.progress_time_s + 1.0;
    const Flight f = fly(path, v3<double>(0, 0, 10), 0.0, 2 * bound, Fault::kStuckRudder);
    CHECK(f.flagged);
    CHECK(f.time_s < bound);
    // The same from 300 m off, before capture: one approach window after the first turn.
    const double approach_bound = 2 * guidance_test::kPiD / (3.4 * kDeg) + lim.approach_time_s + 1.0;
    const Flight far = fly(path, v3<double>(0, 300, 10), 0.0, 2 * approach_bound, Fault::kStuckRudder);
    CHECK(far.flagged);
    CHECK(far.time_s < approach_bound);
  }
  SECTION("a rudder sign error") {
    // The vehicle turns away from every command and settles on the reverse of the LOS heading:
    // away from the leg and back along it, so it never gains progress: one window.
    const double bound = lim.progress_time_s + 1.0;
    const Flight f = fly(path, v3<double>(0, 5, 10), 0.0, 2 * bound, Fault::kSignError);
    CHECK(f.flagged);
    CHECK(f.time_s < bound);
  }
}
