// Tests for include/auvlos/planner/field_planner.hpp.
// Eigen checks for heap use in this executable (its only translation unit is this file).
#define EIGEN_RUNTIME_NO_MALLOC
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>

#include "auvlos/planner/field_planner.hpp"

using auvlos::Status;
using Catch::Matchers::WithinAbs;

namespace {

template <class T>
using Field = auvlos::PotentialField<T, 8>;

/// Distance from a point to a segment, from the projection (independent of the library).
template <class T>
double pointSegmentDistance(const auvlos::Vec3<T>& p, const auvlos::Vec3<T>& a, const auvlos::Vec3<T>& b) {
  const Eigen::Vector3d pa = (p - a).template cast<double>();
  const Eigen::Vector3d ab = (b - a).template cast<double>();
  const double t = std::max(0.0, std::min(1.0, pa.dot(ab) / ab.squaredNorm()));
  return (pa - t * ab).norm();
}

template <class T, std::size_t N>
void requireClearOfObstacles(const Field<T>& field, const auvlos::WaypointPath<T, N>& path) {
  for (std::size_t j = 0; j < field.obstacleCount(); ++j) {
    const auto& obstacle = field.obstacle(j);
    for (std::size_t i = 0; i < path.size(); ++i) {
      REQUIRE((path.position(i) - obstacle.centre_ned).norm() > obstacle.radius_m);
      if (i > 0) {
        REQUIRE(pointSegmentDistance(obstacle.centre_ned, path.position(i - 1), path.position(i)) >
                double(obstacle.radius_m));
      }
    }
  }
}

/// The seed's Fig. 3: two close obstacles symmetric about the start-goal line.
template <class T>
Field<T> twoCloseObstacles() {
  using V = auvlos::Vec3<T>;
  Field<T> field;
  REQUIRE(field.setGoal(V(100, 0, 10)) == Status::kOk);
  REQUIRE(field.addObstacle(V(50, 4, 10), T(3)) == Status::kOk);
  REQUIRE(field.addObstacle(V(50, -4, 10), T(3)) == Status::kOk);
  return field;
}

/// An obstacle field with a clear way through around the obstacles.
template <class T>
Field<T> scatteredObstacles() {
  using V = auvlos::Vec3<T>;
  Field<T> field;
  REQUIRE(field.setGoal(V(120, 30, 10)) == Status::kOk);
  REQUIRE(field.addObstacle(V(30, 6, 10), T(5)) == Status::kOk);
  REQUIRE(field.addObstacle(V(55, 20, 10), T(4)) == Status::kOk);
  REQUIRE(field.addObstacle(V(80, 14, 12), T(6)) == Status::kOk);
  REQUIRE(field.addObstacle(V(100, 32, 10), T(3)) == Status::kOk);
  REQUIRE(field.addObstacle(V(60, -10, 10), T(4)) == Status::kOk);
  return field;
}

}  // namespace

TEMPLATE_TEST_CASE("planner reaches the goal around an obstacle field with every waypoint outside every obstacle",
                   "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const auto field = scatteredObstacles<T>();
  auvlos::FieldPlanner<T> planner;
  auvlos::WaypointPath<T, 64> path;
  const V start(0, 0, 10);
  const auto result = planner.plan(field, start, path);
  REQUIRE(result.status == Status::kOk);
  CHECK(result.distance_to_goal_m <= planner.params().goal_tolerance_m);
  REQUIRE(path.size() >= 3);
  CHECK(result.points == path.size());
  CHECK(path.position(0) == start);
  CHECK(path.position(path.size() - 1) == field.goal());
  requireClearOfObstacles(field, path);
  // The plan is not much longer than the straight line (it goes around, it does not wander).
  CHECK(double(path.length()) < 1.3 * double((field.goal() - start).norm()));
  // Segments respect the spacing bounds (the last one may be shorter, ending at the goal).
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    const T len = (path.position(i) - path.position(i - 1)).norm();
    CHECK(len <= planner.params().max_spacing_m + planner.params().step_m);
  }
  INFO("waypoints " << path.size() << " steps " << result.steps);
}

TEMPLATE_TEST_CASE("planner reports a local minimum in front of two close obstacles", "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const auto field = twoCloseObstacles<T>();
  auvlos::FieldPlanner<T> planner;
  auvlos::WaypointPath<T, 64> path;
  const auto result = planner.plan(field, V(0, 0, 10), path);
  CHECK(result.status == Status::kLocalMinimum);
  // Trapped in front of the pair, on the symmetry line, far from the goal.
  CHECK(result.final_pos_ned.x() < T(50));
  CHECK(result.final_pos_ned.x() > T(40));
  CHECK_THAT(double(result.final_pos_ned.y()), WithinAbs(0.0, 1e-3));
  CHECK(result.distance_to_goal_m > T(50));
  // Found soon after arriving: well within the budget.
  CHECK(result.steps < planner.params().max_steps / 10);
  CHECK(path.size() >= 1);

  // The same pair spread apart leaves a wide gap: a normal run, not flagged.
  Field<T> wide;
  REQUIRE(wide.setGoal(V(100, 0, 10)) == Status::kOk);
  REQUIRE(wide.addObstacle(V(50, 12, 10), T(3)) == Status::kOk);
  REQUIRE(wide.addObstacle(V(50, -12, 10), T(3)) == Status::kOk);
  const auto open = planner.plan(wide, V(0, 0, 10), path);
  CHECK(open.status == Status::kOk);
  requireClearOfObstacles(wide, path);
}

TEMPLATE_TEST_CASE("streamline sampling fills the array step by step to the goal", "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const auto field = scatteredObstacles<T>();
  auvlos::FieldPlanner<T> planner;
  std::array<V, 2000> samples{};
  const auto result = planner.sampleStreamline(field, V(0, 0, 10), samples);
  REQUIRE(result.status == Status::kOk);
  REQUIRE(result.points == result.steps + 1);
  CHECK(samples[0] == V(0, 0, 10));
  for (std::size_t i = 1; i < result.points; ++i) {
    REQUIRE(double((samples[i] - samples[i - 1]).norm()) <= double(planner.params().step_m) * (1 + 1e-5));
    REQUIRE(field.clearance(samples[i]) > T(0));
  }
  CHECK(double((samples[result.points - 1] - field.goal()).norm()) <= double(planner.params().goal_tolerance_m));

  std::array<V, 10> few{};
  const auto full = planner.sampleStreamline(field, V(0, 0, 10), few);
  CHECK(full.status == Status::kCapacityExceeded);
  CHECK(full.points == 10);
}

TEMPLATE_TEST_CASE("planner reports capacity and no progress", "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const auto field = scatteredObstacles<T>();
  auvlos::FieldPlanner<T> planner;
  auvlos::FieldPlannerParams<T> p;
  p.max_spacing_m = T(10);
  p.min_segment_m = T(5);
  REQUIRE(planner.setParams(p) == Status::kOk);
  auvlos::WaypointPath<T, 4> small;
  const auto crowded = planner.plan(field, V(0, 0, 10), small);
  CHECK(crowded.status == Status::kCapacityExceeded);
  CHECK(small.size() == 4);
  requireClearOfObstacles(field, small);

  p = auvlos::FieldPlannerParams<T>{};
  p.max_steps = 25;
  REQUIRE(planner.setParams(p) == Status::kOk);
  auvlos::WaypointPath<T, 64> path;
  const auto short_budget = planner.plan(field, V(0, 0, 10), path);
  CHECK(short_budget.status == Status::kNoProgress);
  CHECK(short_budget.steps == 25);
  CHECK(short_budget.distance_to_goal_m > T(100));
}

TEMPLATE_TEST_CASE("a finer heading threshold gives more waypoints", "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const auto field = scatteredObstacles<T>();
  auvlos::FieldPlannerParams<T> coarse;
  coarse.max_heading_change_rad = T(0.5);
  auvlos::FieldPlannerParams<T> fine = coarse;
  fine.max_heading_change_rad = T(0.05);
  fine.min_segment_m = T(2);
  auvlos::WaypointPath<T, 128> a;
  auvlos::WaypointPath<T, 128> b;
  REQUIRE(auvlos::planPath(field, V(0, 0, 10), coarse, a).status == Status::kOk);
  REQUIRE(auvlos::planPath(field, V(0, 0, 10), fine, b).status == Status::kOk);
  CHECK(b.size() > a.size());
  requireClearOfObstacles(field, a);
  requireClearOfObstacles(field, b);
}

TEMPLATE_TEST_CASE("planner rejects bad input without crashing", "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const auto field = scatteredObstacles<T>();
  auvlos::FieldPlanner<T> planner;
  auvlos::FieldPlannerParams<T> p;
  p.step_m = T(0);
  CHECK(planner.setParams(p) == Status::kInvalidParameter);
  p.step_m = T(-1);
  CHECK(planner.setParams(p) == Status::kInvalidParameter);
  p.step_m = nan;
  CHECK(planner.setParams(p) == Status::kNonFiniteInput);
  p = auvlos::FieldPlannerParams<T>{};
  p.goal_tolerance_m = T(0);
  CHECK(planner.setParams(p) == Status::kInvalidParameter);
  p = auvlos::FieldPlannerParams<T>{};
  p.stall_fraction = T(1);
  CHECK(planner.setParams(p) == Status::kInvalidParameter);
  p = auvlos::FieldPlannerParams<T>{};
  p.min_segment_m = T(60);  // longer than max_spacing
  CHECK(planner.setParams(p) == Status::kInvalidParameter);
  p = auvlos::FieldPlannerParams<T>{};
  p.max_steps = 0;
  CHECK(planner.setParams(p) == Status::kInvalidParameter);
  CHECK(planner.params().step_m == auvlos::FieldPlannerParams<T>{}.step_m);

  auvlos::WaypointPath<T, 16> path;
  REQUIRE(path.add(V(1, 2, 3)) == Status::kOk);
  const auto bad_start = planner.plan(field, V(nan, 0, 0), path);
  CHECK(bad_start.status == Status::kNonFiniteInput);
  CHECK(path.empty());
  CHECK(bad_start.final_pos_ned.allFinite());
  CHECK(planner.plan(field, V(30, 6, 10), path).status == Status::kInvalidParameter);  // inside an obstacle
  CHECK(planner.plan(Field<T>{}, V(0, 0, 0), path).status == Status::kNotInitialized);  // no goal
  p.step_m = T(-1);
  CHECK(auvlos::planPath(field, V(0, 0, 10), p, path).status == Status::kInvalidParameter);

  // A goal inside an obstacle never gets into the field.
  Field<T> blocked;
  REQUIRE(blocked.addObstacle(V(50, 0, 0), T(5)) == Status::kOk);
  CHECK(blocked.setGoal(V(52, 1, 0)) == Status::kInvalidParameter);
  CHECK(planner.plan(blocked, V(0, 0, 0), path).status == Status::kNotInitialized);

  // Starting at the goal: a trivial plan.
  const auto there = planner.plan(field, field.goal(), path);
  CHECK(there.status == Status::kOk);
  CHECK(there.steps == 0);
}

TEMPLATE_TEST_CASE("planning and sampling allocate nothing on the heap", "[planner]", float, double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  const auto field = scatteredObstacles<T>();
  auvlos::FieldPlanner<T> planner;
  auvlos::WaypointPath<T, 64> path;
  std::array<V, 1000> samples{};
  Eigen::internal::set_is_malloc_allowed(false);
  const auto planned = planner.plan(field, V(0, 0, 10), path);
  const auto sampled = planner.sampleStreamline(field, V(0, 0, 10), samples);
  Eigen::internal::set_is_malloc_allowed(true);
  CHECK(planned.status == Status::kOk);
  CHECK(sampled.status == Status::kOk);
}

// Fuzz finding (tests/fuzz/corpus/fuzz_field_planner/finding_step_jumps_obstacle.bin, decoded):
// a streamline step far longer than a small obstacle lands beyond it, so the endpoint is
// clear while the step itself, and the plan's segment along it, cuts the obstacle.
TEMPLATE_TEST_CASE("a long step never jumps over a small obstacle on the way to the goal", "[planner]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::FieldPlannerParams<T> params;
  params.step_m = T(1750);  // one step from the start would reach the goal 160 m away
  params.goal_tolerance_m = T(27);
  const V start(-60, 0, 10);
  auvlos::WaypointPath<T, 32> path;

  // Obstacle of radius 1 cm on the start-goal line. Start, goal and obstacle centre are on
  // one line parallel to x, so the force (attraction towards the goal, repulsion away from the
  // centre) points along that line everywhere on it and the streamline cannot leave it: it
  // cannot get past the obstacle, and no plan may be reported as reaching the goal.
  Field<T> on_line;
  REQUIRE(on_line.setGoal(V(100, 0, 10)) == Status::kOk);
  REQUIRE(on_line.addObstacle(V(30, 0, 10), T(0.01)) == Status::kOk);
  const auto blocked = auvlos::planPath(on_line, start, params, path);
  CHECK(blocked.status != Status::kOk);
  CHECK(blocked.final_pos_ned.x() < T(30));
  requireClearOfObstacles(on_line, path);

  // The obstacle half a metre off the line, radius 1 m: the line still cuts it, but the
  // streamline can go round; a plan reported as reaching the goal must be clear of it.
  Field<T> off_line;
  REQUIRE(off_line.setGoal(V(100, 0, 10)) == Status::kOk);
  REQUIRE(off_line.addObstacle(V(30, T(0.5), 10), T(1)) == Status::kOk);
  const auto around = auvlos::planPath(off_line, start, params, path);
  INFO("status " << auvlos::toString(around.status) << " waypoints " << path.size());
  CHECK(around.status == Status::kOk);
  requireClearOfObstacles(off_line, path);
}

// The straight link from the streamline's last point (within the goal tolerance) to the goal
// is a segment of the plan too.
TEMPLATE_TEST_CASE("the last link into the goal is clear even with a wide goal tolerance", "[planner]", float,
                   double) {
  using T = TestType;
  using V = auvlos::Vec3<T>;
  auvlos::FieldPlannerParams<T> params;
  params.goal_tolerance_m = T(30);  // reached at x = 70, 15 m before an obstacle at x = 85
  Field<T> field;
  REQUIRE(field.setGoal(V(100, 0, 10)) == Status::kOk);
  REQUIRE(field.addObstacle(V(85, T(0.5), 10), T(1)) == Status::kOk);
  auvlos::WaypointPath<T, 32> path;
  const auto result = auvlos::planPath(field, V(0, 0, 10), params, path);
  INFO("status " << auvlos::toString(result.status) << " waypoints " << path.size());
  CHECK(result.status == Status::kOk);
  requireClearOfObstacles(field, path);
}
