// Fuzz target: PotentialField + FieldPlanner (plan and sampleStreamline), float and double,
// fed arbitrary field gains, obstacles, goal, start and planner parameters.
//
// Input (FuzzInput encoding, fuzz_input.hpp): byte 0 picks the scalar (even: float, odd:
// double); then field gains, a flag (goal before or after the obstacles), up to capacity + 2
// obstacles, the goal, the start, planner parameters and up to 4 probe points.
// The step budget and the stall window are kept below 4000 and 1000 steps here (they are the
// caller's documented work bounds; larger ones only make an input slow).
//
// Invariants (each a trap): named statuses; finite results, samples and probes; with kOk the
// plan starts at the start, ends at (within the path's minimum segment of) the goal, and every
// waypoint and every segment lies outside every obstacle; every streamline sample lies outside
// every obstacle; no more steps than the budget.
#include "fuzz_input.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <cstring>

#include "auvlos/planner/field_planner.hpp"

namespace {

using auvlos::fuzz::FuzzInput;

constexpr std::size_t kObstacles = 8;   // obstacle capacity of the field
constexpr std::size_t kWaypoints = 32;  // waypoint capacity of the plan
constexpr std::size_t kSamples = 64;    // streamline samples
// Known finding (docs/fuzzing.md): distances are Eigen norms, whose squares overflow for
// coordinates beyond sqrt(max) (about 1e154 m in double, 2e19 m in float), so
// distance_to_goal_m can be +inf. Results are checked for finiteness only while every decoded
// coordinate and the step are below 1e-4 sqrt(max) [m].
template <class T>
double normSafeBound() {
  return 1e-4 * std::sqrt(double(std::numeric_limits<T>::max()));
}

bool namedStatus(auvlos::Status s) { return std::strcmp(auvlos::toString(s), "unknown") != 0; }

template <class T>
auvlos::Vec3<T> decodePoint(FuzzInput& in, const auvlos::Vec3<T>& def) {
  // Named locals: the evaluation order of constructor arguments is unspecified, and a corpus
  // file must decode the same way under every compiler.
  const T x = in.scalar(def.x());
  const T y = in.scalar(def.y());
  const T z = in.scalar(def.z());
  return auvlos::Vec3<T>(x, y, z);
}

template <class T>
bool normSafe(const auvlos::Vec3<T>& p) {
  return auvlos::isFinite(p) && double(p.cwiseAbs().maxCoeff()) < normSafeBound<T>();
}

template <class T>
void run(FuzzInput& in) {
  bool norm_safe = true;  // every decoded coordinate below normSafeBound
  using Field = auvlos::PotentialField<T, kObstacles>;
  Field field;
  typename Field::Params fp;
  fp.attractive_gain = in.scalar(fp.attractive_gain);
  fp.switch_distance_m = in.scalar(fp.switch_distance_m);
  fp.repulsive_gain = in.scalar(fp.repulsive_gain);
  fp.influence_distance_m = in.scalar(fp.influence_distance_m);
  AUVLOS_FUZZ_CHECK(namedStatus(field.setParams(fp)));

  const bool goal_first = (in.byte() & 1U) != 0;
  const auvlos::Vec3<T> default_goal(T(100), T(0), T(10));
  auvlos::Vec3<T> goal = default_goal;
  if (goal_first) {
    goal = decodePoint(in, default_goal);
    AUVLOS_FUZZ_CHECK(namedStatus(field.setGoal(goal)));
  }
  const std::size_t n = in.count(2, kObstacles + 2);
  for (std::size_t i = 0; i < n; ++i) {
    const auvlos::Vec3<T> centre = decodePoint(in, auvlos::Vec3<T>(T(30) + T(25) * T(i), T(i % 2 == 0 ? 3 : -3), T(10)));
    norm_safe = norm_safe && normSafe(centre);
    const std::size_t before = field.obstacleCount();
    const auvlos::Status s = field.addObstacle(centre, in.scalar(T(5)));
    AUVLOS_FUZZ_CHECK(namedStatus(s));
    AUVLOS_FUZZ_CHECK(field.obstacleCount() == before + (s == auvlos::Status::kOk ? 1U : 0U));
  }
  if (!goal_first) {
    goal = decodePoint(in, default_goal);
    AUVLOS_FUZZ_CHECK(namedStatus(field.setGoal(goal)));
  }
  if (field.hasGoal()) {
    AUVLOS_FUZZ_CHECK(field.clearance(field.goal()) > T(0));
  }
  const auvlos::Vec3<T> start = decodePoint(in, auvlos::Vec3<T>(T(0), T(0), T(10)));
  norm_safe = norm_safe && normSafe(goal) && normSafe(start);

  auvlos::FieldPlannerParams<T> pp;
  pp.step_m = in.scalar(pp.step_m);
  pp.max_steps = in.count(pp.max_steps, 4000);
  pp.goal_tolerance_m = in.scalar(pp.goal_tolerance_m);
  pp.min_force = in.scalar(pp.min_force);
  pp.stall_window_steps = in.count(pp.stall_window_steps, 1000);
  pp.stall_fraction = in.scalar(pp.stall_fraction);
  pp.max_heading_change_rad = in.scalar(pp.max_heading_change_rad);
  pp.max_spacing_m = in.scalar(pp.max_spacing_m);
  pp.min_segment_m = in.scalar(pp.min_segment_m);
  pp.max_steps = pp.max_steps < 4000 ? pp.max_steps : 4000;
  norm_safe = norm_safe && double(pp.step_m) < normSafeBound<T>();  // a step can carry it far too

  auvlos::FieldPlanner<T> planner;
  const auvlos::Status ps = planner.setParams(pp);
  AUVLOS_FUZZ_CHECK(namedStatus(ps));

  auvlos::WaypointPath<T, kWaypoints> path;
  if (pp.min_segment_m > T(0) && pp.min_segment_m < path.minSegmentLength()) {
    (void)path.setMinSegmentLength(pp.min_segment_m);  // the plan's documented precondition
  }
  const auvlos::FieldPlanResult<T> plan = auvlos::planPath(field, start, pp, path);
  AUVLOS_FUZZ_CHECK(namedStatus(plan.status));
  AUVLOS_FUZZ_CHECK(auvlos::isFinite(plan.final_pos_ned));
  AUVLOS_FUZZ_CHECK(!norm_safe || auvlos::isFinite(plan.distance_to_goal_m));
  AUVLOS_FUZZ_CHECK(plan.points == path.size());
  if (ps == auvlos::Status::kOk) {
    AUVLOS_FUZZ_CHECK(plan.steps <= pp.max_steps);
  }
  if (plan.status == auvlos::Status::kOk) {
    AUVLOS_FUZZ_CHECK(ps == auvlos::Status::kOk && field.hasGoal());
    AUVLOS_FUZZ_CHECK(path.size() >= 1);
    AUVLOS_FUZZ_CHECK(path.position(0) == start);
    AUVLOS_FUZZ_CHECK((path.position(path.size() - 1) - field.goal()).norm() <= path.minSegmentLength());
    for (std::size_t i = 0; i < path.size(); ++i) {
      AUVLOS_FUZZ_CHECK(field.clearance(path.position(i)) > T(0));
      if (i > 0) {
        AUVLOS_FUZZ_CHECK(field.segmentClearance(path.position(i - 1), path.position(i)) > T(0));
      }
    }
  }

  if (ps == auvlos::Status::kOk) {
    std::array<auvlos::Vec3<T>, kSamples> samples{};
    const auvlos::FieldPlanResult<T> line = planner.sampleStreamline(field, start, samples);
    AUVLOS_FUZZ_CHECK(namedStatus(line.status));
    AUVLOS_FUZZ_CHECK(line.points <= kSamples);
    AUVLOS_FUZZ_CHECK(auvlos::isFinite(line.final_pos_ned));
    AUVLOS_FUZZ_CHECK(!norm_safe || auvlos::isFinite(line.distance_to_goal_m));
    for (std::size_t i = 0; i < line.points; ++i) {
      AUVLOS_FUZZ_CHECK(auvlos::isFinite(samples[i]));
      AUVLOS_FUZZ_CHECK(field.clearance(samples[i]) > T(0));
    }
  }

  for (int probe = 0; probe < 4 && !in.empty(); ++probe) {
    const auvlos::Vec3<T> at = decodePoint(in, start);
    const auto sample = field.evaluate(at);
    AUVLOS_FUZZ_CHECK(namedStatus(sample.status));
    const bool gains_safe = double(fp.attractive_gain) < normSafeBound<T>() &&
                            double(fp.repulsive_gain) < normSafeBound<T>() &&
                            double(fp.switch_distance_m) < normSafeBound<T>();
    if (sample.status == auvlos::Status::kOk && norm_safe && gains_safe && normSafe(at)) {
      // Same finding: extreme points or gains overflow the force (docs/fuzzing.md).
      AUVLOS_FUZZ_CHECK(auvlos::isFinite(sample.force_ned) && auvlos::isFinite(sample.attractive_force_ned));
      // Not checked: the potential U itself overflows to +inf for finite points beyond about
      // 1e307 m (conic U_att = zeta d* |q - q_goal|), see docs/fuzzing.md, findings.
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  if ((in.byte() & 1U) == 0) {
    run<float>(in);
  } else {
    run<double>(in);
  }
  return 0;
}
