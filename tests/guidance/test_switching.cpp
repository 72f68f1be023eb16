// Tests for include/auvlos/guidance/switching.hpp: the wheel-over distance of turn
// anticipation, and the wheel-over rule inside LosGuidance.
#include <catch2/catch.hpp>

#include <cmath>

#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/guidance/switching.hpp"
#include "guidance_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using guidance_test::kPiD;
using guidance_test::makePath;
using guidance_test::v3;

TEMPLATE_TEST_CASE("the wheel-over point lies R tan(turn / 2) before the waypoint", "[guidance][switching]", float,
                   double) {
  using T = TestType;
  // A circle of radius R tangent to two legs meeting at an angle turn: its tangent points lie
  // R tan(turn / 2) from the corner (right triangle corner - tangent point - centre).
  CHECK_THAT(double(auvlos::wheelOverDistance(T(kPiD / 2), T(20), T(100))), WithinRel(20.0, 1e-6));
  CHECK_THAT(double(auvlos::wheelOverDistance(T(kPiD / 4), T(25), T(200))),
             WithinRel(25.0 * std::tan(kPiD / 8), 1e-6));
  CHECK(auvlos::wheelOverDistance(T(0), T(25), T(200)) == T(0));  // no turn: switch at the corner
  // A sharp turn starts no earlier than half way along its leg; a U-turn too (tan(pi/2) unbounded).
  CHECK_THAT(double(auvlos::wheelOverDistance(T(kPiD * 0.9), T(25), T(60))), WithinRel(30.0, 1e-6));
  CHECK_THAT(double(auvlos::wheelOverDistance(T(kPiD), T(25), T(60))), WithinRel(30.0, 1e-6));
  CHECK(std::isfinite(double(auvlos::wheelOverDistance(T(kPiD), T(25), T(60)))));
}

TEMPLATE_TEST_CASE("the wheel-over rule switches a 90 deg corner R before it", "[guidance][switching]", float, double) {
  using T = TestType;
  // North 100 m, then east: a 90 deg starboard turn; R_turn = 20 m -> switch 20 m before.
  auvlos::LosParams<T> p;
  p.switch_rule = auvlos::SwitchRule::kWheelOver;
  p.turn_radius_m = T(20);
  auvlos::LosGuidance<T, 8> g;
  REQUIRE(g.setParams(p) == auvlos::Status::kOk);
  REQUIRE(g.setPath(makePath<T, 8>({v3<T>(0, 0, 0), v3<T>(100, 0, 0), v3<T>(100, 100, 0)})) == auvlos::Status::kOk);
  CHECK(g.update(v3<T>(79.5, 0, 0), T(0.1)).segment == 0);
  const auto out = g.update(v3<T>(80.5, 0, 0), T(0.1));
  CHECK(out.switched);
  CHECK(out.segment == 1);
  // The last leg has no turn after it: it ends at its end plane, not 20 m early.
  CHECK_FALSE(g.update(v3<T>(100, 95, 0), T(0.1)).finished);
  CHECK(g.update(v3<T>(100, 100.5, 0), T(0.1)).finished);

  // The distance follows the parameter: R_turn = 5 m switches 5 m before.
  p.turn_radius_m = T(5);
  REQUIRE(g.setParams(p) == auvlos::Status::kOk);
  g.reset();
  CHECK(g.update(v3<T>(94.5, 0, 0), T(0.1)).segment == 0);
  CHECK(g.update(v3<T>(95.5, 0, 0), T(0.1)).segment == 1);

  // A non-positive turn radius is refused.
  p.turn_radius_m = T(0);
  CHECK(g.setParams(p) == auvlos::Status::kInvalidParameter);
  // The wheel-over rule does not switch on switch_radius_m: a radius longer than a leg is fine.
  p.turn_radius_m = T(20);
  p.switch_radius_m = T(150);
  CHECK(g.setParams(p) == auvlos::Status::kOk);
}
