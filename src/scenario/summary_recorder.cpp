/// @file
/// The summary of one run, gathered tick by tick (run_parts.hpp): what a marine engineer reads
/// in summary.json -- waypoints reached or passed and the worst miss, capture and the track
/// errors after it, navigation health and saturation counts, distance flown, final error.
#include <algorithm>
#include <cmath>
#include <limits>

#include "run_parts.hpp"

namespace auvlos::sim::run_detail {

namespace {

/// The navigation-health counts of the summary.
void countNav(Summary& sum, const NavCheck<double>& nav, bool fault_active) {
  sum.nav_fault_ticks += fault_active ? 1 : 0;
  sum.nav_non_finite_ticks += nav.health == NavHealth::kNonFinite ? 1 : 0;
  sum.nav_stale_ticks += nav.health == NavHealth::kStale ? 1 : 0;
  sum.nav_jump_ticks += nav.health == NavHealth::kJump ? 1 : 0;
  sum.nav_jumps_accepted += nav.health == NavHealth::kJumpAccepted ? 1 : 0;
  sum.nav_dead_reckoned_ticks += nav.action == NavAction::kDeadReckon ? 1 : 0;
  sum.nav_held_ticks += nav.action == NavAction::kHold ? 1 : 0;
}

/// Add the control period to the saturation times of the actuators whose command, held over
/// it, is at its limit.
void countSaturation(Summary& sum, const auvlos::ActuatorCommand<double>& c, double dt_s) {
  sum.rudder_saturated_s += c.rudder_saturated ? dt_s : 0.0;
  sum.stern_plane_saturated_s += c.stern_plane_saturated ? dt_s : 0.0;
  sum.propeller_saturated_s += c.rpm_saturated ? dt_s : 0.0;
}

}  // namespace

SummaryRecorder::SummaryRecorder(const Scenario& s, const Path& path, Summary& sum)
    : scenario_(s),
      path_(path),
      sum_(sum),
      ledger_(path, s.mission.guidance.switch_radius_m),
      waypoint_run_(s.path_source != PathSource::kPathField) {
  sum.scenario = s.name;
  sum.vehicle = toString(s.vehicle.model);
  sum.waypoints_total = path.size() > 0 ? static_cast<int>(path.size()) - 1 : 0;
}

void SummaryRecorder::endUnflown(MissionStatus status) {
  sum_.status = toString(status);  // the plan failed: nothing to fly
  sum_.exit_code = exitCode(status);
  sum_.final_position_error_m = (scenario_.initial.pos_ned_m - scenario_.planner.goal_ned_m).norm();
}

void SummaryRecorder::tick(double t_s, const Vec3<double>& pos, const MissionOutput<double>& out, bool fault_active) {
  const NavCheck<double>& nav = out.navigation;
  countNav(sum_, nav, fault_active);
  const int segment = static_cast<int>(out.guidance.segment);
  const bool finished = out.guidance.finished;
  const bool switched = segment != last_segment_;
  if (waypoint_run_) {
    ledger_.tick(t_s, pos, last_segment_, segment, finished);
  }
  last_segment_ = segment;
  const double y_e = out.guidance.cross_track_m;
  const double z_e = out.guidance.vertical_track_m;
  // Capture is re-armed on every leg: a corner's transient (the new leg's cross-track at the
  // switch) is the path's geometry, not a tracking error; from the leg's capture on, every
  // tick counts, overshoots included.
  // Re-armed too when a jumped navigation track is taken over: the guidance re-captures.
  leg_captured_ = leg_captured_ && !switched && nav.health != NavHealth::kJumpAccepted;
  if (!leg_captured_ && std::fabs(y_e) < scenario_.capture_m && std::fabs(z_e) < scenario_.capture_m) {
    leg_captured_ = true;
    if (!sum_.captured) {
      sum_.captured = true;
      sum_.capture_time_s = t_s;
    }
  }
  if (leg_captured_ && !finished) {
    cross_.add(y_e);
    vertical_.add(z_e);
  }
}

void SummaryRecorder::step(const auvlos::ActuatorCommand<double>& command, double dt_s) {
  countSaturation(sum_, command, dt_s);
}

double SummaryRecorder::finalErrorToPathEnd(const Vec3<double>& pos) const {
  return (pos - path_.position(path_.size() - 1)).norm();
}

void SummaryRecorder::endAtTick(double t_s, const Vec3<double>& pos, const MissionOutput<double>& out) {
  const bool finished = out.guidance.finished;
  sum_.sim_time_s = t_s;
  if (waypoint_run_) {
    ledger_.fill(sum_);
  } else {
    sum_.waypoints_reached = finished ? 1 : 0;
  }
  if (scenario_.path_source == PathSource::kPathField) {
    sum_.final_position_error_m = std::hypot(out.guidance.cross_track_m, out.guidance.vertical_track_m);
  } else {
    sum_.final_position_error_m = finalErrorToPathEnd(pos);
  }
}

void SummaryRecorder::endInStep(double sim_time_s, const Vec3<double>& pos, const MissionOutput<double>& out) {
  sum_.sim_time_s = sim_time_s;
  if (waypoint_run_) {
    ledger_.fill(sum_);
  }
  sum_.final_position_error_m = path_.size() > 0 ? finalErrorToPathEnd(pos)
                                                 : std::hypot(out.guidance.cross_track_m, out.guidance.vertical_track_m);
}

void SummaryRecorder::finish(MissionStatus status, std::chrono::steady_clock::time_point wall_start) {
  sum_.status = toString(status);
  sum_.reached = status == MissionStatus::kCompleted;
  sum_.exit_code = exitCode(status);
  sum_.path_length_m = flown_m_;
  sum_.cross_track_rms_m = cross_.rms();
  sum_.cross_track_max_m = cross_.max();
  sum_.vertical_track_rms_m = vertical_.rms();
  sum_.vertical_track_max_m = vertical_.max();
  sum_.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  sum_.real_time_factor = sum_.wall_time_s > 0.0 ? sum_.sim_time_s / sum_.wall_time_s : 0.0;
}

}  // namespace auvlos::sim::run_detail
