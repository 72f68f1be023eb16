/// @file
/// The checks of a loaded scenario that involve several keys: one path source, a slender hull,
/// waypoints above the seabed with segments longer than the acceptance radius, a planner goal
/// away from the start, the log rate and the time limit against the control period.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "schema.hpp"

namespace auvlos::sim::loader {

namespace {

void checkPathSource(Scenario& s, const Context& ctx) {
  std::vector<PathSource> given;
  for (const auto& [name, source] : detail::choices<PathSource>()) {
    if (ctx.seen(name)) {
      if (!given.empty()) {
        ctx.failAt(name, std::string("conflicts with '") + detail::nameOf(given.front()) +
                             "' (give only one of waypoints, planner, path_field)");
      }
      given.push_back(source);
    }
  }
  if (given.empty()) {
    ctx.fail("waypoints", 1, "missing required value (give one of waypoints, planner, path_field)");
  }
  s.path_source = given.front();
}

void checkWaypoints(const Scenario& s, const Context& ctx) {
  const auto& w = s.waypoints;
  if (w.size() < 2) {
    ctx.failAt("waypoints", "needs at least 2 waypoints (got " + std::to_string(w.size()) + ")");
  }
  const double seabed = s.environment.seabed_depth_m;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double z = w[i].pos_ned_m.z();
    const std::string key = "waypoints[" + std::to_string(i) + "]";
    if (z < 0.0) {
      ctx.failAt(key, "z = " + formatNumber(z) + " m is above the sea surface (z is depth, NED): waypoints need z >= 0");
    }
    if (seabed > 0.0 && z >= seabed) {
      ctx.failAt(key, "z = " + formatNumber(z) + " m is at or below the seabed (environment.seabed_depth_m = " +
                          formatNumber(seabed) + ")");
    }
  }
  double shortest = std::numeric_limits<double>::infinity();
  std::size_t shortest_at = 1;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double len = (w[i].pos_ned_m - w[i - 1].pos_ned_m).norm();
    if (len < kScenarioMinSegment_m) {
      ctx.failAt("waypoints[" + std::to_string(i) + "]",
                 "degenerate segment: " + formatNumber(len) + " m from waypoints[" + std::to_string(i - 1) +
                     "] (segments must be at least " + formatNumber(kScenarioMinSegment_m) + " m)");
    }
    if (len < shortest) {
      shortest = len;
      shortest_at = i;
    }
  }
  const auto& g = s.mission.guidance;
  const bool radius_rule =
      g.switch_rule == SwitchRule::kAlongTrackDistance || g.switch_rule == SwitchRule::kAcceptanceSphere;
  if (radius_rule && !(g.switch_radius_m < shortest)) {
    const std::string key = "guidance.acceptance_radius_m";
    const std::string what = "must be shorter than every segment (got " + formatNumber(g.switch_radius_m) +
                             ", segment to waypoints[" + std::to_string(shortest_at) + "] is " +
                             formatNumber(shortest) + " m)";
    if (ctx.seen(key)) {
      ctx.failAt(key, what);
    }
    ctx.fail(key, ctx.lineOf("waypoints[" + std::to_string(shortest_at) + "]"), what);
  }
}

void checkVehicle(const Scenario& s, const Context& ctx) {
  const Remus100Params& p = s.vehicle.params;
  if (!(4.0 * p.diameter_m <= p.length_m)) {
    ctx.failAt(ctx.seen("vehicle.diameter_m") ? "vehicle.diameter_m" : "vehicle.length_m",
               "the hull must be slender, diameter_m <= length_m / 4 (got d = " + formatNumber(p.diameter_m) +
                   " m, L = " + formatNumber(p.length_m) + " m)");
  }
  const TorpedoFin& fin = s.vehicle.torpedo.fins[0];
  if (!(fin.x_from_tail_m < p.length_m)) {
    ctx.failAt("vehicle.torpedo.fin_x_from_tail_m", "must be less than vehicle.length_m = " + formatNumber(p.length_m) +
                                                        " (got " + formatNumber(fin.x_from_tail_m) + ")");
  }
}

}  // namespace

void checkCrossKeys(Scenario& s, const Context& ctx) {
  checkPathSource(s, ctx);
  checkVehicle(s, ctx);
  if (!ctx.seen("guidance.vertical_law")) {
    s.mission.guidance.vertical.law = s.mission.guidance.horizontal.law;  // guidance.law: both axes
  }
  if (s.path_source == PathSource::kWaypoints) {
    checkWaypoints(s, ctx);
  }
  if (s.path_source == PathSource::kPlanner) {
    const Vec3<double> start = s.planner.has_start ? s.planner.start_ned_m : s.initial.pos_ned_m;
    if ((s.planner.goal_ned_m - start).norm() <= s.planner.plan.goal_tolerance_m) {
      ctx.failAt("planner.goal_ned_m", "must be farther than planner.goal_tolerance_m from the start (got " +
                                           formatVec(s.planner.goal_ned_m) + ")");
    }
  }
  if (s.sim.log_rate_hz * s.sim.dt_s > 1.0 + 1e-9) {
    ctx.failAt("sim.log_rate_hz", "must be <= 1/sim.dt_s = " + formatNumber(1.0 / s.sim.dt_s) + " (got " +
                                      formatNumber(s.sim.log_rate_hz) + ")");
  }
  if (s.sim.t_max_s < s.sim.dt_s) {
    ctx.failAt("sim.t_max_s", "must be >= sim.dt_s (got " + formatNumber(s.sim.t_max_s) + ")");
  }
}

}  // namespace auvlos::sim::loader
