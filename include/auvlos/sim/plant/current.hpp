/// @file
/// Ocean current for the simulator: a constant current and a seeded first-order
/// Gauss–Markov variation of its speed and direction.
///
/// References:
///  [1] T. I. Fossen, Handbook of Marine Craft Hydrodynamics and Motion Control, 2nd ed.,
///      Wiley 2021, §8.3 (ocean currents; first-order Gauss–Markov speed V̇_c + μ V_c = w,
///      kept within bounds).
///
/// Conventions: the current is irrotational and horizontal in NED; `direction_rad` is the
/// direction the water flows TOWARD (0 = north, π/2 = east).
#pragma once

#include <cstdint>
#include <random>

namespace auvlos::sim {

/// A horizontal, irrotational current, constant over one plant step.
struct Current {
  double speed_mps{0.0};      ///< current speed V_c, >= 0 [m/s]
  double direction_rad{0.0};  ///< direction the water flows toward, NED (0 = north) [rad]
};

/// Parameters of the Gauss–Markov current. The speed and the direction each follow
/// x_{k+1} = e^{-dt/τ} x_k + σ √(1 − e^{-2 dt/τ}) N(0, 1) around their means (the exact
/// discretisation of ẋ = −x/τ + w with stationary standard deviation σ, i.e. white-noise
/// intensity 2σ²/τ), then are clipped to their bounds.
struct CurrentModelParams {
  double mean_speed_mps{0.0};              ///< mean current speed [m/s], >= 0
  double mean_direction_rad{0.0};          ///< mean flow direction, NED [rad]
  double time_constant_s{300.0};           ///< correlation time τ of both processes [s], > 0
  double speed_stddev_mps{0.0};            ///< stationary std of the speed variation [m/s], >= 0
  double direction_stddev_rad{0.0};        ///< stationary std of the direction variation [rad], >= 0
  double max_speed_deviation_mps{0.5};     ///< bound on |V_c − mean| [m/s], >= 0
  double max_direction_deviation_rad{0.5}; ///< bound on |β_c − mean| [rad], >= 0
  std::uint64_t seed{1};                   ///< seed of the std::mt19937_64 generator
};

/// Seeded Gauss–Markov current. Deterministic for a given seed: the generator is
/// std::mt19937_64 (its output sequence is fixed by the C++ standard) and the normal
/// variates come from this class's own Box–Muller transform, not std::normal_distribution
/// (whose output differs between standard libraries). With both standard deviations zero
/// it returns the constant mean current.
class CurrentModel {
 public:
  /// @throws std::invalid_argument naming the offending field when a parameter is out of range.
  explicit CurrentModel(const CurrentModelParams& params);

  /// Advance both processes by dt_s [s] (> 0; a non-positive or non-finite dt leaves the
  /// state unchanged) and return the new current. Speed stays >= 0 and within its bound.
  Current sample(double dt_s) noexcept;

  /// The current now (the last sample, or the mean before the first one).
  [[nodiscard]] Current current() const noexcept;

  /// Back to the mean current and the seed's first random number.
  void reset() noexcept;

  [[nodiscard]] const CurrentModelParams& params() const noexcept { return params_; }

 private:
  double standardNormal() noexcept;

  CurrentModelParams params_{};     // validated parameters
  std::mt19937_64 rng_{};           // uniform source, seeded from params_.seed
  double speed_dev_mps_{0.0};       // speed deviation from the mean [m/s]
  double direction_dev_rad_{0.0};   // direction deviation from the mean [rad]
  double spare_normal_{0.0};        // second Box–Muller variate of the last pair [-]
  bool has_spare_{false};           // spare_normal_ holds an unused variate
};

}  // namespace auvlos::sim
