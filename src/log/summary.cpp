/// @file
/// Summary output: JSON and text.
#include "auvlos/sim/log/summary.hpp"

#include <cstdio>

#include "auvlos/sim/log/csv_log.hpp"

namespace auvlos::sim {
namespace {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) {
    return "-";
  }
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) {
    return "null";
  }
  std::string out;
  appendNumber(out, v);
  return out;
}

std::string jsonQuoted(const std::string& v) {
  std::string out = "\"";
  for (const char c : v) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string toJson(const Summary& s) {
  std::string out = "{\n";
  const auto field = [&out](const char* key, const std::string& value, bool last = false) {
    out += std::string("  \"") + key + "\": " + value + (last ? "\n" : ",\n");
  };
  field("scenario", jsonQuoted(s.scenario));
  field("status", jsonQuoted(s.status));
  field("reached", s.reached ? "true" : "false");
  field("waypoints_reached", std::to_string(s.waypoints_reached));
  field("waypoints_total", std::to_string(s.waypoints_total));
  field("sim_time_s", jsonNumber(s.sim_time_s));
  field("path_length_m", jsonNumber(s.path_length_m));
  field("captured", s.captured ? "true" : "false");
  field("capture_time_s", jsonNumber(s.capture_time_s));
  field("cross_track_rms_m", jsonNumber(s.cross_track_rms_m));
  field("cross_track_max_m", jsonNumber(s.cross_track_max_m));
  field("vertical_track_rms_m", jsonNumber(s.vertical_track_rms_m));
  field("vertical_track_max_m", jsonNumber(s.vertical_track_max_m));
  field("final_position_error_m", jsonNumber(s.final_position_error_m));
  field("wall_time_s", jsonNumber(s.wall_time_s));
  field("real_time_factor", jsonNumber(s.real_time_factor));
  field("nav_fault_ticks", std::to_string(s.nav_fault_ticks));
  field("nav_non_finite_ticks", std::to_string(s.nav_non_finite_ticks));
  field("nav_stale_ticks", std::to_string(s.nav_stale_ticks));
  field("nav_jump_ticks", std::to_string(s.nav_jump_ticks));
  field("nav_jumps_accepted", std::to_string(s.nav_jumps_accepted));
  field("nav_dead_reckoned_ticks", std::to_string(s.nav_dead_reckoned_ticks));
  field("nav_held_ticks", std::to_string(s.nav_held_ticks));
  field("exit_code", std::to_string(s.exit_code), true);
  return out + "}\n";
}

std::string toText(const Summary& s) {
  std::string out;
  out += "scenario        " + s.scenario + "\n";
  out += "status          " + s.status + (s.reached ? " (mission completed)\n" : " (mission failed)\n");
  out += "waypoints       " + std::to_string(s.waypoints_reached) + " of " + std::to_string(s.waypoints_total) +
         " reached\n";
  out += "time            " + fixed(s.sim_time_s, 2) + " s simulated, " + fixed(s.wall_time_s, 3) + " s wall (" +
         fixed(s.real_time_factor, 0) + "x real time)\n";
  out += "path length     " + fixed(s.path_length_m, 1) + " m\n";
  out += "captured        " + (s.captured ? "at " + fixed(s.capture_time_s, 2) + " s" : std::string("no")) + "\n";
  out += "cross-track     rms " + fixed(s.cross_track_rms_m, 3) + " m, max " + fixed(s.cross_track_max_m, 3) +
         " m (after capture)\n";
  out += "vertical-track  rms " + fixed(s.vertical_track_rms_m, 3) + " m, max " +
         fixed(s.vertical_track_max_m, 3) + " m (after capture)\n";
  out += "final error     " + fixed(s.final_position_error_m, 2) + " m\n";
  if (s.nav_fault_ticks + s.nav_non_finite_ticks + s.nav_stale_ticks + s.nav_jump_ticks + s.nav_dead_reckoned_ticks >
      0) {
    out += "navigation      " + std::to_string(s.nav_fault_ticks) + " fault ticks: " +
           std::to_string(s.nav_non_finite_ticks) + " non-finite (held), " + std::to_string(s.nav_stale_ticks) +
           " stale, " + std::to_string(s.nav_jump_ticks) + " jump, " + std::to_string(s.nav_jumps_accepted) +
           " jumps accepted, " + std::to_string(s.nav_dead_reckoned_ticks) + " dead-reckoned\n";
  }
  return out;
}

}  // namespace auvlos::sim
