/// @file
/// Replay: the scenario's guidance (and, when the log has the inputs, its controllers) run on
/// a navigation log, one output per row. The library form of `auvreplay` (docs/replay.md).
///
/// The guidance and controllers are the simulator's: the core PathFollower (LosGuidance +
/// Autopilot) with the parameters of `losParams()` and `autopilotParams()` (core_params.hpp).
/// Per row k with time t_k and position p_k: dt_k = t_k - t_last, where t_last is the time of
/// the last row the guidance accepted (the first row uses the scenario's sim.dt_s, as the
/// simulator's first tick does); an interval within the time stamps' printing resolution of a
/// whole multiple m of sim.dt_s is taken as exactly m * sim.dt_s. Then LosGuidance::update(p_k,
/// dt_k) and Autopilot::update inside one PathFollower::update (without logged attitude the
/// controllers see zero attitude and rates: their commands are not reported, but the depth-hold
/// pitch command, which needs only the depth, is). Rows the core refuses (non-finite
/// values, time not increasing) carry its status and the held output; they never stop the run.
///
/// Equality with the simulator: the simulator's tick k feeds the guidance the plant state at
/// t = k dt (before the plant step) and logs that same state with that tick's commands, so a
/// log of every tick replays to the same commands; see docs/replay.md for the measured figures.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "auvlos/autopilot/path_follower.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/sim/replay/navlog.hpp"
#include "auvlos/sim/scenario/core_params.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

using ReplayPath = SimPath;

/// The waypoint path of a `waypoints:` scenario, as the simulator builds it.
/// @throws std::invalid_argument for another path source, too many or rejected waypoints
ReplayPath replayPath(const Scenario& s);

/// One replayed row.
struct ReplayRow {
  double t_s{0.0};                       ///< the row's time stamp [s]
  double dt_s{0.0};                      ///< interval given to the core [s]
  PathFollowerOutput<double> tick{};     ///< guidance (psi_d, segment, errors, V_e, flags), reference, commands, status
};

/// Guidance (and controllers) fed one navigation row at a time.
class Replayer {
 public:
  /// @throws std::invalid_argument when the scenario is not a waypoint scenario or the core
  ///         rejects its parameters or path
  explicit Replayer(const Scenario& s);

  /// Replay one row.
  ReplayRow step(const NavSample& row);

 private:
  double intervalTo(double t_s) const;

  double nominal_dt_s_{0.02};     ///< sim.dt_s [s]
  bool has_last_{false};          ///< a row has been accepted
  double last_t_s_{0.0};          ///< time of the last accepted row [s]
  std::unique_ptr<PathFollower<double, kSimMaxWaypoints>> follower_;  ///< large: on the heap
};

/// Replay a whole log.
std::vector<ReplayRow> replayLog(const Scenario& s, const NavLog& log);

/// Relative resolution of a time stamp printed with 9 significant digits, doubled for the two
/// stamps of an interval: intervals this close (times max(|t|, 1)) to m * sim.dt_s snap to it.
inline constexpr double kTimeStampResolution = 1e-8;

/// Header of the replay CSV (with or without the command columns).
std::string replayCsvHeader(bool with_commands);
/// One row of the replay CSV (numbers as in the simulator's log), newline-terminated.
/// theta_d_rad is the pitch the controllers track (the guidance's, or depth hold's), as the
/// simulator logs it.
std::string replayCsvRow(const ReplayRow& row, bool with_commands);
/// Write the replay CSV atomically (temporary + rename, as the simulator's log).
/// @throws std::runtime_error when the file cannot be written
void writeReplayCsv(const std::string& path, const std::vector<ReplayRow>& rows, bool with_commands);

}  // namespace auvlos::sim
