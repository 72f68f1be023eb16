// After the last waypoint the guidance holds the final heading and the final waypoint's
// depth, level, whatever the slope of the last leg.
#include <catch2/catch.hpp>

#include <cmath>

#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/math/angles.hpp"
#include "guidance_support.hpp"

using guidance_test::v3;

TEMPLATE_TEST_CASE("past the last waypoint of a steep dive the vehicle levels at the final depth",
                   "[guidance][end]", float, double) {
  using T = TestType;
  // A last leg diving 59 deg, steeper than the 30 deg pitch limit: the vehicle meets the end
  // plane well above 60 m. Kinematic vehicle at 1.3 m/s, pitch as commanded, heading rate
  // limited to 3 deg/s. Held on the last leg's slope it would keep diving at 30 deg (0.65 m/s
  // down); held level at 60 m it closes on the depth by vertical LOS (time constant
  // Delta_v / U = 7.7 s) and is there within 0.5 m after 120 s; the heading is the leg's.
  const auto path = guidance_test::makePath<T, 4>({v3<T>(0, 0, 10), v3<T>(100, 0, 10), v3<T>(130, 0, 60)});
  auvlos::LosGuidance<T, 4> g;
  REQUIRE(g.setParams(auvlos::LosParams<T>{}) == auvlos::Status::kOk);
  REQUIRE(g.setPath(path) == auvlos::Status::kOk);
  auvlos::Vec3<T> pos = v3<T>(0, 0, 10);
  T heading = T(0);
  const T dt = T(0.1);
  double finished_at = -1.0;
  auvlos::LosOutput<T> out;
  for (int k = 0; k < 6000; ++k) {
    out = g.update(pos, dt);
    if (out.finished && finished_at < 0.0) {
      finished_at = k * 0.1;
      CHECK(pos.z() < T(55));  // the slope could not be flown: the end plane is met high
    }
    if (finished_at >= 0.0 && k * 0.1 > finished_at + 120.0) {
      break;
    }
    const T rate_limit = T(3.0 * guidance_test::kPiD / 180.0);
    const T err = auvlos::ssa(out.heading_rad - heading);
    heading += std::fmax(-rate_limit, std::fmin(rate_limit, err / T(2))) * dt;
    pos = guidance_test::kinematicStep(pos, heading, out.pitch_rad, T(1.3), dt, auvlos::Vec3<T>(auvlos::Vec3<T>::Zero()));
  }
  REQUIRE(finished_at > 0.0);
  CHECK(std::fabs(double(pos.z()) - 60.0) < 0.5);
  CHECK(std::fabs(double(out.pitch_rad)) < 1.0 * guidance_test::kPiD / 180.0);
  CHECK(std::fabs(double(auvlos::ssa(out.heading_rad))) < 1.0 * guidance_test::kPiD / 180.0);
  CHECK(out.status == auvlos::Status::kFinished);
}
