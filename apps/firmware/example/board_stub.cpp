// Stand-in board for the firmware example: a vehicle that sits at the first waypoint and
// actuators that go nowhere. A vehicle port replaces this file with its drivers.
#include "example/board.hpp"

namespace board {

bool readNavigation(auvlos::firmware::NavSample<Scalar>& nav) noexcept {
  nav = auvlos::firmware::NavSample<Scalar>{};
  nav.pos_ned = auvlos::Vec3<Scalar>(Scalar(0), Scalar(1), Scalar(5));
  nav.surge_mps = Scalar(1.2);
  return true;
}

void writeActuators(Scalar rudder_rad, Scalar stern_plane_rad, Scalar propeller_rpm) noexcept {
  __asm__ volatile("" : : "r"(&rudder_rad), "r"(&stern_plane_rad), "r"(&propeller_rpm) : "memory");
}

void reportStatus(auvlos::Status status, std::uint32_t overruns) noexcept {
  __asm__ volatile("" : : "r"(&status), "r"(&overruns) : "memory");
}

}  // namespace board
