// Reads waypoint 3 of a path that holds 2: WaypointPath::position asserts i < size().
// With checked assertions (AUVLOS_ASSERT_ABORT) the program aborts before the read; exit
// code 0 would mean the assertion was compiled out or did not fire.
#include <cstdio>

#include "auvlos/path/waypoint_path.hpp"

int main() {
  auvlos::WaypointPath<double, 4> path;
  if (path.add(auvlos::Vec3<double>(0.0, 0.0, 5.0)) != auvlos::Status::kOk ||
      path.add(auvlos::Vec3<double>(100.0, 0.0, 5.0)) != auvlos::Status::kOk) {
    std::puts("set-up failed");
    return 2;
  }
  const auvlos::Vec3<double> p = path.position(3);
  std::printf("read past the end: %g\n", p.x());
  return 0;
}
