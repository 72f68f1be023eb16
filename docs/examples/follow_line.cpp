// auvlos from a user's project: a lawnmower leg as a waypoint path, the heading error
// against the first leg, and the vehicle's velocity rotated from body axes into NED.
// Built and run by the test suite (tests/consumers), so this example cannot rot.
#include <cmath>
#include <cstdio>

#include <auvlos/math/angles.hpp>
#include <auvlos/math/rotation.hpp>
#include <auvlos/path/waypoint_path.hpp>

int main() {
  using auvlos::Status;
  using Vec3 = auvlos::Vec3<double>;

  // Waypoints in NED [m]: 100 m north at 5 m depth, then 100 m east while diving to 10 m.
  auvlos::WaypointPath<double, 8> path;
  const bool built = path.add(Vec3(0.0, 0.0, 5.0)) == Status::kOk &&
                     path.add(Vec3(100.0, 0.0, 5.0)) == Status::kOk &&
                     path.add(Vec3(100.0, 100.0, 10.0), 1.3) == Status::kOk;
  // A repeated waypoint is a degenerate segment: rejected, the path stays as it was.
  const bool rejected = path.add(Vec3(100.0, 100.0, 10.0)) == Status::kDegenerateSegment;

  // Heading error against the first leg (course 0 rad = north) for a vehicle heading
  // 350 deg: ssa wraps it to the smallest signed angle, +10 deg (turn to starboard).
  const Vec3 leg = path.position(1) - path.position(0);
  const double course_rad = std::atan2(leg.y(), leg.x());
  const double error_rad = auvlos::ssa(course_rad - auvlos::degToRad(350.0));

  // Surge 1.3 m/s on heading 90 deg (east), level: the NED velocity points east.
  const Vec3 vel_ned = auvlos::rotZyx(0.0, 0.0, auvlos::degToRad(90.0)) * Vec3(1.3, 0.0, 0.0);

  const double expected_length_m = 100.0 + std::sqrt(100.0 * 100.0 + 5.0 * 5.0);
  const bool ok = built && rejected && path.size() == 3 &&
                  std::abs(path.length() - expected_length_m) < 1e-9 &&
                  std::abs(auvlos::radToDeg(error_rad) - 10.0) < 1e-9 &&
                  (vel_ned - Vec3(0.0, 1.3, 0.0)).norm() < 1e-12;

  std::printf("path: %zu waypoints, %.3f m; heading error %.1f deg; velocity NED (%.2f, %.2f, %.2f) m/s\n",
              path.size(), path.length(), auvlos::radToDeg(error_rad), vel_ned.x(), vel_ned.y(),
              vel_ned.z());
  return ok ? 0 : 1;
}
