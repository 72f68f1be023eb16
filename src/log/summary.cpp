/// @file
/// Summary output: JSON and text.
#include "auvlos/sim/log/summary.hpp"

#include <cstdio>
#include <cstdlib>

#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "json_out.hpp"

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

nlohmann::ordered_json jsonNumber(double v) {
  if (!std::isfinite(v)) {
    return nullptr;
  }
  std::string text;
  appendNumber(text, v);  // 9 significant digits, as the CSV keeps them
  return std::strtod(text.c_str(), nullptr);
}

std::string jsonText(const nlohmann::ordered_json& j) {
  // Text that is not valid UTF-8 is written with U+FFFD in its place: the file stays JSON.
  return j.dump(2, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

std::string toJson(const Summary& s) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["vehicle"] = s.vehicle;
  j["status"] = s.status;
  j["reached"] = s.reached;
  j["waypoints_reached"] = s.waypoints_reached;
  j["waypoints_passed"] = s.waypoints_passed;
  j["waypoints_total"] = s.waypoints_total;
  j["worst_miss_m"] = jsonNumber(s.worst_miss_m);
  j["sim_time_s"] = jsonNumber(s.sim_time_s);
  j["path_length_m"] = jsonNumber(s.path_length_m);
  j["captured"] = s.captured;
  j["capture_time_s"] = jsonNumber(s.capture_time_s);
  j["cross_track_rms_m"] = jsonNumber(s.cross_track_rms_m);
  j["cross_track_max_m"] = jsonNumber(s.cross_track_max_m);
  j["vertical_track_rms_m"] = jsonNumber(s.vertical_track_rms_m);
  j["vertical_track_max_m"] = jsonNumber(s.vertical_track_max_m);
  j["final_position_error_m"] = jsonNumber(s.final_position_error_m);
  j["wall_time_s"] = jsonNumber(s.wall_time_s);
  j["real_time_factor"] = jsonNumber(s.real_time_factor);
  j["nav_fault_ticks"] = s.nav_fault_ticks;
  j["nav_non_finite_ticks"] = s.nav_non_finite_ticks;
  j["nav_stale_ticks"] = s.nav_stale_ticks;
  j["nav_jump_ticks"] = s.nav_jump_ticks;
  j["nav_jumps_accepted"] = s.nav_jumps_accepted;
  j["nav_dead_reckoned_ticks"] = s.nav_dead_reckoned_ticks;
  j["nav_held_ticks"] = s.nav_held_ticks;
  j["rudder_saturated_s"] = jsonNumber(s.rudder_saturated_s);
  j["stern_plane_saturated_s"] = jsonNumber(s.stern_plane_saturated_s);
  j["propeller_saturated_s"] = jsonNumber(s.propeller_saturated_s);
  nlohmann::ordered_json records = nlohmann::ordered_json::array();
  for (const WaypointRecord& w : s.waypoints) {
    nlohmann::ordered_json r;
    r["index"] = w.index;
    r["time_s"] = jsonNumber(w.time_s);
    r["closest_m"] = jsonNumber(w.closest_m);
    r["result"] = w.reached ? "reached" : "passed";
    records.push_back(r);
  }
  j["waypoints"] = records;
  if (s.firmware) {
    const FirmwareSummary& f = *s.firmware;
    nlohmann::ordered_json fw;
    fw["image"] = f.image;
    fw["name"] = f.name;
    fw["machine"] = f.machine;
    fw["cpu"] = f.cpu;
    fw["link"] = f.link;
    fw["scalar"] = f.scalar;
    fw["boot_count"] = f.boot_count;
    fw["ticks"] = f.ticks;
    fw["commands_applied"] = f.commands_applied;
    fw["held_ticks"] = f.held_ticks;
    fw["instructions_mean"] = jsonNumber(f.instructions_mean);
    fw["instructions_max"] = f.instructions_max;
    fw["instructions_min"] = f.instructions_min;
    fw["instruction_resolution"] = f.instruction_resolution;
    fw["budget_instructions"] = jsonNumber(f.budget_instructions);
    fw["over_budget_ticks"] = f.over_budget_ticks;
    fw["command_ulps_max"] = f.command_ulps_max;
    fw["command_rpm_ulps_max"] = f.command_rpm_ulps_max;
    fw["command_max_diff_rudder_rad"] = jsonNumber(f.command_max_diff_rudder_rad);
    fw["command_max_diff_stern_plane_rad"] = jsonNumber(f.command_max_diff_stern_plane_rad);
    fw["command_max_diff_rpm"] = jsonNumber(f.command_max_diff_rpm);
    fw["dropped"] = f.dropped;
    fw["late"] = f.late;
    fw["corrupted"] = f.corrupted;
    fw["stuck_ticks"] = f.stuck_ticks;
    fw["resets"] = f.resets;
    fw["crc_errors"] = f.crc_errors;
    fw["header_errors"] = f.header_errors;
    fw["late_samples"] = f.late_samples;
    fw["skipped_bytes"] = f.skipped_bytes;
    fw["events_total"] = f.events_total;
    nlohmann::ordered_json events = nlohmann::ordered_json::array();
    for (const FirmwareEvent& e : f.events) {
      nlohmann::ordered_json ev;
      ev["t_s"] = jsonNumber(e.t_s);
      ev["tick"] = e.tick;
      ev["event"] = e.event;
      events.push_back(ev);
    }
    fw["events"] = events;
    j["firmware"] = fw;
  }
  j["exit_code"] = s.exit_code;
  return jsonText(j);
}

std::string toText(const Summary& s) {
  std::string out;
  out += "scenario        " + printable(s.scenario) + "\n";
  out += "vehicle         " + printable(s.vehicle) + "\n";
  out += "status          " + s.status + (s.reached ? " (mission completed)\n" : " (mission failed)\n");
  out += "waypoints       " + std::to_string(s.waypoints_reached) + " of " + std::to_string(s.waypoints_total) +
         " reached, " + std::to_string(s.waypoints_passed) + " passed (worst miss " +
         fixed(s.worst_miss_m, 2) + " m)\n";
  out += "time            " + fixed(s.sim_time_s, 2) + " s simulated, " + fixed(s.wall_time_s, 3) + " s wall (" +
         fixed(s.real_time_factor, 0) + "x real time)\n";
  out += "path length     " + fixed(s.path_length_m, 1) + " m\n";
  out += "captured        " + (s.captured ? "at " + fixed(s.capture_time_s, 2) + " s" : std::string("no")) + "\n";
  out += "cross-track     rms " + fixed(s.cross_track_rms_m, 3) + " m, max " + fixed(s.cross_track_max_m, 3) +
         " m (after capture)\n";
  out += "vertical-track  rms " + fixed(s.vertical_track_rms_m, 3) + " m, max " +
         fixed(s.vertical_track_max_m, 3) + " m (after capture)\n";
  out += "final error     " + fixed(s.final_position_error_m, 2) + " m\n";
  out += "saturated       rudder " + fixed(s.rudder_saturated_s, 2) + " s, stern plane " +
         fixed(s.stern_plane_saturated_s, 2) + " s, propeller (speed loop) " + fixed(s.propeller_saturated_s, 2) +
         " s\n";
  if (s.nav_fault_ticks + s.nav_non_finite_ticks + s.nav_stale_ticks + s.nav_jump_ticks + s.nav_dead_reckoned_ticks >
      0) {
    out += "navigation      " + std::to_string(s.nav_fault_ticks) + " fault ticks: " +
           std::to_string(s.nav_non_finite_ticks) + " non-finite (held), " + std::to_string(s.nav_stale_ticks) +
           " stale, " + std::to_string(s.nav_jump_ticks) + " jump, " + std::to_string(s.nav_jumps_accepted) +
           " jumps accepted, " + std::to_string(s.nav_dead_reckoned_ticks) + " dead-reckoned\n";
  }
  if (s.firmware) {
    const FirmwareSummary& f = *s.firmware;
    out += "firmware        " + printable(f.name) + " on " + printable(f.machine) + " over " + f.link + ": " +
           std::to_string(f.ticks) + " ticks, instructions mean " + fixed(f.instructions_mean, 0) + ", max " +
           std::to_string(f.instructions_max) + " (budget " + fixed(f.budget_instructions, 0) + ", " +
           std::to_string(f.over_budget_ticks) + " over); commands within " + std::to_string(f.command_ulps_max) +
           " ULP of the host's\n";
    if (f.events_total > 0) {
      out += "link events     " + std::to_string(f.events_total) + ": " + std::to_string(f.dropped) + " dropped, " +
             std::to_string(f.late) + " late, " + std::to_string(f.corrupted) + " corrupted, " +
             std::to_string(f.stuck_ticks) + " stuck ticks, " + std::to_string(f.resets) + " resets, " +
             std::to_string(f.held_ticks) + " held ticks\n";
    }
  }
  return out;
}

}  // namespace auvlos::sim
