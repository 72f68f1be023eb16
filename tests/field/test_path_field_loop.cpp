// Closed kinematic loops: a unicycle at constant speed flies the line and orbit fields
// (include/auvlos/field/line_field.hpp, orbit_field.hpp) and converges onto the path.
#include <catch2/catch.hpp>

#include <cmath>

#include "auvlos/field/line_field.hpp"
#include "auvlos/field/orbit_field.hpp"
#include "auvlos/math/angles.hpp"
#include "auvlos/math/saturation.hpp"

using auvlos::Status;

namespace {

/// Kinematic vehicle: constant speed, first-order heading response with a turn-rate limit,
/// ideal pitch tracking; z grows downwards, so pitching up (theta > 0) reduces depth.
template <class T>
struct Unicycle {
  auvlos::Vec3<T> pos_ned;
  T heading_rad;
  static constexpr T kSpeed{T(1.5)};        // [m/s]
  static constexpr T kHeadingGain{T(1)};    // [1/s]
  static constexpr T kMaxTurnRate{T(0.2)};  // [rad/s]: minimum turn radius 7.5 m

  void step(T course_cmd_rad, T pitch_cmd_rad, T dt) {
    const T rate = auvlos::saturate(kHeadingGain * auvlos::ssa(course_cmd_rad - heading_rad), kMaxTurnRate);
    heading_rad = auvlos::ssa(heading_rad + rate * dt);
    pos_ned.x() += kSpeed * std::cos(pitch_cmd_rad) * std::cos(heading_rad) * dt;
    pos_ned.y() += kSpeed * std::cos(pitch_cmd_rad) * std::sin(heading_rad) * dt;
    pos_ned.z() -= kSpeed * std::sin(pitch_cmd_rad) * dt;
  }
};

struct LoopErrors {
  double initial_cross_track_m;
  double max_late_cross_track_m;  // over the last 100 s
  double max_late_depth_error_m;
};

template <class T, class Field>
LoopErrors fly(Field& field, Unicycle<T> vehicle) {
  const T dt = T(0.1);
  const int steps = 6000;  // 600 s
  LoopErrors e{0.0, 0.0, 0.0};
  for (int i = 0; i < steps; ++i) {
    const auto out = field.compute(vehicle.pos_ned);
    REQUIRE(out.status == Status::kOk);
    if (i == 0) {
      e.initial_cross_track_m = std::abs(double(out.cross_track_m));
    }
    if (i >= steps - 1000) {
      e.max_late_cross_track_m = std::max(e.max_late_cross_track_m, std::abs(double(out.cross_track_m)));
      e.max_late_depth_error_m = std::max(e.max_late_depth_error_m, std::abs(double(out.depth_error_m)));
    }
    vehicle.step(out.course_rad, out.pitch_rad, dt);
  }
  return e;
}

}  // namespace

TEMPLATE_TEST_CASE("a unicycle flying the line field converges onto the line", "[field][line][loop]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::LineField<T> field;
  auvlos::LineFieldParams<T> p;
  p.approach_angle_rad = auvlos::kPi<T> / T(3);
  p.gain_per_m = T(0.05);
  REQUIRE(field.setParams(p) == Status::kOk);
  REQUIRE(field.setLine(V(0, 0, 20), T(0.5)) == Status::kOk);
  for (const T side : {T(1), T(-1)}) {
    // Start 80 m to one side, 20 m too deep, heading away from the line.
    const LoopErrors e = fly(field, Unicycle<T>{V(-50, side * 80, 40), T(side > 0 ? 2.5 : -1.5)});
    CHECK(e.initial_cross_track_m > 40.0);
    CHECK(e.max_late_cross_track_m < 0.2);
    CHECK(e.max_late_depth_error_m < 0.1);
  }
}

TEMPLATE_TEST_CASE("a unicycle flying the orbit field converges onto the circle in both directions",
                   "[field][orbit][loop]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  for (const auvlos::OrbitDirection dir :
       {auvlos::OrbitDirection::kClockwise, auvlos::OrbitDirection::kCounterClockwise}) {
    auvlos::OrbitField<T> field;
    auvlos::OrbitFieldParams<T> p;
    p.gain = T(5);
    REQUIRE(field.setParams(p) == Status::kOk);
    // Steady state on the circle: the heading loop lags the turn rate V/rho by (V/rho)/K_psi,
    // which the field cancels at an offset where its slope k/rho gives that angle:
    // e_ss ~ V / (K_psi k) = 1.5 / 5 = 0.3 m (Nelson et al. add a feed-forward to remove it).
    const double steady_offset_m = double(Unicycle<T>::kSpeed / (Unicycle<T>::kHeadingGain * p.gain));
    REQUIRE(field.setOrbit(V(10, -20, 30), T(40), dir) == Status::kOk);
    // From far outside and from near the centre.
    for (const V& start : {V(150, 60, 10), V(12, -18, 35)}) {
      const LoopErrors e = fly(field, Unicycle<T>{start, T(1)});
      CHECK(e.initial_cross_track_m > 35.0);
      CHECK(e.max_late_cross_track_m < 1.2 * steady_offset_m);
      CHECK(e.max_late_depth_error_m < 0.1);
    }
  }
}
