// Proof that guidance ticks and whole guidance-and-control ticks never allocate: every global operator new and every
// malloc/calloc/realloc in this executable is counted, and Eigen's runtime no-malloc guard
// is armed, while 100,000 ticks run. To cover more of the control tick, add its updates to
// `Tick::step` below; nothing else needs to change.
//
// Eigen's guard reports through eigen_assert, which the release build compiles out; it is
// redirected here to a counter so the check holds in every build type.
#include "support/alloc_count.hpp"

#include <catch2/catch.hpp>

#include "auvlos/mission/mission.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "autopilot/kinematic_vehicle.hpp"

namespace {

/// One control tick's worth of core updates on scalar T. Extend `step` with more stages.
template <class T>
struct Tick {
  auvlos::LosGuidance<T, 16> guidance{};
  auvlos::Vec3<T> pos_ned{auvlos::Vec3<T>::Zero()};
  T sink{T(0)};  // consumes outputs so nothing is optimised away

  bool setUp(auvlos::LosLaw law) {
    auvlos::LosParams<T> p;
    p.horizontal.law = law;
    p.vertical.law = law;
    p.horizontal.integral_gain = p.vertical.integral_gain = T(0.5);
    p.horizontal.adaptive_gain = p.vertical.adaptive_gain = T(0.002);
    p.switch_rule = auvlos::SwitchRule::kAcceptanceSphere;
    p.switch_radius_m = T(3);
    auvlos::WaypointPath<T, 16> path;
    bool ok = guidance.setParams(p) == auvlos::Status::kOk;
    for (int i = 0; i < 16; ++i) {  // a zig-zag that climbs and dives
      const T x = T(60) * T(i);
      const T y = (i % 2 == 0) ? T(0) : T(40);
      const T z = (i % 4 < 2) ? T(5) : T(15);
      ok = ok && path.add(auvlos::Vec3<T>(x, y, z)) == auvlos::Status::kOk;
    }
    return ok && guidance.setPath(path) == auvlos::Status::kOk;
  }

  void step(T dt_s) noexcept {
    const auvlos::LosOutput<T> out = guidance.update(pos_ned, dt_s);
    using std::cos;
    using std::sin;
    pos_ned += dt_s * out.speed_mps *
               auvlos::Vec3<T>(cos(out.heading_rad) * cos(out.pitch_rad),
                               sin(out.heading_rad) * cos(out.pitch_rad), -sin(out.pitch_rad));
    if (out.finished) {  // start the mission again so every tick does real work
      guidance.reset();
      pos_ned.setZero();
    }
    sink += out.heading_rad + out.lyapunov;
  }
};

/// The whole guidance-and-control tick (Mission) flying a reduced vehicle model.
template <class T>
struct FullTick {
  auvlos::Mission<T, 16> follower{};
  test_vehicle::Vehicle<T> vehicle{};
  T sink{T(0)};

  bool setUp(auvlos::HeadingLaw heading_law, auvlos::VerticalControl vertical) {
    auvlos::MissionParams<T> p;
    p.guidance.horizontal.law = auvlos::LosLaw::kAdaptive;
    p.guidance.horizontal.adaptive_gain = T(0.002);
    p.control.heading_law = heading_law;
    p.control.vertical = vertical;
    auvlos::WaypointPath<T, 16> path;
    bool ok = follower.setParams(p) == auvlos::Status::kOk;
    for (int i = 0; i < 16; ++i) {
      ok = ok && path.add(auvlos::Vec3<T>(T(80) * T(i), (i % 2 == 0) ? T(0) : T(50), (i % 4 < 2) ? T(5) : T(15))) ==
                     auvlos::Status::kOk;
    }
    vehicle.nav.surge_mps = T(1.3);
    return ok && follower.setPath(path) == auvlos::Status::kOk;
  }

  void step(T dt_s) noexcept {
    const auvlos::MissionOutput<T> out = follower.update(vehicle.nav, dt_s);
    vehicle.step(out.command, dt_s, 1);
    if (out.guidance.finished) {
      follower.reset();
      vehicle.nav = auvlos::NavState<T>{};
    }
    sink += out.command.rudder_rad + out.command.rpm + out.guidance.lyapunov;
  }
};

}  // namespace

TEMPLATE_TEST_CASE("full guidance and control ticks never allocate", "[autopilot][alloc]", float, double) {
  using T = TestType;
  for (const auto law : {auvlos::HeadingLaw::kSmc, auvlos::HeadingLaw::kLqr}) {
    for (const auto vertical : {auvlos::VerticalControl::kPitch, auvlos::VerticalControl::kDepth}) {
      FullTick<T> tick;
      REQUIRE(tick.setUp(law, vertical));
      auvlos::NavState<T> bad;
      bad.yaw_rate_radps = std::numeric_limits<T>::quiet_NaN();
      const Counts counts = countAllocations([&] {
        for (int i = 0; i < 100000; ++i) {
          tick.step(T(0.05));
          if (i % 1000 == 0) {
            tick.sink += tick.follower.update(bad, T(0.05)).command.rudder_rad;
          }
        }
      });
      CHECK(counts.allocations == 0);
      CHECK(counts.eigen_refusals == 0);
      CHECK(std::isfinite(double(tick.sink)));
    }
  }
}

TEMPLATE_TEST_CASE("guidance ticks never allocate", "[guidance][alloc]", float, double) {
  using T = TestType;
  for (const auvlos::LosLaw law : {auvlos::LosLaw::kPlain, auvlos::LosLaw::kIntegral, auvlos::LosLaw::kAdaptive}) {
    Tick<T> tick;
    REQUIRE(tick.setUp(law));
    // Bad inputs take the held-output branch; include them in the window too.
    const T nan = std::numeric_limits<T>::quiet_NaN();
    const Counts counts = countAllocations([&] {
      for (int i = 0; i < 100000; ++i) {
        tick.step(T(0.1));
        if (i % 1000 == 0) {
          tick.sink += tick.guidance.update(auvlos::Vec3<T>(nan, T(0), T(0)), T(0.1)).heading_rad;
        }
      }
    });
    CHECK(counts.allocations == 0);
    CHECK(counts.eigen_refusals == 0);
    CHECK(std::isfinite(double(tick.sink)));
  }
}

TEST_CASE("the allocation counters see an allocation when there is one", "[guidance][alloc]") {
  // The harness itself must be able to fail: a heap Eigen matrix and a new are both caught.
  const Counts counts = countAllocations([] {
    Eigen::MatrixXd m(4, 4);
    m.setZero();
    int* volatile p = new int(3);
    delete p;
  });
  // Without the malloc replacement (sanitizer builds) only the new is seen.
  CHECK(counts.allocations >= (AUVLOS_TEST_COUNT_MALLOC ? 2u : 1u));
  CHECK(counts.eigen_refusals >= 1);
}
