/// @file
/// The KPI table as CSV (kpi.csv): written, read back, and every number rounded to what the
/// CSV keeps.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "auvlos/sim/log/csv_log.hpp"
#include "campaign_parts.hpp"

namespace auvlos::sim {

namespace {

using campaign_detail::kNaN;

/// A number as the KPI CSV and the summary write it ("nan" for NaN).
std::string number(double v) {
  if (std::isnan(v)) {
    return "nan";
  }
  std::string s;
  appendNumber(s, v);
  return s;
}

/// The value the KPI CSV keeps of v (what parsing its text gives back).
double keep(double v) { return std::isnan(v) ? kNaN : std::strtod(number(v).c_str(), nullptr); }

}  // namespace

namespace campaign_detail {

KpiRow kept(KpiRow row) {
  RunDraw& d = row.draw;
  for (double* v : {&d.north_offset_m, &d.east_offset_m, &d.depth_offset_m, &d.heading_offset_rad,
                    &d.current_speed_mps, &d.current_direction_rad, &row.time_s, &row.worst_miss_m, &row.cross_track_rms_m,
                    &row.cross_track_max_m, &row.final_position_error_m, &row.rudder_saturated_s,
                    &row.stern_plane_saturated_s, &row.propeller_saturated_s}) {
    *v = keep(*v);
  }
  return row;
}

}  // namespace campaign_detail

// --- KPI CSV -----------------------------------------------------------------------------------

const std::string& kpiCsvHeader() {
  static const std::string header =
      "run,seed,north_offset_m,east_offset_m,depth_offset_m,heading_offset_rad,current_speed_mps,"
      "current_direction_rad,reached,status,waypoints_reached,waypoints_passed,worst_miss_m,time_s,"
      "cross_track_rms_m,cross_track_max_m,final_position_error_m,rudder_saturated_s,stern_plane_saturated_s,"
      "propeller_saturated_s";
  return header;
}

std::string toKpiCsvLine(const KpiRow& r) {
  const RunDraw& d = r.draw;
  return std::to_string(d.run) + "," + std::to_string(d.seed) + "," + number(d.north_offset_m) + "," +
         number(d.east_offset_m) + "," + number(d.depth_offset_m) + "," + number(d.heading_offset_rad) + "," +
         number(d.current_speed_mps) + "," + number(d.current_direction_rad) + "," + (r.reached ? "1" : "0") + "," +
         r.status + "," + std::to_string(r.waypoints_reached) + "," + std::to_string(r.waypoints_passed) + "," +
         number(r.worst_miss_m) + "," + number(r.time_s) + "," + number(r.cross_track_rms_m) + "," +
         number(r.cross_track_max_m) + "," + number(r.final_position_error_m) + "," + number(r.rudder_saturated_s) +
         "," + number(r.stern_plane_saturated_s) + "," + number(r.propeller_saturated_s) + "\n";
}

std::string toKpiCsv(const std::vector<KpiRow>& rows) {
  std::string out = kpiCsvHeader() + "\n";
  for (const KpiRow& r : rows) {
    out += toKpiCsvLine(r);
  }
  return out;
}

std::vector<KpiRow> parseKpiCsv(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kpiCsvHeader()) {
    throw CampaignError(origin + ":1: not a KPI table (unexpected header)");
  }
  std::vector<KpiRow> rows;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      f.push_back(cell);
    }
    const auto bad = [&](const std::string& why) { return CampaignError(origin + ":" + std::to_string(line_no) + ": " + why); };
    if (rows.size() == kMaxCampaignRuns) {
      throw bad("more than " + std::to_string(kMaxCampaignRuns) + " runs");
    }
    if (f.size() != 20) {
      throw bad("expected 20 fields, got " + std::to_string(f.size()));
    }
    const auto num = [&](const std::string& s) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0') {
        throw bad("not a number: '" + s + "'");
      }
      return v;
    };
    const auto whole = [&](const std::string& s) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || s[0] == '-') {
        throw bad("not a whole number: '" + s + "'");
      }
      return v;
    };
    KpiRow r;
    r.draw.run = static_cast<std::size_t>(whole(f[0]));
    r.draw.seed = whole(f[1]);
    r.draw.north_offset_m = num(f[2]);
    r.draw.east_offset_m = num(f[3]);
    r.draw.depth_offset_m = num(f[4]);
    r.draw.heading_offset_rad = num(f[5]);
    r.draw.current_speed_mps = num(f[6]);
    r.draw.current_direction_rad = num(f[7]);
    r.reached = whole(f[8]) != 0;
    r.status = f[9];
    r.waypoints_reached = static_cast<int>(whole(f[10]));
    r.waypoints_passed = static_cast<int>(whole(f[11]));
    r.worst_miss_m = num(f[12]);
    r.time_s = num(f[13]);
    r.cross_track_rms_m = num(f[14]);
    r.cross_track_max_m = num(f[15]);
    r.final_position_error_m = num(f[16]);
    r.rudder_saturated_s = num(f[17]);
    r.stern_plane_saturated_s = num(f[18]);
    r.propeller_saturated_s = num(f[19]);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace auvlos::sim
