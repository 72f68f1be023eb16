/// @file
/// Replay: the scenario's guidance (and, when the log has the inputs, its controllers) run on
/// a navigation log, one output per row. The library form of `auvreplay` (docs/replay.md).
///
/// The tick is the simulator's: the core Mission, set up by `setUpMission` (navigation check,
/// LOS guidance or the path field, controllers). Per row k with time t_k: dt_k = t_k - t_last,
/// where t_last is the time of the last row with a usable (finite, increasing) time stamp,
/// held sample or not, since the Mission carries a held call's time over to its next tick
/// as in the simulator (the first row uses the
/// scenario's sim.dt_s, as the simulator's first tick does); an interval within the time
/// stamps' printing resolution of a whole multiple m of sim.dt_s is taken as exactly
/// m * sim.dt_s. Then one Mission::update(nav_k, dt_k) (without logged attitude the controllers
/// see zero attitude and rates: their commands are not reported, but the depth-hold pitch
/// command, which needs only the depth, is). Rows the core refuses (non-finite values, time
/// not increasing) carry its status and the held output; they never stop the run.
///
/// Equality with the simulator: the simulator logs, on every tick it logs, the navigation
/// sample it gave the Mission (nav_* columns, printed so that they read back exactly); a log
/// of every tick replays to the same commands bit for bit, navigation faults included.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "auvlos/mission/mission.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/sim/replay/navlog.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

using ReplayPath = SimPath;

/// The waypoint path of a `waypoints:` scenario, as the simulator builds it (empty for a
/// `path_field:` scenario, which flies its field).
/// @throws std::invalid_argument for a planner scenario, too many or rejected waypoints
ReplayPath replayPath(const Scenario& s);

/// One replayed row.
struct ReplayRow {
  double t_s{0.0};                       ///< the row's time stamp [s]
  double dt_s{0.0};                      ///< interval given to the core [s]
  MissionOutput<double> tick{};     ///< guidance (psi_d, segment, errors, V_e, flags), reference, commands, status
};

/// Guidance (and controllers) fed one navigation row at a time.
class Replayer {
 public:
  /// @throws std::invalid_argument for a planner scenario, or when the core rejects its
  ///         parameters or path
  explicit Replayer(const Scenario& s);

  /// Replay one row.
  ReplayRow step(const NavSample& row);

 private:
  double intervalTo(double t_s) const;

  double nominal_dt_s_{0.02};     ///< sim.dt_s [s]
  bool has_last_{false};          ///< a row has been accepted
  double last_t_s_{0.0};          ///< time of the last accepted row [s]
  std::unique_ptr<SimMission> mission_;  ///< the simulator's tick (large: on the heap)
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
