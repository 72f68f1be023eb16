/// @file
/// Replay of the scenario's guidance and controllers on a navigation log; the replay CSV.
#include "auvlos/sim/replay/replay.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/csv_log.hpp"


namespace auvlos::sim {
namespace {

/// Replay CSV columns: guidance always, commands when the controller inputs are logged.
constexpr const char* kGuidanceColumns[] = {"t_s",   "psi_d_rad", "theta_d_rad", "u_d_mps", "segment", "x_e_m",
                                            "y_e_m", "z_e_m",     "V_e_m2",      "switched", "finished", "status"};
constexpr const char* kCommandColumns[] = {"delta_r_cmd_rad", "delta_s_cmd_rad", "n_cmd_rpm", "command_status"};

}  // namespace

ReplayPath replayPath(const Scenario& s) {
  if (s.path_source == PathSource::kPlanner) {
    throw std::invalid_argument("replay needs a 'waypoints:' or 'path_field:' scenario (this one has a planner)");
  }
  return s.path_source == PathSource::kWaypoints ? waypointPath(s) : ReplayPath{};
}

Replayer::Replayer(const Scenario& s) : nominal_dt_s_(s.sim.dt_s), mission_(std::make_unique<SimMission>()) {
  if (const auto refused = setUpMission(s, replayPath(s), *mission_)) {
    throw std::invalid_argument(refused->key + ": " + refused->what);
  }
}

double Replayer::intervalTo(double t_s) const {
  if (!std::isfinite(t_s)) {
    return std::nan("");  // the core reports non_finite_input
  }
  if (!has_last_) {
    return nominal_dt_s_;
  }
  const double dt = t_s - last_t_s_;
  const double m = std::round(dt / nominal_dt_s_);
  const double tol = std::min(kTimeStampResolution * std::max(std::fabs(t_s), 1.0), 1e-3 * nominal_dt_s_);
  return m >= 1.0 && std::fabs(dt - m * nominal_dt_s_) <= tol ? m * nominal_dt_s_ : dt;
}

ReplayRow Replayer::step(const NavSample& row) {
  ReplayRow out;
  out.t_s = row.t_s;
  out.dt_s = intervalTo(row.t_s);
  out.tick = mission_->update(row.nav, out.dt_s);
  // Every row with a usable time stamp is a call of the tick, as every simulator tick is,
  // held sample or not: the Mission carries the time of held calls over to the next tick.
  if (std::isfinite(out.dt_s) && out.dt_s > 0.0) {
    has_last_ = true;
    last_t_s_ = row.t_s;
  }
  return out;
}

std::vector<ReplayRow> replayLog(const Scenario& s, const NavLog& log) {
  Replayer replayer(s);
  std::vector<ReplayRow> rows;
  rows.reserve(log.rows.size());
  for (const NavSample& r : log.rows) {
    rows.push_back(replayer.step(r));
  }
  return rows;
}

std::string replayCsvHeader(bool with_commands) {
  std::string h;
  for (const char* c : kGuidanceColumns) {
    h += (h.empty() ? "" : ",") + std::string(c);
  }
  if (with_commands) {
    for (const char* c : kCommandColumns) {
      h += "," + std::string(c);
    }
  }
  return h + "\n";
}

std::string replayCsvRow(const ReplayRow& row, bool with_commands) {
  std::string line;
  const auto num = [&line](double v) {
    appendNumber(line, v);
    line += ',';
  };
  const LosOutput<double>& g = row.tick.guidance;
  const auvlos::ActuatorCommand<double>& c = row.tick.command;
  num(row.t_s);
  num(row.tick.reference.heading_rad);
  num(c.pitch_cmd_rad);
  num(row.tick.reference.speed_mps);
  line += std::to_string(g.segment) + ",";
  num(g.along_track_m);
  num(g.cross_track_m);
  num(g.vertical_track_m);
  num(g.lyapunov);
  line += g.switched ? "1," : "0,";
  line += g.finished ? "1," : "0,";
  line += toString(row.tick.status);
  if (with_commands) {
    line += ',';
    num(c.rudder_rad);
    num(c.stern_plane_rad);
    num(c.rpm);
    line += toString(c.status);
  }
  return line + "\n";
}

void writeReplayCsv(const std::string& path, const std::vector<ReplayRow>& rows, bool with_commands) {
  AtomicFile file(path);
  file.stream() << replayCsvHeader(with_commands);
  for (const ReplayRow& r : rows) {
    file.stream() << replayCsvRow(r, with_commands);
  }
  file.commit();
}

}  // namespace auvlos::sim
