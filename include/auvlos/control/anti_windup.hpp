/// @file
/// Conditional-integration anti-windup shared by every controller in auvlos.
#pragma once

#include "auvlos/math/saturation.hpp"

namespace auvlos {

/// One forward-Euler step of an error integral with conditional-integration anti-windup
/// (Åström & Hägglund 2006, §3.5): the integral is frozen while the command is saturated
/// and the step would drive it further into saturation, and it is kept within ±limit.
/// @param integral current integral [error unit · s]
/// @param error error to integrate [error unit]
/// @param dt_s step, > 0 [s]
/// @param unsaturated_command command before saturation [command unit]
/// @param command_limit symmetric actuator limit, > 0 [command unit]
/// @param command_per_integral ∂command/∂integral (its sign is what matters) [command unit / (error unit · s)]
/// @param integral_limit bound on |integral|, >= 0 [error unit · s]
/// @return the next integral; Invariant: |result| <= integral_limit
template <class T>
constexpr T integrateWithAntiWindup(T integral, T error, T dt_s, T unsaturated_command, T command_limit,
                                    T command_per_integral, T integral_limit) noexcept {
  const T step = error * dt_s;
  const T push = command_per_integral * step;  // change of the command this step would cause
  const bool deeper = (unsaturated_command > command_limit && push > T(0)) ||
                      (unsaturated_command < -command_limit && push < T(0));
  return saturate(deeper ? integral : integral + step, integral_limit);
}

}  // namespace auvlos
