// auvlos firmware example: the integration pattern of a fixed-rate guidance-and-control loop.
//
//  - SysTick interrupts at kControlRateHz and only raises a flag; the loop runs in thread
//    mode, so a slow tick can never nest and an overrun is counted, not hidden.
//  - Each tick: read navigation, one Mission::update of the core (waypoint switching,
//    LOS, sliding-mode heading and pitch control, speed control), write the saturated
//    actuator commands. The tick is the core's; this file is only the loop around it.
//  - Between ticks the core sleeps (WFI).
//  - On a fault the actuators go neutral and the board resets.
// No stdio, no heap, no exceptions: the image's symbol check proves it in CI.
#include <cstdint>

#include "common/gnc_table.hpp"
#include "common/startup.h"
#include "example/board.hpp"

namespace {

constexpr std::uintptr_t kSysTickCsr = 0xE000E010u;  // control and status
constexpr std::uintptr_t kSysTickRvr = 0xE000E014u;  // reload value
constexpr std::uintptr_t kSysTickCvr = 0xE000E018u;  // current value
constexpr std::uintptr_t kAircr = 0xE000ED0Cu;       // application interrupt and reset control

volatile std::uint32_t& reg(std::uintptr_t address) noexcept {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

volatile bool g_tick_due = false;       // set by SysTick, cleared by the loop
volatile std::uint32_t g_overruns = 0;  // ticks raised while the previous one was pending
auvlos::firmware::GncMission<board::Scalar> g_loop;    // static storage, not on the stack
auvlos::firmware::MissionPath<board::Scalar> g_mission;  // waypoints of the mission

void startControlClock() noexcept {
  reg(kSysTickRvr) = board::kCoreClockHz / board::kControlRateHz - 1u;
  reg(kSysTickCvr) = 0u;
  reg(kSysTickCsr) = 0x7u;  // CLKSOURCE = core clock, TICKINT, ENABLE
}

}  // namespace

extern "C" void SysTick_Handler(void) {
  if (g_tick_due) {
    g_overruns = g_overruns + 1u;
  }
  g_tick_due = true;
}

extern "C" void auvlos_fw_fault(void) {
  board::writeActuators(board::Scalar(0), board::Scalar(0), board::Scalar(0));
  reg(kAircr) = 0x05FA0004u;  // VECTKEY | SYSRESETREQ
  for (;;) {
  }
}

int main() {
  using namespace auvlos::firmware;
  using board::Scalar;

  if (makeDemoMission(g_mission) != auvlos::Status::kOk ||
      g_loop.setParams(firmwareParams<Scalar>()) != auvlos::Status::kOk ||
      g_loop.setPath(g_mission) != auvlos::Status::kOk) {
    auvlos_fw_fault();
  }

  startControlClock();
  auvlos::NavState<Scalar> nav;
  for (;;) {
    while (!g_tick_due) {
      __asm__ volatile("wfi");
    }
    g_tick_due = false;
    if (!board::readNavigation(nav)) {
      board::reportStatus(auvlos::Status::kNonFiniteInput, g_overruns);
      continue;  // keep the last command on the actuators
    }
    const auvlos::MissionOutput<Scalar> out = g_loop.update(nav, kControlPeriodS<Scalar>);
    board::writeActuators(out.command.rudder_rad, out.command.stern_plane_rad, out.command.rpm);
    if (out.status != auvlos::Status::kOk) {
      board::reportStatus(out.status, g_overruns);
    }
  }
}
