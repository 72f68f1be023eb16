/// @file
/// A run's log as NumPy columns (log_arrays.hpp).
#include "log_arrays.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace auvlos::python {

namespace {

using sim::kCsvColumns;

/// How the log's columns come back: dtype, unit, meaning (in kCsvColumns order).
struct ColumnDoc {
  const char* dtype;
  const char* unit;
  const char* meaning;
};
constexpr std::array<ColumnDoc, kCsvColumns.size()> kColumnDocs{{
    {"float64", "s", "simulated time"},
    {"float64", "m", "north position x (NED)"},
    {"float64", "m", "east position y (NED)"},
    {"float64", "m", "depth z (NED, down > 0)"},
    {"float64", "rad", "roll phi"},
    {"float64", "rad", "pitch theta, > 0 nose up"},
    {"float64", "rad", "heading psi"},
    {"float64", "m/s", "surge u (body)"},
    {"float64", "m/s", "sway v (body)"},
    {"float64", "m/s", "heave w (body)"},
    {"float64", "rad/s", "roll rate p"},
    {"float64", "rad/s", "pitch rate q"},
    {"float64", "rad/s", "yaw rate r"},
    {"float64", "rad", "rudder state delta_r (the fins' equivalent), > 0 turns to starboard"},
    {"float64", "rad", "stern-plane state delta_s (the fins' equivalent), > 0 nose down"},
    {"float64", "rpm", "propeller state n"},
    {"float64", "rad", "rudder command (the autopilot's)"},
    {"float64", "rad", "stern-plane command (the autopilot's)"},
    {"float64", "rpm", "propeller command"},
    {"float64", "rad", "heading command psi_d"},
    {"float64", "rad", "pitch command theta_d (guidance or depth hold)"},
    {"float64", "m/s", "speed command u_d"},
    {"int32", "-", "active segment k (waypoint k to k+1)"},
    {"float64", "m", "along-track error x_e (field: distance flown)"},
    {"float64", "m", "cross-track error y_e, > 0 to starboard"},
    {"float64", "m", "vertical-track error z_e, > 0 below"},
    {"float64", "m^2", "V_e = (y_e^2 + z_e^2) / 2"},
    {"<U", "-", "guidance status name (auvlos::Status)"},
    {"<U", "-", "navigation health (NavHealth name)"},
    {"<U", "-", "navigation action: use, dead_reckon or hold"},
    {"float64", "s", "time since the last accepted position fix"},
    {"float64", "m", "navigation sample fed to the tick: north x (noise and faults included)"},
    {"float64", "m", "navigation sample: east y"},
    {"float64", "m", "navigation sample: depth z"},
    {"float64", "rad", "navigation sample: roll phi"},
    {"float64", "rad", "navigation sample: pitch theta"},
    {"float64", "rad", "navigation sample: heading psi"},
    {"float64", "m/s", "navigation sample: surge u"},
    {"float64", "m/s", "navigation sample: sway v"},
    {"float64", "rad/s", "navigation sample: pitch rate q"},
    {"float64", "rad/s", "navigation sample: yaw rate r"},
    {"int8", "-", "1 while the rudder command was at its limit"},
    {"int8", "-", "1 while the stern-plane command was at its limit"},
    {"int8", "-", "1 while the speed loop's propeller command was at the rpm limit"},
    {"float64", "rad", "fin 1 state (mount 270 deg: top rudder), > 0 turns to starboard"},
    {"float64", "rad", "fin 2 state (mount 90 deg: bottom rudder), > 0 turns to port"},
    {"float64", "rad", "fin 3 state (mount 180 deg: port stern plane), > 0 nose up"},
    {"float64", "rad", "fin 4 state (mount 0 deg: starboard stern plane), > 0 nose down"},
    {"float64", "rad", "fin 1 command after the allocation"},
    {"float64", "rad", "fin 2 command after the allocation"},
    {"float64", "rad", "fin 3 command after the allocation"},
    {"float64", "rad", "fin 4 command after the allocation"},
}};

constexpr std::size_t kSegmentColumn = 22;
constexpr std::size_t kStatusColumn = 27;  // status, nav_health, nav_action: 27..29
constexpr std::size_t kFlagColumn = 41;    // rudder, stern-plane, propeller saturation: 41..43
// then the fins' states and commands, 44..51, numbers

}  // namespace

void ColumnObserver::onStart(const sim::RunStart& start) {
  if (!keep_ || start.scenario == nullptr) {
    return;
  }
  const sim::SimConfig& c = start.scenario->sim;
  const double per_log = std::max(1.0, std::round(1.0 / (c.log_rate_hz * c.dt_s)));
  const double rows = std::ceil(c.t_max_s / c.dt_s) / per_log + 2.0;
  const auto n = rows < 5.0e7 ? static_cast<std::size_t>(rows) : std::size_t{0};
  for (auto& col : numbers_) {
    col.reserve(n);
  }
  segment_.reserve(n);
  for (auto& col : flags_) {
    col.reserve(n);
  }
  for (auto& col : names_) {
    col.reserve(n);
  }
}

void ColumnObserver::onSample(const sim::TickSample& s) {
  if (csv_) {
    csv_->write(s);
  }
  if (!keep_) {
    return;
  }
  std::size_t i = 0;
  const auto num = [this, &i](double v) { numbers_[i++].push_back(v); };
  num(s.t_s);
  for (int k = 0; k < 6; ++k) {
    num(s.eta[k]);
  }
  for (int k = 0; k < 6; ++k) {
    num(s.nu[k]);
  }
  for (int k = 0; k < 3; ++k) {
    num(s.actuators[k]);
  }
  for (int k = 0; k < 3; ++k) {
    num(s.commands[k]);
  }
  num(s.psi_d_rad);
  num(s.theta_d_rad);
  num(s.u_d_mps);
  ++i;  // segment
  segment_.push_back(static_cast<std::int32_t>(s.segment));
  for (int k = 0; k < 3; ++k) {
    num(s.track_error_m[k]);
  }
  num(s.v_e_m2);
  names_[0].push(s.status);
  names_[1].push(s.nav_health);
  names_[2].push(s.nav_action);
  i = kStatusColumn + 3;
  num(s.nav_fix_age_s);
  const NavState<double>& n = s.nav;
  for (const double v : {n.pos_ned.x(), n.pos_ned.y(), n.pos_ned.z(), n.roll_rad, n.pitch_rad, n.heading_rad,
                         n.surge_mps, n.sway_mps, n.pitch_rate_radps, n.yaw_rate_radps}) {
    num(v);
  }
  flags_[0].push_back(static_cast<std::int8_t>(s.rudder_saturated ? 1 : 0));
  flags_[1].push_back(static_cast<std::int8_t>(s.stern_plane_saturated ? 1 : 0));
  flags_[2].push_back(static_cast<std::int8_t>(s.propeller_saturated ? 1 : 0));
  i = kFlagColumn + 3;
  for (const auto* fins : {&s.fins_rad, &s.fin_commands_rad}) {
    for (const double v : *fins) {
      num(v);
    }
  }
}

void ColumnObserver::commitCsv() {
  if (csv_) {
    csv_->commit();
  }
}

py::dict ColumnObserver::columns() {
  py::dict out;
  for (std::size_t c = 0; c < kCsvColumns.size(); ++c) {
    if (c == kSegmentColumn) {
      out[kCsvColumns[c]] = adopt(std::move(segment_));
    } else if (c >= kStatusColumn && c < kStatusColumn + 3) {
      out[kCsvColumns[c]] = names_[c - kStatusColumn].array();
    } else if (c >= kFlagColumn && c < kFlagColumn + 3) {
      out[kCsvColumns[c]] = adopt(std::move(flags_[c - kFlagColumn]));
    } else {
      out[kCsvColumns[c]] = adopt(std::move(numbers_[c]));
    }
  }
  return out;
}

py::list logColumns() {
  py::list columns;
  for (std::size_t c = 0; c < kCsvColumns.size(); ++c) {
    columns.append(py::make_tuple(kCsvColumns[c], kColumnDocs[c].dtype, kColumnDocs[c].unit, kColumnDocs[c].meaning));
  }
  return columns;
}

}  // namespace auvlos::python
