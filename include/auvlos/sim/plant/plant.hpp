/// @file
/// The plant stepper, generic over its vehicle model: classical RK4 at a fixed step (commands
/// and current held over the step; written out in the operation order of Boost.Odeint's
/// `runge_kutta4`), or Boost.Odeint's adaptive `runge_kutta_dopri5` for accuracy checks. `Plant` is the REMUS 100's; torpedo.hpp has `TorpedoPlant`.
/// A step that would leave a non-finite state or reach the Euler-angle singularity is
/// refused with a status and the plant keeps its previous valid state.
///
/// References: K. Ahnert, M. Mulansky, "Odeint – solving ordinary differential equations
/// in C++", AIP Conf. Proc. 1389 (2011); model references in remus100.hpp.
#pragma once

#include <cmath>
#include <cstdint>

#include "auvlos/sim/plant/current.hpp"
#include "auvlos/sim/plant/remus100.hpp"

namespace auvlos::sim {

/// Outcome of a plant call.
enum class PlantStatus : std::uint8_t {
  kOk = 0,            ///< the state advanced
  kNonFiniteInput,    ///< a command, the current or dt was NaN/inf; state unchanged
  kNonFiniteState,    ///< the step produced a non-finite state; state unchanged
  kPitchSingular,     ///< |θ| reached kPitchSingularLimitRad; state unchanged
  kInvalidParameter,  ///< dt <= 0, or a state/option out of range; nothing changed
  kIntegratorFailed,  ///< the adaptive integrator gave up (step size underflow); state unchanged
};

/// Short, stable name of a plant status (for logs and messages).
constexpr const char* toString(PlantStatus s) noexcept {
  switch (s) {
    case PlantStatus::kOk: return "ok";
    case PlantStatus::kNonFiniteInput: return "non_finite_input";
    case PlantStatus::kNonFiniteState: return "non_finite_state";
    case PlantStatus::kPitchSingular: return "pitch_singular";
    case PlantStatus::kInvalidParameter: return "invalid_parameter";
    case PlantStatus::kIntegratorFailed: return "integrator_failed";
  }
  return "unknown";
}

/// Pitch beyond which the plant stops: T(Θ) has 1/cos θ terms, singular at ±90° [rad] (85°).
inline constexpr double kPitchSingularLimitRad = 85.0 * 3.141592653589793238462643383279502884 / 180.0;

/// Integration method.
enum class Integrator : std::uint8_t {
  kRk4,     ///< classical Runge–Kutta, one fixed step of dt per call
  kDopri5,  ///< Dormand–Prince 5(4), adaptive sub-steps within dt
};

/// Integrator choice and the dopri5 tolerances (ignored by kRk4).
struct IntegratorOptions {
  Integrator method{Integrator::kRk4};  ///< integration method
  double abs_tolerance{1e-10};          ///< dopri5 absolute error tolerance [state units], > 0
  double rel_tolerance{1e-10};          ///< dopri5 relative error tolerance [-], > 0
};

/// A vehicle model for BasicPlant (a traits type). It names
///  - `Model`: the precomputed constants; `State`: η, ν and the actuator states (members
///    `eta` and `nu`); `Command`: the actuator commands; `Vector`: a fixed-size Eigen
///    column vector with η in 0..5, ν in 6..11 and the actuator states after them;
///  - `static Vector toVector(const State&)`, `static State fromVector(const Vector&)`;
///  - `static State derivative(const Model&, const State&, const Command&, const Current&,
///    const AttitudeTrig&)` (noexcept, allocation-free: the state derivative in the State
///    layout, given the trigonometry of the state's Euler angles η(3..5));
///  - `static bool finite(const Command&)`.
/// The actuator description and the control allocation a run needs are in vehicle.hpp.
struct Remus100Vehicle {
  using Model = Remus100Model;
  using State = PlantState;
  using Command = ActuatorCommand;
  using Vector = PlantVector;
  static Vector toVector(const State& s) noexcept { return sim::toVector(s); }
  static State fromVector(const Vector& x) noexcept { return sim::fromVector(x); }
  static State derivative(const Model& m, const State& s, const Command& c, const Current& cur,
                          const AttitudeTrig& trig) noexcept {
    return stateDerivative(m, s, c, cur, trig);
  }
  static bool finite(const Command& c) noexcept {
    return std::isfinite(c.rudder_rad) && std::isfinite(c.stern_plane_rad) && std::isfinite(c.rpm);
  }
};

/// Stepper around a vehicle's derivative. Allocation-free after construction.
/// Invariant: state() is finite and |θ| < kPitchSingularLimitRad.
/// Defined in src/plant/basic_plant.ipp and instantiated once per vehicle (next to its model).
template <class Vehicle>
class BasicPlant {
 public:
  using VehicleType = Vehicle;
  using Model = typename Vehicle::Model;
  using State = typename Vehicle::State;
  using Command = typename Vehicle::Command;

  /// @throws std::invalid_argument when the tolerances are not finite and positive.
  explicit BasicPlant(const Model& model, const IntegratorOptions& options = IntegratorOptions{});

  /// Replace the state (time is kept). Refused (state unchanged) with kNonFiniteInput for a
  /// non-finite state and kPitchSingular for |θ| >= kPitchSingularLimitRad.
  [[nodiscard]] PlantStatus setState(const State& state) noexcept;

  /// Advance by dt_s [s] (> 0) with the command and current held over the step.
  /// On anything but kOk, state() and time_s() are unchanged.
  [[nodiscard]] PlantStatus step(const Command& command, const Current& current, double dt_s) noexcept;

  [[nodiscard]] const State& state() const noexcept { return state_; }
  [[nodiscard]] double time_s() const noexcept { return time_s_; }  ///< simulated time [s]
  [[nodiscard]] const Model& model() const noexcept { return model_; }
  [[nodiscard]] const IntegratorOptions& options() const noexcept { return options_; }

 private:
  Model model_{};                // precomputed vehicle model
  IntegratorOptions options_{};  // integrator choice and tolerances
  State state_{};                // last valid state
  double time_s_{0.0};           // simulated time [s]
};

/// The REMUS 100 plant.
using Plant = BasicPlant<Remus100Vehicle>;
extern template class BasicPlant<Remus100Vehicle>;

}  // namespace auvlos::sim
