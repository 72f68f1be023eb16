/// @file
/// Where a run's control ticks come from: the host's own core Mission (what `auvsim` flies by
/// default) or another implementation of the same tick, e.g. a firmware image under QEMU over
/// the auvlos link (`auvsim --firmware`, include/auvlos/sim/fil/firmware_source.hpp). The run
/// loop (run.cpp) asks its tick source once per control period; the plant integrates what it
/// returns as in any run.
#pragma once

#include "auvlos/mission/mission.hpp"
#include "auvlos/nav/nav_state.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

class TickSource {
 public:
  virtual ~TickSource() = default;
  /// Set up for `scenario` on `path` (its waypoints, or the planned ones; empty for a field).
  /// @throws std::invalid_argument naming what was refused
  virtual void start(const Scenario& scenario, const SimPath& path) = 0;
  /// The tick at time t_s on the navigation sample; the output whose command the plant flies
  /// over the next dt_s.
  virtual MissionOutput<double> update(const NavState<double>& nav, double t_s, double dt_s) = 0;
  /// True when the tick just run must be logged whatever the log rate (something happened).
  [[nodiscard]] virtual bool logTick() const { return false; }
  /// True once the source can no longer deliver ticks: the run ends as link_lost.
  [[nodiscard]] virtual bool lost() const { return false; }
};

}  // namespace auvlos::sim
