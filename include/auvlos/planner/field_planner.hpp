/// @file
/// Potential-field planner: follow the normalised force F/|F| of a `PotentialField` from a
/// start towards the goal in steps of ds, and decimate the streamline into a `WaypointPath`
/// for LOS guidance (seed §2–3; design: "Planner").
///
/// Streamline: q_{k+1} = q_k + min(ds, |q_k - q_goal|) F(q_k)/|F(q_k)|. A step whose straight
/// segment would touch an obstacle is halved (up to `kMaxStepHalvings` times); checking the
/// segment, not only its end, keeps a long step from jumping over a small obstacle.
///
/// Stopping, in this order at every step:
///  - |q - q_goal| <= goal tolerance and the straight link from q to the goal is clear of every
///    obstacle: reached (kOk);
///  - |F| < min_force away from the goal: a stationary point of U (kLocalMinimum);
///  - stall: over each window of W steps the net displacement is below stall_fraction W ds,
///    i.e. the streamline oscillates in a well (kLocalMinimum; seed §2.3, Fig. 3);
///  - no admissible step, or the step budget is spent (kNoProgress).
///
/// Decimation: a streamline point becomes a waypoint when the flow direction has turned by
/// more than max_heading_change since the last waypoint, or when it is max_spacing from it,
/// provided it is at least min_segment from it. Independently, when the straight segment
/// from the last waypoint to the current point would cut an obstacle, the previous point
/// (whose segment was clear) becomes a waypoint. Every streamline step and the final link to
/// the goal are clear, so this always finds a clear segment; `PathDecimator::append`, the one
/// place a waypoint enters the path, still refuses (kNoProgress) any segment that is not.
/// Hence on kOk every waypoint and every segment of the plan lies outside every obstacle.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "auvlos/field/potential_field.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Parameters of the field planner.
template <class T>
struct FieldPlannerParams {
  T step_m{T(1)};                             ///< ds, streamline step, > 0 [m]
  std::size_t max_steps{5000};                ///< step budget, >= 1
  T goal_tolerance_m{T(2)};                   ///< reached within this of the goal, > 0 [m]
  T min_force{T(1e-3)};                       ///< |F| below this away from the goal is a minimum, >= 0 [1/m]
  std::size_t stall_window_steps{40};         ///< W, steps per stall check, >= 2
  T stall_fraction{T(0.25)};                  ///< stalled when net displacement < this * W * ds, in (0, 1) [-]
  T max_heading_change_rad{kPi<T> / T(18)};   ///< turn that starts a new waypoint, in (0, pi] [rad]
  T max_spacing_m{T(40)};                     ///< longest segment, >= min_segment_m [m]
  T min_segment_m{T(5)};                      ///< shortest segment (except where clearance needs one), > 0 [m]
};

/// Outcome of a planning or sampling run.
template <class T>
struct FieldPlanResult {
  Status status{Status::kNotInitialized};  ///< kOk (goal reached), kLocalMinimum, kNoProgress,
                                           ///< kCapacityExceeded, kInvalidParameter, kNonFiniteInput,
                                           ///< kNotInitialized (field without goal), kDegenerateSegment
  std::size_t steps{0};                    ///< streamline steps taken
  std::size_t points{0};                   ///< waypoints (plan) or samples (streamline) written
  T distance_to_goal_m{T(0)};              ///< distance from the last streamline point to the goal [m]
  Vec3<T> final_pos_ned{Vec3<T>::Zero()};  ///< last streamline point, NED [m]
};

/// Validate planner parameters. @return kOk, kNonFiniteInput or kInvalidParameter.
template <class T>
Status validateFieldPlannerParams(const FieldPlannerParams<T>& p) noexcept {
  if (!allFinite(p.step_m, p.goal_tolerance_m, p.min_force, p.stall_fraction, p.max_heading_change_rad,
                 p.max_spacing_m, p.min_segment_m)) {
    return Status::kNonFiniteInput;
  }
  const bool ok = p.step_m > T(0) && p.max_steps >= 1 && p.goal_tolerance_m > T(0) && p.min_force >= T(0) &&
                  p.stall_window_steps >= 2 && p.stall_fraction > T(0) && p.stall_fraction < T(1) &&
                  p.max_heading_change_rad > T(0) && p.max_heading_change_rad <= kPi<T> && p.min_segment_m > T(0) &&
                  p.max_spacing_m >= p.min_segment_m;
  return ok ? Status::kOk : Status::kInvalidParameter;
}

/// Angle between two unit vectors [rad].
template <class T>
T angleBetweenUnit(const Vec3<T>& a, const Vec3<T>& b) noexcept {
  using std::acos;
  return acos(clamp(a.dot(b), T(-1), T(1)));
}

namespace detail {

/// Integrate the normalised streamline from `start`, calling `visit(pos, dir)` after every
/// step with the new point and the unit direction of that step; a status other than kOk from
/// `visit` stops the run with that status. See the file comment for the stopping rules.
/// Precondition: params valid, field has a goal, start finite and outside every obstacle.
template <class T, std::size_t K, class Visit>
FieldPlanResult<T> traceStreamline(const PotentialField<T, K>& field, const Vec3<T>& start_ned,
                                   const FieldPlannerParams<T>& p, Visit&& visit) noexcept {
  constexpr int kMaxStepHalvings = 8;  // a step 1/256 of ds still not admissible: give up
  FieldPlanResult<T> out;
  Vec3<T> pos = start_ned;
  Vec3<T> anchor = start_ned;  // position at the start of the current stall window
  const T stall_distance = p.stall_fraction * T(p.stall_window_steps) * p.step_m;
  out.status = Status::kNoProgress;
  while (true) {
    const T distance = (pos - field.goal()).norm();
    out.final_pos_ned = pos;
    out.distance_to_goal_m = distance;
    if (distance <= p.goal_tolerance_m && field.segmentClearance(pos, field.goal()) > T(0)) {
      out.status = Status::kOk;
      return out;
    }
    if (out.steps >= p.max_steps) {
      out.status = Status::kNoProgress;
      return out;
    }
    const Vec3<T> force = field.evaluate(pos).force_ned;
    const T magnitude = force.norm();
    if (!(magnitude >= p.min_force) || !(magnitude > T(0))) {
      out.status = Status::kLocalMinimum;
      return out;
    }
    const Vec3<T> dir = force / magnitude;
    T step = p.step_m < distance ? p.step_m : distance;
    Vec3<T> next = pos + step * dir;
    for (int i = 0; i < kMaxStepHalvings && !(field.segmentClearance(pos, next) > T(0)); ++i) {
      step *= T(0.5);
      next = pos + step * dir;
    }
    if (!(field.segmentClearance(pos, next) > T(0)) || !isFinite(next)) {
      out.status = Status::kNoProgress;
      return out;
    }
    pos = next;
    ++out.steps;
    const Status visited = visit(pos, dir);
    if (visited != Status::kOk) {
      out.status = visited;
      out.final_pos_ned = pos;
      out.distance_to_goal_m = (pos - field.goal()).norm();
      return out;
    }
    if (out.steps % p.stall_window_steps == 0) {
      if ((pos - anchor).norm() < stall_distance) {
        out.status = Status::kLocalMinimum;
        out.final_pos_ned = pos;
        out.distance_to_goal_m = (pos - field.goal()).norm();
        return out;
      }
      anchor = pos;
    }
  }
}

/// Checks shared by planning and sampling. @return kOk or the reason not to start.
template <class T, std::size_t K>
Status checkStart(const PotentialField<T, K>& field, const Vec3<T>& start_ned, const FieldPlannerParams<T>& p) noexcept {
  const Status params = validateFieldPlannerParams(p);
  if (params != Status::kOk) {
    return params;
  }
  if (!isFinite(start_ned)) {
    return Status::kNonFiniteInput;
  }
  if (!field.hasGoal()) {
    return Status::kNotInitialized;
  }
  if (!(field.clearance(start_ned) > T(0))) {
    return Status::kInvalidParameter;  // start inside an obstacle
  }
  return Status::kOk;
}

/// Builds the waypoint path from streamline points; holds the newest waypoint back so the
/// goal can replace it when the two would be closer than the minimum segment.
/// Relies on `traceStreamline`: the segment between consecutive streamline points, and from
/// the last one to the goal, is clear of every obstacle.
template <class T, std::size_t K, std::size_t N>
class PathDecimator {
 public:
  PathDecimator(const PotentialField<T, K>& field, const FieldPlannerParams<T>& p, WaypointPath<T, N>& path) noexcept
      : field_(field), params_(p), path_(path) {}

  Status begin(const Vec3<T>& start_ned) noexcept {
    path_.clear();
    last_wp_ = start_ned;
    prev_ = start_ned;
    return path_.add(start_ned);  // the first waypoint: no segment yet
  }

  /// One streamline point with the unit direction of the step that reached it.
  Status visit(const Vec3<T>& pos, const Vec3<T>& dir) noexcept {
    if (!has_ref_dir_) {
      ref_dir_ = dir;
      has_ref_dir_ = true;
    }
    Status st = Status::kOk;
    if (!(field_.segmentClearance(last_wp_, pos) > T(0))) {
      st = emit(prev_);  // last_wp_ -> prev_ was clear; prev_ -> pos is a (clear) streamline step
      ref_dir_ = dir;
    } else {
      const T spacing = (pos - last_wp_).norm();
      const bool turned = angleBetweenUnit(dir, ref_dir_) > params_.max_heading_change_rad;
      if ((turned || spacing >= params_.max_spacing_m) && spacing >= params_.min_segment_m) {
        st = emit(pos);
        ref_dir_ = dir;
      }
    }
    prev_ = pos;
    return st;
  }

  /// Close the path at the goal (after the streamline reached it).
  Status finish(const Vec3<T>& goal_ned) noexcept {
    if (has_pending_ && (goal_ned - pending_).norm() < params_.min_segment_m &&
        field_.segmentClearance(path_.position(path_.size() - 1), goal_ned) > T(0)) {
      has_pending_ = false;  // the goal takes the place of the too-close waypoint
    }
    if (has_pending_) {
      const Status st = commitPending();
      if (st != Status::kOk) {
        return st;
      }
    }
    const Vec3<T>& last = path_.position(path_.size() - 1);
    if ((goal_ned - last).norm() < path_.minSegmentLength()) {
      return Status::kOk;  // already there
    }
    if (!(field_.segmentClearance(last, goal_ned) > T(0)) && (prev_ - last).norm() >= path_.minSegmentLength()) {
      const Status st = append(prev_);  // the streamline's last point: its link to the goal is clear
      if (st != Status::kOk) {
        return st;
      }
    }
    return append(goal_ned);
  }

 private:
  Status emit(const Vec3<T>& p) noexcept {
    if (has_pending_) {
      const Status st = commitPending();
      if (st != Status::kOk) {
        return st;
      }
    }
    pending_ = p;
    has_pending_ = true;
    last_wp_ = p;
    return Status::kOk;
  }

  Status commitPending() noexcept {
    has_pending_ = false;
    return append(pending_);
  }

  /// The one place a waypoint after the start enters the path: only with a clear segment
  /// from the path's last waypoint. @return kOk, kNoProgress (the segment would touch an
  /// obstacle; nothing added) or the status of `WaypointPath::add`
  Status append(const Vec3<T>& p) noexcept {
    if (!(field_.segmentClearance(path_.position(path_.size() - 1), p) > T(0))) {
      return Status::kNoProgress;
    }
    return path_.add(p);
  }

  const PotentialField<T, K>& field_;     ///< obstacles for the clearance checks
  const FieldPlannerParams<T>& params_;   ///< decimation parameters
  WaypointPath<T, N>& path_;              ///< output
  Vec3<T> last_wp_{Vec3<T>::Zero()};      ///< newest waypoint (committed or pending), NED [m]
  Vec3<T> prev_{Vec3<T>::Zero()};         ///< previous streamline point, NED [m]
  Vec3<T> pending_{Vec3<T>::Zero()};      ///< waypoint not yet in the path, NED [m]
  Vec3<T> ref_dir_{Vec3<T>::UnitX()};     ///< flow direction at the newest waypoint [-]
  bool has_pending_{false};               ///< pending_ holds a waypoint
  bool has_ref_dir_{false};               ///< ref_dir_ has been set
};

}  // namespace detail

/// The planner: parameters plus the two runs (plan into waypoints, sample a streamline).
template <class T>
class FieldPlanner {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  using Params = FieldPlannerParams<T>;
  using Result = FieldPlanResult<T>;

  /// @return kOk, kNonFiniteInput or kInvalidParameter (nothing changed).
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    const Status st = validateFieldPlannerParams(p);
    if (st == Status::kOk) {
      params_ = p;
    }
    return st;
  }
  [[nodiscard]] const Params& params() const noexcept { return params_; }

  /// Plan from `start_ned` to the field's goal into `path` (cleared first).
  /// On kOk the path starts at the start and ends exactly at the goal, every waypoint and
  /// segment outside every obstacle. On any other status the path holds the waypoints up to
  /// where planning stopped (for display, not for flying); the start alone when it could
  /// not begin.
  /// @param field potential field with a goal
  /// @param start_ned start, NED [m], outside every obstacle (else kInvalidParameter)
  /// @param path output; its minimum segment length must not exceed `min_segment_m`
  template <std::size_t K, std::size_t N>
  [[nodiscard]] Result plan(const PotentialField<T, K>& field, const Vec3<T>& start_ned,
                            WaypointPath<T, N>& path) const noexcept {
    Result out;
    path.clear();
    out.status = detail::checkStart(field, start_ned, params_);
    if (out.status != Status::kOk) {
      return out;
    }
    detail::PathDecimator<T, K, N> decimator(field, params_, path);
    out.status = decimator.begin(start_ned);
    if (out.status != Status::kOk) {
      return out;
    }
    out = detail::traceStreamline(field, start_ned, params_,
                                  [&decimator](const Vec3<T>& pos, const Vec3<T>& dir) noexcept {
                                    return decimator.visit(pos, dir);
                                  });
    if (out.status == Status::kOk) {
      out.status = decimator.finish(field.goal());
    }
    out.points = path.size();
    return out;
  }

  /// Sample the streamline from `start_ned` into `samples`: the start, then one point per
  /// step, until a stopping rule or the array is full (kCapacityExceeded).
  /// @param samples output, NED [m]; entries [0, result.points) are written
  template <std::size_t K, std::size_t M>
  [[nodiscard]] Result sampleStreamline(const PotentialField<T, K>& field, const Vec3<T>& start_ned,
                                        std::array<Vec3<T>, M>& samples) const noexcept {
    static_assert(M >= 1, "auvlos: room for at least the start");
    Result out;
    out.status = detail::checkStart(field, start_ned, params_);
    if (out.status != Status::kOk) {
      return out;
    }
    samples[0] = start_ned;
    std::size_t count = 1;
    out = detail::traceStreamline(field, start_ned, params_,
                                  [&samples, &count](const Vec3<T>& pos, const Vec3<T>&) noexcept {
                                    if (count >= M) {
                                      return Status::kCapacityExceeded;
                                    }
                                    samples[count] = pos;
                                    ++count;
                                    return Status::kOk;
                                  });
    out.points = count;
    return out;
  }

 private:
  Params params_{};  ///< valid parameters
};

/// One-call form of `FieldPlanner::plan` with the parameters given.
/// @return the plan result; kInvalidParameter / kNonFiniteInput for bad parameters (path cleared)
template <class T, std::size_t K, std::size_t N>
[[nodiscard]] FieldPlanResult<T> planPath(const PotentialField<T, K>& field, const Vec3<T>& start_ned,
                                          const FieldPlannerParams<T>& params, WaypointPath<T, N>& path) noexcept {
  FieldPlanner<T> planner;
  const Status st = planner.setParams(params);
  if (st != Status::kOk) {
    path.clear();
    FieldPlanResult<T> out;
    out.status = st;
    return out;
  }
  return planner.plan(field, start_ned, path);
}

}  // namespace auvlos
