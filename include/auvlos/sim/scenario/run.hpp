/// @file
/// The closed loop of one scenario, without the command line: the library form of `auvsim`
/// that tests, a Monte-Carlo app and benchmarks reuse.
///
/// Each control tick dt: plant state -> navigation sample (noise, faults) -> the core's tick,
/// one `auvlos::Mission` (navigation check, LOS guidance on the waypoints -- planned once at
/// the start for a `planner` scenario -- or the line/orbit vector field, then the Autopilot)
/// -> actuator commands held over the step -> plant step (RK4 or dopri5) with the current of
/// that step, in sub-steps of at most kMaxPlantStep_s (the control period sim.dt_s may be
/// longer: RK4 on the 0.1 s fin lag is unstable above 2.785 x 0.1 s = 0.28 s). The Mission is set up by `setUpMission` (mission_setup.hpp), as the loader's
/// validation and the replay tool set theirs up.
#pragma once

#include <csignal>
#include <cstdint>
#include <vector>

#include "auvlos/sim/log/sample.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "auvlos/sim/scenario/scenario.hpp"
#include "auvlos/sim/scenario/tick_source.hpp"

namespace auvlos::sim {

/// Longest plant integration step [s]. RK4 on a first-order lag of time constant tau is stable
/// for h < 2.785 tau (its stability interval on the real axis); the fastest state is the fin
/// lag, tau = 0.1 s (remus100.hpp), so 0.05 s keeps h / tau = 0.5, well inside, also for the
/// yaw mode (T_yaw = 1 s, remus100.hpp).
inline constexpr double kMaxPlantStep_s = 0.05;

/// How long the hull may break the surface (its centre less than a hull radius deep) before
/// the run ends as surfaced [s]. The plant models the surface (free_surface.hpp): a hull
/// rising into it loses buoyancy and the effect of its fins and propeller, so a vehicle that
/// broaches in a climb and dives back within seconds (a pitch and depth response, the pitch
/// loop settles in about 5 s) flies on; one that stays there has lost its depth.
inline constexpr double kSurfacedTime_s = 10.0;

/// How a run ended.
enum class MissionStatus : std::uint8_t {
  kCompleted,         ///< last waypoint reached / path length flown
  kTimeLimit,         ///< sim.t_max_s reached first
  kLocalMinimum,      ///< the planner stopped in a potential-field local minimum
  kPlannerFailed,     ///< the planner failed otherwise (no progress, capacity, bad start)
  kDivergence,        ///< the guidance divergence monitor fired
  kPlantSingularity,  ///< the plant refused a step: pitch reached its singular limit (Euler angles)
  kPlantNonFinite,    ///< the plant refused a step: its state would have become non-finite
  kPlantIntegrator,   ///< the plant refused a step: the adaptive integrator gave up (step underflow)
  kSurfaced,          ///< the hull broke the surface z = 0 for kSurfacedTime_s (at the surface)
  kGrounded,          ///< the vehicle reached the seabed (environment.seabed_depth_m)
  kInterrupted,       ///< stopped from outside (RunOptions::stop)
  kLinkLost,          ///< the tick source stopped answering (a firmware image under QEMU: TickSource::lost)
};

const char* toString(MissionStatus s) noexcept;
/// 0 for kCompleted, 1 for every failure.
int exitCode(MissionStatus s) noexcept;

/// What a run follows, known once it starts.
struct RunStart {
  const Scenario* scenario{nullptr};
  std::vector<Vec3<double>> path_ned_m;  ///< waypoints flown (planned ones for a planner); empty for a field
};

struct RunResult {
  MissionStatus status{MissionStatus::kTimeLimit};
  Summary summary{};
  std::vector<Vec3<double>> path_ned_m;  ///< as in RunStart
};

/// Receives the run as it unfolds. Samples come at sim.log_rate_hz (the first and the last
/// tick always). The default implementations ignore everything.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onStart(const RunStart& start) { (void)start; }
  virtual void onSample(const TickSample& sample) { (void)sample; }
  virtual void onFinish(const RunResult& result) { (void)result; }
};

struct RunOptions {
  const volatile std::sig_atomic_t* stop{nullptr};  ///< non-zero: stop with kInterrupted
  /// Where the ticks come from; nullptr: the host's own core Mission, set up by setUpMission.
  TickSource* tick_source{nullptr};
};

/// Fly the scenario to its end.
/// @throws std::invalid_argument when the scenario does not fit the core (a parameter rejected
///         by a core setParams, more than kSimMaxWaypoints waypoints)
RunResult runScenario(const Scenario& scenario, Observer& observer, const RunOptions& options = {});

}  // namespace auvlos::sim
