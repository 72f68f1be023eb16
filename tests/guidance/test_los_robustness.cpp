// Bad input, parameter sensitivity and randomized properties of
// include/auvlos/guidance/los_guidance.hpp.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "auvlos/guidance/los_guidance.hpp"
#include "guidance_support.hpp"

using Catch::Matchers::WithinAbs;
using guidance_test::kinematicStep;
using guidance_test::makePath;
using guidance_test::v3;

namespace {
template <class T>
bool allOutputFinite(const auvlos::LosOutput<T>& o) {
  return auvlos::allFinite(o.heading_rad, o.pitch_rad, o.speed_mps, o.path_azimuth_rad, o.path_elevation_rad,
                           o.along_track_m, o.cross_track_m, o.vertical_track_m, o.along_track_fraction, o.lyapunov,
                           o.lyapunov_rate, o.beta_hat_rad, o.alpha_hat_rad, o.integral_h_s, o.integral_v_s);
}

template <class T>
void requireSameCommand(const auvlos::LosOutput<T>& a, const auvlos::LosOutput<T>& b) {
  REQUIRE(a.heading_rad == b.heading_rad);
  REQUIRE(a.pitch_rad == b.pitch_rad);
  REQUIRE(a.speed_mps == b.speed_mps);
  REQUIRE(a.segment == b.segment);
  REQUIRE(a.cross_track_m == b.cross_track_m);
}

template <class T>
auvlos::LosGuidance<T, 8> makeGuidance(const auvlos::LosParams<T>& params = auvlos::LosParams<T>{}) {
  auvlos::LosGuidance<T, 8> g;
  REQUIRE(g.setParams(params) == auvlos::Status::kOk);
  REQUIRE(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0), v3<T>(100, 0, -10), v3<T>(100, 100, 0)})) ==
          auvlos::Status::kOk);
  return g;
}
}  // namespace

TEMPLATE_TEST_CASE("non-finite positions and bad time steps hold the last valid output", "[guidance][bad_input]",
                   float, double) {
  using T = TestType;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const T inf = std::numeric_limits<T>::infinity();
  auto g = makeGuidance<T>();
  // Before any valid update: zeros with the first leg's angles.
  auto held = g.update(v3<T>(0, 0, 0).cwiseProduct(auvlos::Vec3<T>(nan, T(1), T(1))), T(0.1));
  CHECK(held.status == auvlos::Status::kNonFiniteInput);
  CHECK(allOutputFinite(held));
  CHECK_THAT(double(held.heading_rad), WithinAbs(0.0, 1e-7));
  CHECK_THAT(double(held.pitch_rad), WithinAbs(std::atan2(10.0, 100.0), 1e-6));
  CHECK(held.cross_track_m == T(0));

  const auto good = g.update(v3<T>(20, 5, 1), T(0.1));
  REQUIRE(good.status == auvlos::Status::kOk);
  const auvlos::Vec3<T> bad_positions[] = {auvlos::Vec3<T>(nan, T(0), T(0)), auvlos::Vec3<T>(T(0), inf, T(0)),
                                           auvlos::Vec3<T>(T(0), T(0), -inf)};
  for (const auto& p : bad_positions) {
    const auto o = g.update(p, T(0.1));
    CHECK(o.status == auvlos::Status::kNonFiniteInput);
    requireSameCommand(o, good);
  }
  for (const T dt : {T(0), T(-0.1)}) {
    const auto o = g.update(v3<T>(30, 5, 1), dt);
    CHECK(o.status == auvlos::Status::kInvalidParameter);
    requireSameCommand(o, good);
  }
  CHECK(g.update(v3<T>(30, 5, 1), nan).status == auvlos::Status::kNonFiniteInput);
  // Finite but extreme: the arithmetic would overflow; the output is held, still finite.
  const T huge = std::numeric_limits<T>::max() / T(2);
  const auto o = g.update(auvlos::Vec3<T>(huge, huge, huge), T(0.1));
  CHECK(o.status == auvlos::Status::kNonFiniteInput);
  CHECK(allOutputFinite(o));
  // And a good update afterwards works as if nothing happened.
  CHECK(g.update(v3<T>(30, 5, 1), T(0.1)).status == auvlos::Status::kOk);
}

TEMPLATE_TEST_CASE("bad parameters and paths are rejected and change nothing", "[guidance][bad_input]", float,
                   double) {
  using T = TestType;
  auvlos::LosGuidance<T, 8> g;
  // No path yet: the update says so and returns a finite zero output.
  const auto none = g.update(v3<T>(1, 2, 3), T(0.1));
  CHECK(none.status == auvlos::Status::kNotInitialized);
  CHECK(allOutputFinite(none));

  auvlos::LosParams<T> p;
  for (const T bad : {T(0), T(-5), std::numeric_limits<T>::quiet_NaN()}) {
    auvlos::LosParams<T> q = p;
    q.lookahead_h_m = bad;
    CHECK(g.setParams(q) != auvlos::Status::kOk);
    q = p;
    q.lookahead_v_m = bad;
    CHECK(g.setParams(q) != auvlos::Status::kOk);
    q = p;
    q.max_pitch_rad = bad;
    CHECK(g.setParams(q) != auvlos::Status::kOk);
    q = p;
    q.default_speed_mps = bad;
    CHECK(g.setParams(q) != auvlos::Status::kOk);
    q = p;
    q.horizontal.crab_bound_rad = bad;
    CHECK(g.setParams(q) != auvlos::Status::kOk);
  }
  CHECK(g.params().lookahead_h_m == p.lookahead_h_m);
  auvlos::LosParams<T> q = p;
  q.max_pitch_rad = T(2);  // beyond pi/2
  CHECK(g.setParams(q) == auvlos::Status::kInvalidParameter);
  q = p;
  q.vertical.integral_gain = T(-1);
  CHECK(g.setParams(q) == auvlos::Status::kInvalidParameter);
  q = p;
  q.switch_rule = static_cast<auvlos::SwitchRule>(7);
  CHECK(g.setParams(q) == auvlos::Status::kInvalidParameter);

  // Empty and one-waypoint paths.
  CHECK(g.setPath(auvlos::WaypointPath<T, 8>{}) == auvlos::Status::kPathTooShort);
  CHECK(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0)})) == auvlos::Status::kPathTooShort);
  CHECK_FALSE(g.hasPath());
  // A leg shorter than the guidance minimum (the path itself allowed it).
  auvlos::WaypointPath<T, 8> tiny;
  REQUIRE(tiny.setMinSegmentLength(T(1e-4)) == auvlos::Status::kOk);
  REQUIRE(tiny.add(v3<T>(0, 0, 0)) == auvlos::Status::kOk);
  REQUIRE(tiny.add(v3<T>(0.001, 0, 0)) == auvlos::Status::kOk);
  CHECK(g.setPath(tiny) == auvlos::Status::kDegenerateSegment);
  // A radius rule whose radius is not shorter than every leg.
  q = p;
  q.switch_rule = auvlos::SwitchRule::kAcceptanceSphere;
  q.switch_radius_m = T(20);
  REQUIRE(g.setParams(q) == auvlos::Status::kOk);
  CHECK(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0), v3<T>(15, 0, 0)})) == auvlos::Status::kInvalidParameter);
  REQUIRE(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0), v3<T>(50, 0, 0)})) == auvlos::Status::kOk);
  q.switch_radius_m = T(60);
  CHECK(g.setParams(q) == auvlos::Status::kInvalidParameter);
  q.switch_radius_m = T(0);
  CHECK(g.setParams(q) == auvlos::Status::kInvalidParameter);
}

TEMPLATE_TEST_CASE("changing a parameter changes the output it governs", "[guidance][params]", float, double) {
  using T = TestType;
  // Two ticks at a fixed point off the first leg, 3-D offset; returns the second output.
  auto run = [](const auvlos::LosParams<T>& p, const auvlos::Vec3<T>& pos) {
    auto g = makeGuidance<T>(p);
    (void)g.update(pos, T(0.5));
    return g.update(pos, T(0.5));
  };
  const auvlos::Vec3<T> pos = v3<T>(40, 6, -2);  // 6 m starboard, 2 m below: pitch not saturated
  const auvlos::LosParams<T> base;
  const auto o = run(base, pos);
  auto changed = [&](auto mutate) {
    auvlos::LosParams<T> p = base;
    mutate(p);
    return run(p, pos);
  };
  CHECK(changed([](auto& p) { p.lookahead_h_m = T(20); }).heading_rad != o.heading_rad);
  CHECK(changed([](auto& p) { p.lookahead_v_m = T(20); }).pitch_rad != o.pitch_rad);
  CHECK(changed([](auto& p) { p.vertical_mode = auvlos::VerticalMode::kDecoupled; }).pitch_rad != o.pitch_rad);
  CHECK(changed([](auto& p) { p.max_pitch_rad = T(0.05); }).pitch_rad != o.pitch_rad);
  CHECK(changed([](auto& p) { p.default_speed_mps = T(2); }).speed_mps != o.speed_mps);
  CHECK(changed([](auto& p) {
          p.horizontal.law = auvlos::LosLaw::kIntegral;
          p.horizontal.integral_gain = T(0.5);
        }).heading_rad != o.heading_rad);
  CHECK(changed([](auto& p) {
          p.vertical.law = auvlos::LosLaw::kIntegral;
          p.vertical.integral_gain = T(0.5);
        }).pitch_rad != o.pitch_rad);
  CHECK(changed([](auto& p) {
          p.horizontal.law = auvlos::LosLaw::kAdaptive;
          p.horizontal.adaptive_gain = T(0.01);
        }).heading_rad != o.heading_rad);
  CHECK(changed([](auto& p) {
          p.vertical.law = auvlos::LosLaw::kAdaptive;
          p.vertical.adaptive_gain = T(0.01);
        }).pitch_rad != o.pitch_rad);
  // Gains: a different gain gives a different command than the first nonzero gain.
  auvlos::LosParams<T> ilos = base;
  ilos.horizontal.law = auvlos::LosLaw::kIntegral;
  ilos.horizontal.integral_gain = T(0.5);
  auvlos::LosParams<T> ilos2 = ilos;
  ilos2.horizontal.integral_gain = T(1.0);
  CHECK(run(ilos, pos).heading_rad != run(ilos2, pos).heading_rad);
  // The crab bound caps the estimate.
  auvlos::LosParams<T> alos = base;
  alos.horizontal.law = auvlos::LosLaw::kAdaptive;
  alos.horizontal.adaptive_gain = T(1);
  alos.horizontal.crab_bound_rad = T(0.01);
  CHECK(run(alos, pos).beta_hat_rad <= T(0.01));
  alos.horizontal.crab_bound_rad = T(0.5);
  CHECK(run(alos, pos).beta_hat_rad > T(0.01));
  // Switch rule and radius: at 12 m before the end, only the radius rules switch.
  const auvlos::Vec3<T> near_end = v3<T>(88.5, 0, -8.85);
  CHECK_FALSE(run(base, near_end).switched);
  auvlos::LosParams<T> along = base;
  along.switch_rule = auvlos::SwitchRule::kAlongTrackDistance;
  along.switch_radius_m = T(15);
  CHECK(run(along, near_end).segment == 1);
  along.switch_radius_m = T(5);
  CHECK(run(along, near_end).segment == 0);
  auvlos::LosParams<T> sphere = base;
  sphere.switch_rule = auvlos::SwitchRule::kAcceptanceSphere;
  sphere.switch_radius_m = T(15);
  CHECK(run(sphere, near_end).segment == 1);
  sphere.switch_radius_m = T(5);
  CHECK(run(sphere, near_end).segment == 0);
  // Divergence limits raise their flags.
  auto flags = [&](const auvlos::LosParams<T>& p) {
    auto g = makeGuidance<T>(p);
    auvlos::LosOutput<T> out;
    for (int i = 0; i < 20; ++i) {
      out = g.update(pos, T(1));  // standing still 6.3 m off the path for 20 s
    }
    return out;
  };
  auvlos::LosParams<T> d = base;
  CHECK_FALSE(flags(d).track_error_exceeded);
  CHECK_FALSE(flags(d).progress_stalled);
  // Not captured (6.3 m > 5 m): the approach phase checks progress only, over approach_time_s.
  d.divergence.max_track_error_m = T(5);
  d.divergence.track_error_time_s = T(10);
  CHECK_FALSE(flags(d).track_error_exceeded);
  CHECK(flags(d).monitor_phase == auvlos::MonitorPhase::kApproach);
  d.divergence.approach_time_s = T(10);
  CHECK(flags(d).progress_stalled);
  d.divergence.min_progress_mps = T(0);
  CHECK_FALSE(flags(d).progress_stalled);
  // Captured (6.3 m < 10 m): standing still stalls after progress_time_s.
  d = base;
  d.divergence.max_track_error_m = T(10);
  d.divergence.progress_time_s = T(10);
  CHECK(flags(d).monitor_phase == auvlos::MonitorPhase::kTracking);
  CHECK(flags(d).progress_stalled);
}

TEMPLATE_TEST_CASE("outputs stay finite and bounded over random inputs", "[guidance][property]", float, double) {
  using T = TestType;
  std::mt19937 rng(77);
  std::uniform_real_distribution<double> coord(-500.0, 500.0);
  std::uniform_real_distribution<double> look(0.5, 50.0);
  std::uniform_real_distribution<double> dt(0.001, 2.0);
  for (int trial = 0; trial < 100; ++trial) {
    auvlos::LosParams<T> p;
    p.lookahead_h_m = T(look(rng));
    p.lookahead_v_m = T(look(rng));
    p.horizontal.law = static_cast<auvlos::LosLaw>(trial % 3);
    p.vertical.law = static_cast<auvlos::LosLaw>((trial / 3) % 3);
    p.vertical_mode = static_cast<auvlos::VerticalMode>(trial % 2);
    p.horizontal.integral_gain = p.vertical.integral_gain = T(0.8);
    p.horizontal.adaptive_gain = p.vertical.adaptive_gain = T(0.05);
    p.max_pitch_rad = T(0.2 + 0.01 * (trial % 100));
    auvlos::LosGuidance<T, 6> g;
    REQUIRE(g.setParams(p) == auvlos::Status::kOk);
    auvlos::WaypointPath<T, 6> path;
    while (path.size() < 6) {
      (void)path.add(v3<T>(coord(rng), coord(rng), coord(rng) * 0.2));
    }
    REQUIRE(g.setPath(path) == auvlos::Status::kOk);
    for (int i = 0; i < 300; ++i) {
      const auto o = g.update(v3<T>(coord(rng), coord(rng), coord(rng)), T(dt(rng)));
      REQUIRE(auvlos::isValid(o.status));
      REQUIRE(allOutputFinite(o));
      REQUIRE(o.heading_rad >= -auvlos::kPi<T>);
      REQUIRE(o.heading_rad < auvlos::kPi<T>);
      REQUIRE(std::abs(o.pitch_rad) <= p.max_pitch_rad);
      REQUIRE(std::abs(o.beta_hat_rad) <= p.horizontal.crab_bound_rad);
      REQUIRE(std::abs(o.alpha_hat_rad) <= p.vertical.crab_bound_rad);
      REQUIRE(o.lyapunov >= T(0));
      REQUIRE(o.segment + 1 < path.size());
    }
  }
}

TEMPLATE_TEST_CASE("a mirrored path gives the mirrored command", "[guidance][property]", float, double) {
  using T = TestType;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> coord(-200.0, 200.0);
  const double tol = std::is_same<T, float>::value ? 2e-4 : 1e-9;
  for (int trial = 0; trial < 200; ++trial) {
    auvlos::LosParams<T> p;
    p.horizontal.law = static_cast<auvlos::LosLaw>(trial % 3);
    p.vertical.law = static_cast<auvlos::LosLaw>((trial + 1) % 3);
    p.horizontal.integral_gain = p.vertical.integral_gain = T(0.5);
    p.horizontal.adaptive_gain = p.vertical.adaptive_gain = T(0.01);
    const auvlos::Vec3<T> a = v3<T>(coord(rng), coord(rng), coord(rng) * 0.1);
    const auvlos::Vec3<T> b = v3<T>(coord(rng), coord(rng), coord(rng) * 0.1);
    if ((a - b).norm() < T(1)) {
      continue;
    }
    // Mirror east <-> west (y -> -y) and up <-> down about z = 0 (z -> -z).
    const auvlos::Vec3<T> my(T(1), T(-1), T(1));
    const auvlos::Vec3<T> mz(T(1), T(1), T(-1));
    auvlos::LosGuidance<T, 4> g, gy, gz;
    for (auto* x : {&g, &gy, &gz}) {
      REQUIRE(x->setParams(p) == auvlos::Status::kOk);
    }
    REQUIRE(g.setPath(makePath<T, 4>({a, b})) == auvlos::Status::kOk);
    REQUIRE(gy.setPath(makePath<T, 4>({a.cwiseProduct(my), b.cwiseProduct(my)})) == auvlos::Status::kOk);
    REQUIRE(gz.setPath(makePath<T, 4>({a.cwiseProduct(mz), b.cwiseProduct(mz)})) == auvlos::Status::kOk);
    for (int i = 0; i < 5; ++i) {
      const auvlos::Vec3<T> pos = v3<T>(coord(rng), coord(rng), coord(rng) * 0.1);
      const auto o = g.update(pos, T(0.5));
      const auto oy = gy.update(pos.cwiseProduct(my), T(0.5));
      const auto oz = gz.update(pos.cwiseProduct(mz), T(0.5));
      REQUIRE_THAT(double(auvlos::ssa(oy.heading_rad + o.heading_rad)), WithinAbs(0.0, tol));
      REQUIRE_THAT(double(oy.pitch_rad), WithinAbs(double(o.pitch_rad), tol));
      REQUIRE_THAT(double(oy.cross_track_m), WithinAbs(-double(o.cross_track_m), tol * 500));
      REQUIRE_THAT(double(auvlos::ssa(oz.heading_rad - o.heading_rad)), WithinAbs(0.0, tol));
      REQUIRE_THAT(double(oz.pitch_rad), WithinAbs(-double(o.pitch_rad), tol));
      REQUIRE_THAT(double(oz.vertical_track_m), WithinAbs(-double(o.vertical_track_m), tol * 500));
    }
  }
}

TEMPLATE_TEST_CASE("switching never skips a waypoint", "[guidance][property][switching]", float, double) {
  using T = TestType;
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> coord(-300.0, 300.0);
  for (int trial = 0; trial < 24; ++trial) {
    auvlos::LosParams<T> p;
    p.switch_rule = static_cast<auvlos::SwitchRule>(trial % 3);
    p.switch_radius_m = T(2);
    p.lookahead_h_m = T(5 + 2 * trial);  // large look-ahead: waypoints are passed with an offset
    auvlos::WaypointPath<T, 8> path;
    while (path.size() < 8) {
      const auvlos::Vec3<T> w = v3<T>(coord(rng), coord(rng), 0);
      if (path.empty() || (w - path.position(path.size() - 1)).norm() > T(20)) {
        REQUIRE(path.add(w) == auvlos::Status::kOk);
      }
    }
    auvlos::LosGuidance<T, 8> g;
    REQUIRE(g.setParams(p) == auvlos::Status::kOk);
    REQUIRE(g.setPath(path) == auvlos::Status::kOk);
    auvlos::Vec3<T> pos = path.position(0);
    auto out = g.update(pos, T(0.5));
    std::size_t switches = out.switched ? 1 : 0;
    std::size_t segment = out.segment;
    for (int i = 0; i < 40000 && !out.finished; ++i) {
      pos = kinematicStep<T>(pos, out.heading_rad, out.pitch_rad, T(1.5), T(0.5), auvlos::Vec3<T>::Zero());
      out = g.update(pos, T(0.5));
      REQUIRE(out.segment >= segment);
      REQUIRE(out.segment <= segment + 1);
      if (out.switched) {
        ++switches;
        // The waypoint just left behind was reached: end plane crossed or within R.
        const std::size_t reached = out.finished ? out.segment + 1 : out.segment;
        const auvlos::Vec3<T> w0 = path.position(reached - 1);
        const auvlos::Vec3<T> w1 = path.position(reached);
        const T frac = auvlos::alongTrackFraction(pos, w0, w1);
        REQUIRE((frac >= T(1) || (pos - w1).norm() <= T(2) + T(1e-3) || (w1 - w0).norm() - frac * (w1 - w0).norm() <= T(2) + T(1e-3)));
      }
      segment = out.segment;
    }
    REQUIRE(out.finished);
    REQUIRE(switches == path.size() - 1);
  }
}
