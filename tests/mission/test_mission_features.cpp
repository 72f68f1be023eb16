// Tests for the feature sets of include/auvlos/mission/mission.hpp (include/auvlos/features.hpp):
// a Mission that leaves stages out refuses what selects them and changes nothing, and flies
// bit for bit as the full Mission on the stages it has.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "auvlos/features.hpp"
#include "auvlos/mission/mission.hpp"
#include "autopilot/kinematic_vehicle.hpp"

using auvlos::Status;

// A named namespace: the mission tests are built as one unity translation unit.
namespace feature_tests {

/// LQR heading and depth hold over waypoints: no SMC heading, no fields.
struct LqrDepthFeatures : auvlos::AllFeatures {
  static constexpr bool kSmcHeading = false;
  static constexpr bool kLineField = false;
  static constexpr bool kOrbitField = false;
};

/// SMC heading and the line field only.
struct LineOnlyFeatures : auvlos::AllFeatures {
  static constexpr bool kLqrHeading = false;
  static constexpr bool kDepthHold = false;
  static constexpr bool kOrbitField = false;
};

template <class T>
auvlos::WaypointPath<T, 8> threeLegs() {
  auvlos::WaypointPath<T, 8> path;
  REQUIRE(path.add(auvlos::Vec3<T>(0, 0, 5)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(120, 0, 5)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(200, 90, 12)) == Status::kOk);
  REQUIRE(path.add(auvlos::Vec3<T>(320, 90, 12), T(1.1)) == Status::kOk);
  return path;
}

/// Same bits (not only ==: a -0 for a 0 would show).
template <class T>
bool sameBits(T a, T b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

template <class T>
void requireSameOutput(const auvlos::MissionOutput<T>& a, const auvlos::MissionOutput<T>& b) {
  REQUIRE(a.status == b.status);
  REQUIRE(a.source == b.source);
  REQUIRE(a.navigation.health == b.navigation.health);
  REQUIRE(a.navigation.action == b.navigation.action);
  REQUIRE(sameBits(a.navigation.fix_age_s, b.navigation.fix_age_s));
  REQUIRE(sameBits(a.command.rudder_rad, b.command.rudder_rad));
  REQUIRE(sameBits(a.command.stern_plane_rad, b.command.stern_plane_rad));
  REQUIRE(sameBits(a.command.rpm, b.command.rpm));
  REQUIRE(sameBits(a.command.pitch_cmd_rad, b.command.pitch_cmd_rad));
  REQUIRE(a.command.rudder_saturated == b.command.rudder_saturated);
  REQUIRE(a.command.stern_plane_saturated == b.command.stern_plane_saturated);
  REQUIRE(a.command.rpm_saturated == b.command.rpm_saturated);
  REQUIRE(a.command.status == b.command.status);
  REQUIRE(sameBits(a.reference.heading_rad, b.reference.heading_rad));
  REQUIRE(sameBits(a.reference.pitch_rad, b.reference.pitch_rad));
  REQUIRE(sameBits(a.reference.depth_m, b.reference.depth_m));
  REQUIRE(sameBits(a.reference.speed_mps, b.reference.speed_mps));
  const auvlos::LosOutput<T>& g = a.guidance;
  const auvlos::LosOutput<T>& h = b.guidance;
  REQUIRE(sameBits(g.heading_rad, h.heading_rad));
  REQUIRE(sameBits(g.pitch_rad, h.pitch_rad));
  REQUIRE(sameBits(g.speed_mps, h.speed_mps));
  REQUIRE(g.segment == h.segment);
  REQUIRE(sameBits(g.along_track_m, h.along_track_m));
  REQUIRE(sameBits(g.cross_track_m, h.cross_track_m));
  REQUIRE(sameBits(g.vertical_track_m, h.vertical_track_m));
  REQUIRE(sameBits(g.along_track_fraction, h.along_track_fraction));
  REQUIRE(sameBits(g.lyapunov, h.lyapunov));
  REQUIRE(sameBits(g.lyapunov_rate, h.lyapunov_rate));
  REQUIRE(g.switched == h.switched);
  REQUIRE(g.finished == h.finished);
  REQUIRE(g.status == h.status);
}

/// Fly a full and a reduced Mission side by side on the same vehicle (driven by the full one's
/// command): a held non-finite sample at tick 50, a retune at tick 300, until the path or the
/// field is finished. @return the number of ticks flown
template <class T, class Reduced>
int flySideBySide(auvlos::Mission<T, 8>& full, Reduced& reduced, auvlos::MissionParams<T> retune) {
  test_vehicle::Vehicle<T> v;
  v.nav.pos_ned = auvlos::Vec3<T>(0, -15, 2);  // to port of and above the first leg
  v.nav.surge_mps = T(1.2);
  const T dt = T(0.1);
  int i = 0;
  bool finished = false;
  for (; i < 6000 && !finished; ++i) {
    auvlos::NavState<T> nav = v.nav;
    if (i == 50) {
      nav.heading_rad = std::numeric_limits<T>::quiet_NaN();  // held by the navigation check
    }
    if (i == 300) {
      REQUIRE(full.setParams(retune) == Status::kOk);
      REQUIRE(reduced.setParams(retune) == Status::kOk);
    }
    const auvlos::MissionOutput<T> a = full.update(nav, dt);
    const auvlos::MissionOutput<T> b = reduced.update(nav, dt);
    requireSameOutput(a, b);
    finished = a.guidance.finished;
    v.step(a.command, dt);
  }
  REQUIRE(finished);
  return i;
}

}  // namespace feature_tests

using feature_tests::LineOnlyFeatures;
using feature_tests::LqrDepthFeatures;

TEMPLATE_TEST_CASE("a mission without a feature refuses what selects it and changes nothing",
                   "[mission][features]", float, double) {
  using T = TestType;
  using Reduced = auvlos::Mission<T, 8, auvlos::SmcWaypointFeatures>;
  const auvlos::MissionParams<T> good;
  auvlos::MissionParams<T> lqr = good;
  lqr.control.heading_law = auvlos::HeadingLaw::kLqr;
  auvlos::MissionParams<T> depth = good;
  depth.control.vertical = auvlos::VerticalControl::kDepth;
  auvlos::MissionParams<T> bad_enum = good;
  bad_enum.control.heading_law = static_cast<auvlos::HeadingLaw>(7);

  CHECK(Reduced::validate(good) == Status::kOk);
  CHECK(Reduced::validate(lqr) == Status::kFeatureNotBuilt);
  CHECK(Reduced::validate(depth) == Status::kFeatureNotBuilt);
  CHECK(Reduced::validate(bad_enum) == Status::kInvalidParameter);  // not a law at all
  // The full Mission takes what the reduced one refuses.
  CHECK(auvlos::Mission<T, 8>::validate(lqr) == Status::kOk);
  CHECK(auvlos::Mission<T, 8>::validate(depth) == Status::kOk);

  Reduced mission;
  CHECK(mission.setParams(lqr) == Status::kFeatureNotBuilt);
  CHECK(mission.setPath(feature_tests::threeLegs<T>()) == Status::kNotInitialized);  // the refusal configured nothing
  auvlos::MissionParams<T> tuned = good;
  tuned.guidance.lookahead_h_m = T(12);
  REQUIRE(mission.setParams(tuned) == Status::kOk);
  CHECK(mission.setParams(depth) == Status::kFeatureNotBuilt);
  CHECK(mission.params().guidance.lookahead_h_m == T(12));  // unchanged by the refusal
  CHECK(mission.params().control.vertical == auvlos::VerticalControl::kPitch);
  CHECK(mission.setLine(auvlos::Vec3<T>(0, 0, 5), T(0), T(100)) == Status::kFeatureNotBuilt);
  CHECK(mission.setOrbit(auvlos::Vec3<T>(0, 0, 5), T(20), auvlos::OrbitDirection::kClockwise, T(100)) ==
        Status::kFeatureNotBuilt);
  CHECK(mission.source() == auvlos::PathSourceKind::kNone);

  // The other way round: without SMC heading, kSmc is refused; without fields, line parameters
  // out of range are not read.
  using LqrOnly = auvlos::Mission<T, 8, LqrDepthFeatures>;
  CHECK(LqrOnly::validate(good) == Status::kFeatureNotBuilt);
  CHECK(LqrOnly::validate(lqr) == Status::kOk);
  auvlos::MissionParams<T> bad_line = lqr;
  bad_line.line.gain_per_m = T(-1);
  CHECK(LqrOnly::validate(bad_line) == Status::kOk);
  CHECK(auvlos::Mission<T, 8>::validate(bad_line) == Status::kInvalidParameter);

  // The Autopilot on its own refuses the same way.
  auvlos::Autopilot<T, auvlos::SmcWaypointFeatures> control;
  CHECK(control.setParams(lqr.control) == Status::kFeatureNotBuilt);
  CHECK(control.setParams(good.control) == Status::kOk);
  CHECK(toString(Status::kFeatureNotBuilt) == std::string("feature_not_built"));
}

TEMPLATE_TEST_CASE("a reduced mission flies bit for bit as the full one on the features it has",
                   "[mission][features]", float, double) {
  using T = TestType;
  auvlos::MissionParams<T> p;
  p.guidance.lookahead_h_m = T(9);
  p.guidance.lookahead_v_m = T(9);
  p.guidance.horizontal.law = auvlos::LosLaw::kIntegral;

  SECTION("SMC heading, LOS pitch, waypoints (the firmware demo's feature set)") {
    auvlos::Mission<T, 8> full;
    auvlos::Mission<T, 8, auvlos::SmcWaypointFeatures> reduced;
    REQUIRE(full.setParams(p) == Status::kOk);
    REQUIRE(reduced.setParams(p) == Status::kOk);
    REQUIRE(full.setPath(feature_tests::threeLegs<T>()) == Status::kOk);
    REQUIRE(reduced.setPath(feature_tests::threeLegs<T>()) == Status::kOk);
    auvlos::MissionParams<T> retune = p;
    retune.control.heading_smc.lambda_radps = T(0.15);
    CHECK(feature_tests::flySideBySide(full, reduced, retune) > 300);
  }
  SECTION("LQR heading and depth hold, the only heading law built") {
    p.control.heading_law = auvlos::HeadingLaw::kLqr;
    p.control.heading_lqr.sample_time_s = T(0.1);
    p.control.vertical = auvlos::VerticalControl::kDepth;
    auvlos::Mission<T, 8> full;
    auvlos::Mission<T, 8, LqrDepthFeatures> reduced;
    REQUIRE(full.setParams(p) == Status::kOk);
    REQUIRE(reduced.setParams(p) == Status::kOk);
    REQUIRE(full.setPath(feature_tests::threeLegs<T>()) == Status::kOk);
    REQUIRE(reduced.setPath(feature_tests::threeLegs<T>()) == Status::kOk);
    auvlos::MissionParams<T> retune = p;
    retune.control.depth.integral_gain_1ps = T(0.02);
    CHECK(feature_tests::flySideBySide(full, reduced, retune) > 300);
  }
  SECTION("the line field, the only field built") {
    auvlos::Mission<T, 8> full;
    auvlos::Mission<T, 8, LineOnlyFeatures> reduced;
    REQUIRE(full.setParams(p) == Status::kOk);
    REQUIRE(reduced.setParams(p) == Status::kOk);
    const auvlos::Vec3<T> origin(0, 0, 6);
    REQUIRE(full.setLine(origin, T(0.3), T(250)) == Status::kOk);
    REQUIRE(reduced.setLine(origin, T(0.3), T(250)) == Status::kOk);
    CHECK(reduced.setOrbit(origin, T(20), auvlos::OrbitDirection::kClockwise, T(100)) ==
          Status::kFeatureNotBuilt);
    auvlos::MissionParams<T> retune = p;
    retune.guidance.default_speed_mps = T(1.4);
    CHECK(feature_tests::flySideBySide(full, reduced, retune) > 300);
  }
}
