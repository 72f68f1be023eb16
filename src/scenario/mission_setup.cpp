/// @file
/// The scenario's core Mission: set-up on its path, the planner's parameters, and the core's
/// own validation of a scenario before anything is flown or written.
#include "auvlos/sim/scenario/mission_setup.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace auvlos::sim {

namespace {

std::string refused(const char* stage, Status s) {
  return std::string("rejected by the ") + stage + " (" + toString(s) + ")";
}

std::optional<CoreParamError> refusal(const char* key, const char* stage, Status s) {
  if (s == Status::kOk) {
    return std::nullopt;
  }
  return CoreParamError{key, refused(stage, s)};
}

/// Each controller stage on its own, to name the key a refusal belongs to.
std::optional<CoreParamError> checkControl(const AutopilotParams<double>& a) {
  const bool lqr = a.heading_law == HeadingLaw::kLqr;
  const auto& heading_reference = lqr ? a.heading_lqr.reference : a.heading_smc.reference;
  if (auto e = refusal("control.heading.reference", "heading reference model",
                       AngleReferenceModel<double>().setParams(heading_reference))) {
    return e;
  }
  if (lqr) {
    if (auto e = refusal("control.heading.lqr", "LQR heading controller (with sim.dt_s as its sample time)",
                         LqrHeading<double>().setParams(a.heading_lqr))) {
      return e;
    }
  } else if (auto e = refusal("control.heading.smc", "heading sliding-mode controller",
                              HeadingSmc<double>().setParams(a.heading_smc))) {
    return e;
  }
  if (auto e = refusal("control.pitch.reference", "pitch reference model",
                       AngleReferenceModel<double>().setParams(a.pitch.reference))) {
    return e;
  }
  if (auto e = refusal("control.pitch", "pitch sliding-mode controller", PitchSmc<double>().setParams(a.pitch))) {
    return e;
  }
  if (a.vertical == VerticalControl::kDepth) {
    if (auto e = refusal("control.depth", "depth-hold loop", DepthHold<double>().setParams(a.depth))) {
      return e;
    }
  }
  return refusal("control.speed", "speed controller", SpeedController<double>().setParams(a.speed));
}

}  // namespace

PotentialFieldParams<double> potentialFieldParams(const Scenario& s) { return s.planner.field; }

FieldPlannerParams<double> plannerParams(const Scenario& s) {
  FieldPlannerParams<double> p = s.planner.plan;
  p.min_segment_m = std::min(p.min_segment_m, p.max_spacing_m);  // documented: capped at the spacing
  return p;
}

std::optional<CoreParamError> setUpMission(const Scenario& s, const SimPath& path, SimMission& mission) {
  if (auto e = refusal("control", "mission", mission.setParams(s.mission))) {
    return e;
  }
  if (s.path_source != PathSource::kPathField) {
    return refusal("waypoints", "LOS guidance", mission.setPath(path));
  }
  const PathFieldConfig& f = s.path_field;
  const Vec3<double> origin(f.origin_ned_m.x(), f.origin_ned_m.y(), f.depth_m);
  const Status st = f.shape == FieldShape::kLine
                        ? mission.setLine(origin, f.course_rad, f.length_m)
                        : mission.setOrbit(origin, f.radius_m,
                                           f.clockwise ? OrbitDirection::kClockwise : OrbitDirection::kCounterClockwise,
                                           f.length_m);
  return refusal("path_field", f.shape == FieldShape::kLine ? "line field" : "orbit field", st);
}

std::optional<CoreParamError> checkCoreParams(const Scenario& s) {
  const MissionParams<double>& m = s.mission;
  if (auto e = checkControl(m.control)) {
    return e;
  }
  if (auto e = refusal("navigation.monitor", "navigation-health check", NavMonitor<double>().setParams(m.navigation))) {
    return e;
  }
  if (auto e = refusal("path_field", "line field", LineField<double>().setParams(m.line))) {
    return e;
  }
  if (auto e = refusal("path_field", "orbit field", OrbitField<double>().setParams(m.orbit))) {
    return e;
  }
  SimPath path;
  switch (s.path_source) {
    case PathSource::kWaypoints: {
      if (s.waypoints.size() > kSimMaxWaypoints) {
        return CoreParamError{"waypoints", "at most " + std::to_string(kSimMaxWaypoints) + " waypoints (got " +
                                               std::to_string(s.waypoints.size()) + ")"};
      }
      path = waypointPath(s);
      if (auto e = refusal("guidance", "LOS guidance", SimMission::validate(m, path.shortestSegment()))) {
        return e;
      }
      break;
    }
    case PathSource::kPlanner: {
      if (s.planner.obstacles.size() > kSimMaxObstacles) {
        return CoreParamError{"planner.obstacles", "at most " + std::to_string(kSimMaxObstacles) +
                                                       " obstacles (got " +
                                                       std::to_string(s.planner.obstacles.size()) + ")"};
      }
      PotentialField<double, kSimMaxObstacles> field;
      if (auto e = refusal("planner", "potential field", field.setParams(potentialFieldParams(s)))) {
        return e;
      }
      for (std::size_t i = 0; i < s.planner.obstacles.size(); ++i) {
        const auto& ob = s.planner.obstacles[i];
        if (const Status st = field.addObstacle(ob.center_ned_m, ob.radius_m); st != Status::kOk) {
          return CoreParamError{"planner.obstacles[" + std::to_string(i) + "]", refused("potential field", st)};
        }
      }
      if (auto e = refusal("planner", "field planner", validateFieldPlannerParams(plannerParams(s)))) {
        return e;
      }
      if (auto e = refusal("guidance", "LOS guidance", SimMission::validate(m))) {
        return e;
      }
      return std::nullopt;  // the path is planned at run time
    }
    case PathSource::kPathField:
      if (auto e = refusal("guidance", "mission", SimMission::validate(m))) {
        return e;
      }
      break;
  }
  const auto mission = std::make_unique<SimMission>();  // large: on the heap
  return setUpMission(s, path, *mission);
}

SimPath waypointPath(const Scenario& s) {
  if (s.waypoints.size() > kSimMaxWaypoints) {
    throw std::invalid_argument("waypoints: at most " + std::to_string(kSimMaxWaypoints));
  }
  SimPath path;
  for (const auto& wp : s.waypoints) {
    const Status st = wp.speed_mps > 0.0 ? path.add(wp.pos_ned_m, wp.speed_mps) : path.add(wp.pos_ned_m);
    if (st != Status::kOk) {
      throw std::invalid_argument(std::string("waypoints: ") + toString(st));
    }
  }
  return path;
}

}  // namespace auvlos::sim
