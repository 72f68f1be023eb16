// Stand-in board for the firmware example: a vehicle that sits near the first waypoint and
// actuators that go nowhere. Under QEMU it ends the run after kStubTicks control ticks
// (semihosting exit, status 0), so CI sees the interrupt-driven loop run. A vehicle port
// replaces this file with its drivers.
#include "common/startup.h"
#include "example/board.hpp"

namespace board {
namespace {
constexpr std::uint32_t kStubTicks = 50;  // 5 s of control at 10 Hz
std::uint32_t g_stub_ticks = 0;           // navigation samples served
}  // namespace

bool readNavigation(auvlos::NavState<Scalar>& nav) noexcept {
  if (++g_stub_ticks > kStubTicks) {
    auvlos_fw_semihost_exit(1);
  }
  nav = auvlos::NavState<Scalar>{};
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
