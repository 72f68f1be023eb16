/// @file
/// The torpedo AUV plant model: a REMUS 100-like prolate hull and propeller with four
/// independently driven fins placed by their mount angle about the body x axis.
///
/// References:
///  [1] T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed.,
///      Wiley 2021, §8.4.2 (the REMUS 100 hull and propeller this vehicle reuses).
///  [2] T. I. Fossen, B. Meyers, Python Vehicle Simulator, vehicle `torpedo` with the `fin`
///      and `thruster` actuators (the published model this file reproduces: four fins of
///      lift f = ½ ρ A CL δ U², no fin drag, propeller lag T_n = 0.1 s).
///  [3] B. Allen, W. S. Vorus, T. Prestero, "Propulsion system performance enhancements on
///      REMUS AUVs", OCEANS 2000 (propeller thrust and torque coefficients).
///
/// Conventions as remus100.hpp (NED, body x forward / y starboard / z down, ZYX Euler,
/// θ > 0 nose up). Fin k sits at R_k = [x_k, c cos φ_k, c sin φ_k], φ_k measured about x
/// from +y toward +z; δ_k > 0 gives the fin force f_k [0, sin φ_k, −cos φ_k] and the roll
/// moment −c f_k. Default fins: 1 at 270° (top rudder) and 2 at 90° (bottom rudder),
/// δ > 0 on fin 1 turns to starboard; 3 at 180° (port stern plane, y < 0) and 4 at 0°
/// (starboard stern plane), δ > 0 on fin 3 pitches the nose up. The published code names
/// fins 3 and 4 "starboard" and "port", the opposite of where they sit: here they are known
/// by their index and mount angle only.
///
/// Decisions on the published model's quirks (each reproduced unless said otherwise):
///  - the hull, damping, cross-flow, restoring and propeller terms are the REMUS 100 model's
///    (this file evaluates them through remus100.hpp's derivative with its fins at zero;
///    the published torpedo differs from REMUS only in its fins and T_n);
///  - the propeller state n is never clipped; only the thrust sees n clipped to ±n_max;
///  - T_n = 0.1 s by default (the published torpedo's value; REMUS uses 1.0 s);
///  - the fin's in-plane speed is u_r² + (v_r sin φ)² + (w_r cos φ)², the published sum of
///    squares; FinSpeed::kProjected offers the corrected u_r² + (v_r sin φ − w_r cos φ)²
///    (they agree for mount angles at multiples of 90°, not for an X-tail);
///  - the fin states are used as they are; in continuous time a fin is held within its
///    limit by lagging towards its command clipped to ±δ_max (the published Euler step
///    clips the state after the step instead: the same where the command is within limits);
///  - the propeller's advance speed uses U relative to earth, as published;
///  - the published code repeats ρ = 1026 as a literal in the hull lift/drag and cross-flow
///    terms; this model uses the vehicle's ρ throughout (identical at the published ρ).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include <Eigen/Core>

#include "auvlos/sim/plant/current.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/plant/remus100.hpp"
#include "auvlos/types.hpp"

namespace auvlos::sim {

/// Number of fins of the torpedo model.
inline constexpr int kTorpedoFins = 4;

/// One fin: lift slope, area, where it sits and how it moves.
struct TorpedoFin {
  double mount_angle_rad{0.0};          ///< φ_k about body x, from +y toward +z [rad]
  double area_m2{0.00665};              ///< fin area A [m²]
  double lift_slope{0.5};               ///< CL [1/rad]
  double radius_m{0.1};                 ///< c: distance of the centre of pressure from the x axis [m]
  double x_from_tail_m{0.0};            ///< centre of pressure forward of the tail: x_k = −L/2 + this [m]
  double time_constant_s{0.1};          ///< first-order lag T_δ [s]
  double limit_rad{0.2617993877991494}; ///< |δ| limit δ_max (15°) [rad]
};

/// The fin's in-plane flow speed (see the file comment).
enum class FinSpeed : std::uint8_t {
  kSumOfSquares,  ///< u_r² + (v_r sin φ)² + (w_r cos φ)²: the published model
  kProjected,     ///< u_r² + (v_r sin φ − w_r cos φ)²: the flow in the fin's plane (corrected)
};

/// The published torpedo's hull: the REMUS 100 constants with T_n = 0.1 s. Its fin fields
/// (fin_area_m2, *_lift_slope, rudder/stern-plane limits, fin_time_constant_s) are unused.
Remus100Params torpedoDefaultHull() noexcept;

/// The published fins: 1 at 270° and 2 at 90° (CL 0.5), 3 at 180° and 4 at 0° (CL 0.7).
std::array<TorpedoFin, kTorpedoFins> torpedoDefaultFins() noexcept;

/// Parameters of a torpedo-shaped vehicle; the defaults are the published torpedo ([2]).
struct TorpedoParams {
  Remus100Params hull{torpedoDefaultHull()};  ///< hull, mass, damping, propeller (fin fields unused)
  std::array<TorpedoFin, kTorpedoFins> fins{torpedoDefaultFins()};  ///< the four fins
  double propeller_roll_torque_factor{0.1};   ///< roll moment = factor · propeller torque [-]
  FinSpeed fin_speed{FinSpeed::kSumOfSquares}; ///< fin in-plane speed (published by default)
};

/// The model with every constant precomputed from TorpedoParams (see makeTorpedo()).
struct TorpedoModel {
  TorpedoParams params{};   ///< the validated parameters
  Remus100Model hull{};     ///< the derived hull (mass, M, M⁻¹, damping, hull lift/drag)
  /// Generalised force per unit fin lift, [0, sin φ, −cos φ, −c, x cos φ, x sin φ] per fin.
  std::array<Vec6<double>, kTorpedoFins> fin_force_per_lift{};
  /// M⁻¹ times fin_force_per_lift: the body acceleration per unit fin lift.
  std::array<Vec6<double>, kTorpedoFins> fin_accel_per_lift{};
  std::array<double, kTorpedoFins> fin_lift_gain{};  ///< ½ ρ A CL per fin [kg/m / rad]
  std::array<double, kTorpedoFins> fin_sin{};        ///< sin φ_k
  std::array<double, kTorpedoFins> fin_cos{};        ///< cos φ_k
  std::array<double, kTorpedoFins> fin_x_m{};        ///< body x of each fin (from the centre, < 0 aft) [m]
};

/// Derive the model: the hull through makeRemus100(), the fins' force directions. Pure.
/// @throws std::invalid_argument naming the field for a non-finite or out-of-range value.
TorpedoModel makeTorpedo(const TorpedoParams& params = TorpedoParams{});

/// Torpedo plant state: pose, body velocity and the five actuator states.
struct TorpedoState {
  Vec6<double> eta{Vec6<double>::Zero()};  ///< η [m, rad] as PlantState
  Vec6<double> nu{Vec6<double>::Zero()};   ///< ν [m/s, rad/s], body, relative to earth
  std::array<double, kTorpedoFins> fin_rad{};  ///< fin states δ_1 … δ_4 [rad]
  double rpm{0.0};                         ///< propeller state n [rpm]
};

/// Time derivative of a TorpedoState (same layout; δ̇ [rad/s], ṅ [rpm/s]).
using TorpedoStateRate = TorpedoState;

/// Torpedo actuator commands (held over a step; they act only through the lags).
struct TorpedoCommand {
  std::array<double, kTorpedoFins> fin_rad{};  ///< δ_c,1 … δ_c,4 [rad]
  double rpm{0.0};                             ///< n_c [rpm]
};

/// The state as one 17-vector [η, ν, δ_1…δ_4, n].
using TorpedoVector = Eigen::Matrix<double, 17, 1>;
TorpedoVector toVector(const TorpedoState& state) noexcept;
TorpedoState torpedoFromVector(const TorpedoVector& x) noexcept;

/// One evaluation of the torpedo's equations of motion ([2], eq. 10 of its model):
/// ν̇ = a_c + M⁻¹(τ_p + Σ τ_k + τ_ld + τ_cf − (C + D) ν_r − g(η)), η̇ = J(η) ν,
/// δ̇_k = (clip(δ_c,k) − δ_k)/T_δ,k, ṅ = (n_c − n)/T_n. No allocation.
/// Precondition: |θ| < 90°.
TorpedoStateRate stateDerivative(const TorpedoModel& model, const TorpedoState& state,
                                 const TorpedoCommand& command, const Current& current) noexcept;
/// The same with the trigonometry of state.eta's angles given (see remus100.hpp).
TorpedoStateRate stateDerivative(const TorpedoModel& model, const TorpedoState& state,
                                 const TorpedoCommand& command, const Current& current,
                                 const AttitudeTrig& trig) noexcept;

/// Control allocation: the generalised command (rudder δ_r, stern plane δ_s in REMUS signs,
/// rpm) on the fins, δ_k = −sin φ_k δ_r + cos φ_k δ_s, each clipped to its limit (rpm as is).
/// On the published fins this is (δ_r, −δ_r, −δ_s, δ_s): the roll moments cancel and Y, Z,
/// M, N equal REMUS's. On any layout symmetric about x (a cross or an X tail) it gives a yaw
/// moment from δ_r only and a pitch moment from δ_s only, with no net roll.
TorpedoCommand allocate(const TorpedoModel& model, const ActuatorCommand& generalised) noexcept;

/// The torpedo as a BasicPlant vehicle (see plant.hpp).
struct TorpedoVehicle {
  using Model = TorpedoModel;
  using State = TorpedoState;
  using Command = TorpedoCommand;
  using Vector = TorpedoVector;
  static Vector toVector(const State& s) noexcept { return sim::toVector(s); }
  static State fromVector(const Vector& x) noexcept { return torpedoFromVector(x); }
  static State derivative(const Model& m, const State& s, const Command& c, const Current& cur,
                          const AttitudeTrig& trig) noexcept {
    return stateDerivative(m, s, c, cur, trig);
  }
  static bool finite(const Command& c) noexcept {
    bool ok = std::isfinite(c.rpm);
    for (const double d : c.fin_rad) {
      ok = ok && std::isfinite(d);
    }
    return ok;
  }
};

/// The torpedo plant.
using TorpedoPlant = BasicPlant<TorpedoVehicle>;
extern template class BasicPlant<TorpedoVehicle>;

}  // namespace auvlos::sim
