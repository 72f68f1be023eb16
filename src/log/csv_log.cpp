/// @file
/// CsvLog: header, rows, deterministic number formatting.
#include "auvlos/sim/log/csv_log.hpp"

#include <charconv>
#include <cmath>

namespace auvlos::sim {

void appendNumber(std::string& out, double value) {
  if (value == 0.0) {
    out += '0';  // also folds -0 into 0
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, 9);
  out.append(buf, res.ptr);
}

void appendExactNumber(std::string& out, double value) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, res.ptr);
}

CsvLog::CsvLog(const std::string& path, const std::vector<std::string>& extra_columns)
    : file_(path), extra_(!extra_columns.empty()) {
  std::string header;
  for (const char* name : kCsvColumns) {
    header += header.empty() ? "" : ",";
    header += name;
  }
  for (const std::string& name : extra_columns) {
    header += "," + name;
  }
  file_.stream() << header << '\n';
}

void CsvLog::write(const TickSample& s, const std::string& extra_values) {
  line_.clear();
  const auto num = [this](double v) {
    appendNumber(line_, v);
    line_ += ',';
  };
  num(s.t_s);
  for (int i = 0; i < 6; ++i) {
    num(s.eta[i]);
  }
  for (int i = 0; i < 6; ++i) {
    num(s.nu[i]);
  }
  for (int i = 0; i < 3; ++i) {
    num(s.actuators[i]);
  }
  for (int i = 0; i < 3; ++i) {
    num(s.commands[i]);
  }
  num(s.psi_d_rad);
  num(s.theta_d_rad);
  num(s.u_d_mps);
  line_ += std::to_string(s.segment);
  line_ += ',';
  for (int i = 0; i < 3; ++i) {
    num(s.track_error_m[i]);
  }
  num(s.v_e_m2);
  line_ += s.status;
  line_ += ',';
  line_ += s.nav_health;
  line_ += ',';
  line_ += s.nav_action;
  line_ += ',';
  appendNumber(line_, s.nav_fix_age_s);
  const NavState<double>& n = s.nav;
  for (const double v : {n.pos_ned.x(), n.pos_ned.y(), n.pos_ned.z(), n.roll_rad, n.pitch_rad, n.heading_rad,
                         n.surge_mps, n.sway_mps, n.pitch_rate_radps, n.yaw_rate_radps}) {
    line_ += ',';
    appendExactNumber(line_, v);
  }
  for (const bool flag : {s.rudder_saturated, s.stern_plane_saturated, s.propeller_saturated}) {
    line_ += flag ? ",1" : ",0";
  }
  for (const auto* fins : {&s.fins_rad, &s.fin_commands_rad}) {
    for (const double v : *fins) {
      line_ += ',';
      appendNumber(line_, v);
    }
  }
  if (extra_) {
    line_ += ',';
    line_ += extra_values;
  }
  line_ += '\n';
  file_.stream() << line_;
}

}  // namespace auvlos::sim
