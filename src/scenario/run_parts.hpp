/// @file
/// What the parts of `runScenario` share (private to src/scenario): the run's set-up
/// (run_setup.cpp: the path, the plant in its initial state, the current, the core's Mission)
/// and the recorder of its summary (summary_recorder.cpp: capture, track statistics, the
/// waypoint ledger, navigation and saturation counts, the final figures); the loop itself is
/// run.cpp.
#pragma once

#include <chrono>
#include <memory>
#include <utility>
#include <vector>

#include "auvlos/mission/mission.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/plant/current.hpp"
#include "auvlos/sim/plant/vehicle.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace auvlos::sim::run_detail {

using Path = SimPath;

// --- set-up (run_setup.cpp) -----------------------------------------------------------------

/// The path a waypoint or planner scenario flies (none for a path field), planned once for a
/// planner; `plan` is kCompleted, or the planner's failure.
Path scenarioPath(const Scenario& s, MissionStatus& plan);

/// The plant of the scenario's vehicle in its initial state.
/// @throws std::invalid_argument when the plant refuses the parameters or the initial state
std::unique_ptr<VehiclePlant> initialPlant(const Scenario& s);

/// The current of the run, seeded with sim.seed.
CurrentModel currentOf(const Scenario& s);

/// The core's Mission on `path`, set up as the loader validated it.
/// @throws std::invalid_argument naming the key of a parameter the core refuses
std::unique_ptr<SimMission> missionOf(const Scenario& s, const Path& path);

// --- the summary recorder (summary_recorder.cpp) ---------------------------------------------

/// The per-waypoint records of a waypoint run: the closest 3-D approach to the active target,
/// one record when the guidance moves on from it (switch or finish). Counted once per leg, so
/// several switches in quick succession each leave their own record and none goes unnoticed.
class WaypointLedger {
 public:
  WaypointLedger(const Path& path, double acceptance_radius_m) : path_(path), radius_m_(acceptance_radius_m) {}

  /// One tick: `pos` flown to the target of `segment_before` (the active leg before the tick's
  /// update), then the tick's `segment_after` and `finished`.
  void tick(double t_s, const Vec3<double>& pos, int segment_before, int segment_after, bool finished) {
    if (path_.size() < 2 || done_) {
      return;
    }
    approach(pos, static_cast<std::size_t>(segment_before) + 1);
    if (segment_after != segment_before || finished) {
      record(t_s, static_cast<std::size_t>(segment_before) + 1);
    }
    for (int k = segment_before + 1; k < segment_after; ++k) {  // never: the core switches one leg a tick
      record(t_s, static_cast<std::size_t>(k) + 1);
    }
    done_ = finished;
    if (!finished) {
      approach(pos, static_cast<std::size_t>(segment_after) + 1);
    }
  }

  void fill(Summary& sum) const {
    sum.waypoints = records_;
    sum.waypoints_reached = 0;
    sum.waypoints_passed = 0;
    for (const WaypointRecord& r : records_) {
      sum.waypoints_reached += r.reached ? 1 : 0;
      sum.waypoints_passed += r.reached ? 0 : 1;
      sum.worst_miss_m = std::isnan(sum.worst_miss_m) ? r.closest_m : std::max(sum.worst_miss_m, r.closest_m);
    }
  }

 private:
  void approach(const Vec3<double>& pos, std::size_t target) {
    if (target < path_.size()) {
      closest_m_ = std::min(closest_m_, (pos - path_.position(target)).norm());
    }
  }
  void record(double t_s, std::size_t target) {
    if (target >= path_.size()) {
      return;
    }
    WaypointRecord r;
    r.index = static_cast<int>(target);
    r.time_s = t_s;
    r.closest_m = closest_m_;
    r.reached = closest_m_ <= radius_m_;
    records_.push_back(r);
    closest_m_ = std::numeric_limits<double>::infinity();
  }

  const Path& path_;
  double radius_m_;                 ///< acceptance radius [m]
  double closest_m_{std::numeric_limits<double>::infinity()};  ///< closest approach to the target [m]
  bool done_{false};                ///< the last waypoint is recorded
  std::vector<WaypointRecord> records_;
};

/// Gathers the summary tick by tick: navigation health, the waypoint ledger, capture and the
/// track statistics after it, saturation times, the distance flown, and the final figures.
class SummaryRecorder {
 public:
  /// Names the run in `sum` (scenario, vehicle, waypoints in the path).
  SummaryRecorder(const Scenario& s, const Path& path, Summary& sum);

  /// A plan that failed: nothing flown, the final error is the start's distance to the goal.
  void endUnflown(MissionStatus status);

  /// One tick's output, before the loop decides whether the run ends there: `pos` where the
  /// vehicle is [m, NED], `fault_active` whether a navigation fault is scheduled now.
  void tick(double t_s, const Vec3<double>& pos, const MissionOutput<double>& out, bool fault_active);
  /// The command held over the coming step (its saturation times).
  void step(const auvlos::ActuatorCommand<double>& command, double dt_s);
  /// The distance flown in the step [m].
  void moved(double distance_m) { flown_m_ += distance_m; }

  /// The run ended at the tick at `t_s` (finished, or stopped there).
  void endAtTick(double t_s, const Vec3<double>& pos, const MissionOutput<double>& out);
  /// The run ended in the plant step after a tick: simulated time `sim_time_s`, `pos` where the
  /// tick saw the vehicle.
  void endInStep(double sim_time_s, const Vec3<double>& pos, const MissionOutput<double>& out);
  /// The outcome and the figures over the whole run; the wall time counted from `wall_start`.
  void finish(MissionStatus status, std::chrono::steady_clock::time_point wall_start);

 private:
  double finalErrorToPathEnd(const Vec3<double>& pos) const;

  const Scenario& scenario_;
  const Path& path_;
  Summary& sum_;
  WaypointLedger ledger_;
  bool waypoint_run_;           ///< a waypoint or planner run (not a path field)
  int last_segment_{0};         ///< the active leg of the previous tick
  bool leg_captured_{false};    ///< the active leg has been captured
  TrackStats cross_;            ///< cross-track errors after capture [m]
  TrackStats vertical_;         ///< vertical-track errors after capture [m]
  double flown_m_{0.0};         ///< distance flown [m]
};

}  // namespace auvlos::sim::run_detail
