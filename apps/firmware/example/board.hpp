/// @file
/// The board interface of the firmware example: what a vehicle port implements. The example
/// ships stand-ins (board_stub.cpp) so that the image links and runs under QEMU.
#pragma once

#include <cstdint>

#include "common/gnc_config.hpp"

namespace board {

using Scalar = AUVLOS_FW_SCALAR;  // float on Cortex-M4F, double on Cortex-M7

/// Control rate of the loop [Hz].
inline constexpr std::uint32_t kControlRateHz = 10;
/// Core clock that SysTick counts (CLKSOURCE = 1) [Hz]; 25 MHz on the MPS2 boards.
inline constexpr std::uint32_t kCoreClockHz = 25000000;

/// Latest navigation solution. @return false when none is available this tick
bool readNavigation(auvlos::NavState<Scalar>& nav) noexcept;
/// Drive rudder, stern plane and propeller.
void writeActuators(Scalar rudder_rad, Scalar stern_plane_rad, Scalar propeller_rpm) noexcept;
/// Report a guidance status other than ok (telemetry, mission manager).
void reportStatus(auvlos::Status status, std::uint32_t overruns) noexcept;

}  // namespace board
