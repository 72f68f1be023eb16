// Tests for include/auvlos/path/waypoint_path.hpp.
#include <catch2/catch.hpp>

#include <limits>

#include "auvlos/path/waypoint_path.hpp"

using auvlos::Status;

TEMPLATE_TEST_CASE("waypoint path rejects bad waypoints and stays unchanged", "[path]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::WaypointPath<T, 3> path;
  CHECK_FALSE(path.isFollowable());
  REQUIRE(path.add(V(0, 0, 0)) == Status::kOk);
  CHECK_FALSE(path.isFollowable());

  const T nan = std::numeric_limits<T>::quiet_NaN();
  CHECK(path.add(V(nan, 0, 0)) == Status::kNonFiniteInput);
  CHECK(path.add(V(T(1e-4), 0, 0)) == Status::kDegenerateSegment);
  CHECK(path.add(V(10, 0, 0), T(-1)) == Status::kInvalidParameter);
  CHECK(path.add(V(10, 0, 0), nan) == Status::kNonFiniteInput);
  CHECK(path.size() == 1);

  REQUIRE(path.add(V(10, 0, 0), T(1.3)) == Status::kOk);
  REQUIRE(path.add(V(10, 5, 0)) == Status::kOk);
  CHECK(path.add(V(20, 5, 0)) == Status::kCapacityExceeded);
  CHECK(path.size() == 3);
  CHECK(path.isFollowable());
  CHECK(path.hasSpeed(1));
  CHECK_FALSE(path.hasSpeed(2));
  CHECK(path.speedOr(1, T(2)) == T(1.3));
  CHECK(path.speedOr(2, T(2)) == T(2));
  CHECK(path.length() == T(15));
  CHECK(path.shortestSegment() == T(5));
  CHECK(path.position(2) == V(10, 5, 0));
}

TEST_CASE("minimum segment length is configurable before waypoints are added", "[path]") {
  auvlos::WaypointPath<double, 4> path;
  CHECK(path.setMinSegmentLength(0.0) == Status::kInvalidParameter);
  REQUIRE(path.setMinSegmentLength(2.0) == Status::kOk);
  REQUIRE(path.add(Eigen::Vector3d(0, 0, 0)) == Status::kOk);
  CHECK(path.add(Eigen::Vector3d(1.5, 0, 0)) == Status::kDegenerateSegment);
  CHECK(path.setMinSegmentLength(1.0) == Status::kInvalidParameter);  // not empty any more
  CHECK(path.add(Eigen::Vector3d(2.5, 0, 0)) == Status::kOk);
  path.clear();
  CHECK(path.empty());
  CHECK(path.minSegmentLength() == 2.0);
}
