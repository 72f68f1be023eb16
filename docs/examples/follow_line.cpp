// auvlos from a user's project: a three-leg mission flown by the whole guidance-and-control
// tick (Mission = navigation check + 3-D LOS guidance + heading/pitch sliding-mode control +
// speed control).
// The "vehicle" here is only kinematic: it turns onto the commanded heading and pitch at once
// and moves at the commanded speed, which is enough to show the API; the simulator and the
// firmware example fly the same object against real dynamics.
// Built and run by the test suite (tests/consumers), so this example cannot rot.
#include <cmath>
#include <cstdio>

#include <auvlos/mission/mission.hpp>

int main() {
  using auvlos::Status;
  using Vec3 = auvlos::Vec3<double>;

  // Waypoints in NED [m] (x north, y east, z down): the last leg dives to 10 m at 1.0 m/s.
  auvlos::WaypointPath<double, 8> path;
  const bool built = path.add(Vec3(0.0, 0.0, 5.0)) == Status::kOk &&
                     path.add(Vec3(100.0, 0.0, 5.0)) == Status::kOk &&
                     path.add(Vec3(100.0, 100.0, 10.0), 1.0) == Status::kOk;
  // A repeated waypoint is a degenerate segment: rejected, the path stays as it was.
  const bool rejected = path.add(Vec3(100.0, 100.0, 10.0)) == Status::kDegenerateSegment;

  auvlos::MissionParams<double> params;  // defaults: plain LOS, SMC heading and pitch
  params.guidance.lookahead_h_m = 15.0;  // look-ahead distance Delta_h [m]
  auvlos::Mission<double, 8> mission;    // constructed without work; parameters first, then a path
  if (!built || !rejected || mission.setParams(params) != Status::kOk || mission.setPath(path) != Status::kOk) {
    return 1;
  }

  auvlos::NavState<double> nav;
  nav.pos_ned = Vec3(0.0, 10.0, 5.0);  // start 10 m to starboard of the first leg
  nav.surge_mps = 1.3;
  const double dt_s = 0.1;
  auvlos::MissionOutput<double> out = mission.update(nav, dt_s);
  // Starboard of the path: LOS turns to port (heading < 0) and the rudder goes to port.
  const bool turns_to_port = out.guidance.heading_rad < 0.0 && out.command.rudder_rad < 0.0;

  for (int k = 0; k < 5000 && !out.guidance.finished; ++k) {
    nav.heading_rad = out.guidance.heading_rad;
    nav.pitch_rad = out.guidance.pitch_rad;
    nav.surge_mps = out.guidance.speed_mps;
    nav.pos_ned += dt_s * nav.surge_mps *
                   Vec3(std::cos(nav.heading_rad) * std::cos(nav.pitch_rad),
                        std::sin(nav.heading_rad) * std::cos(nav.pitch_rad), -std::sin(nav.pitch_rad));
    out = mission.update(nav, dt_s);
  }
  const double final_error_m = (nav.pos_ned - path.position(2)).norm();
  std::printf("segment %zu, finished %d, final error %.2f m, V_e %.2e m^2, last rpm %.0f\n",
              out.guidance.segment, out.guidance.finished ? 1 : 0, final_error_m, out.guidance.lyapunov,
              out.command.rpm);
  return turns_to_port && out.guidance.finished && final_error_m < 1.0 ? 0 : 1;
}
