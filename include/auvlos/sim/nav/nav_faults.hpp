/// @file
/// Seeded navigation errors between the plant state and what the guidance-and-control tick
/// sees: white noise on position and heading, and scheduled faults (issue: "dropped or frozen
/// position updates, NaN samples, a position jump").
///
/// Fault types, active for t in [t_s, t_s + duration_s):
/// - drop: no update is delivered; the tick sees the last delivered sample again, whole
///   (a navigation filter that stopped publishing).
/// - freeze: the position sticks at its value when the fault starts; attitude, rates and
///   surge stay live (a stuck position sensor behind a live IMU/DVL).
/// - nan: the position is NaN (a corrupted sample).
/// - jump: the position is offset by offset_m (a filter reset or a bad acoustic fix).
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "auvlos/autopilot/autopilot.hpp"
#include "auvlos/nav/nav_state.hpp"
#include "auvlos/types.hpp"

namespace auvlos::sim {

enum class NavFaultType : std::uint8_t { kDrop, kFreeze, kNan, kJump };

const char* toString(NavFaultType t) noexcept;

/// One scheduled fault.
struct NavFault {
  NavFaultType type{NavFaultType::kDrop};
  double t_s{0.0};                               ///< start [s]
  double duration_s{1.0};                        ///< length, > 0 [s]
  Vec3<double> offset_m{Vec3<double>::Zero()};   ///< jump: position offset, NED [m]
};

/// `navigation:` of a scenario.
struct NavigationConfig {
  double noise_pos_m{0.0};        ///< standard deviation of the position noise, per axis [m]
  double noise_heading_rad{0.0};  ///< standard deviation of the heading noise [rad]
  std::vector<NavFault> faults;   ///< scheduled faults
};

/// The navigation samples of one run: truth -> noise -> faults. Deterministic for a seed.
class NavFaultInjector {
 public:
  NavFaultInjector(const NavigationConfig& config, std::uint32_t seed);

  /// The sample delivered at time t for the true state `truth`.
  NavState<double> sample(double t_s, const NavState<double>& truth);

  /// True when a fault of any type is active at t.
  bool faultActive(double t_s) const;

 private:
  bool active(const NavFault& f, double t_s) const { return t_s >= f.t_s && t_s < f.t_s + f.duration_s; }

  NavigationConfig config_;
  std::mt19937 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
  NavState<double> delivered_{};     ///< last delivered sample (drop)
  bool has_delivered_{false};
  std::vector<bool> frozen_;         ///< per fault: freeze position taken
  std::vector<Vec3<double>> frozen_pos_;  ///< per fault: the stuck position [m]
};

}  // namespace auvlos::sim
