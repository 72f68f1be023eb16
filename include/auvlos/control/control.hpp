/// @file
/// All auvlos controllers: heading SMC / LQR, pitch SMC, depth hold, speed, DARE solver.
#pragma once

#include "auvlos/control/anti_windup.hpp"
#include "auvlos/control/dare.hpp"
#include "auvlos/control/depth_hold.hpp"
#include "auvlos/control/heading_smc.hpp"
#include "auvlos/control/lqr_heading.hpp"
#include "auvlos/control/pitch_smc.hpp"
#include "auvlos/control/reference_model.hpp"
#include "auvlos/control/smc_law.hpp"
#include "auvlos/control/speed_controller.hpp"
