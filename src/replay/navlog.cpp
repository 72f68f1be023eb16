/// @file
/// Navigation-log reader: header by name with aliases, strict numeric cells.
#include "auvlos/sim/replay/navlog.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <optional>

namespace auvlos::sim {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

/// Index of each quantity in navColumns().
enum Quantity : std::size_t { kTime, kX, kY, kZ, kRoll, kPitch, kHeading, kSurge, kPitchRate, kYawRate, kSway, kCount };

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) {
    return "";
  }
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) {
      return cells;
    }
    start = comma + 1;
  }
}

/// The whole cell as a number (`nan`, `inf` included); nullopt when it is not one.
std::optional<double> parseNumber(const std::string& cell) {
  const char* first = cell.data();
  const char* last = first + cell.size();
  if (first != last && *first == '+') {
    ++first;
  }
  double v = 0.0;
  const auto res = std::from_chars(first, last, v);
  if (first == last || res.ec != std::errc() || res.ptr != last) {
    return std::nullopt;
  }
  return v;
}

[[noreturn]] void fail(const std::string& origin, std::size_t line, const std::string& what) {
  throw NavLogError(origin + ":" + std::to_string(line) + ": " + what);
}

/// Where a quantity is in the file: cell index and unit scale.
struct Located {
  std::size_t cell{0};
  double scale{1.0};
  std::string name;
};

std::vector<std::optional<Located>> locateColumns(const std::vector<std::string>& header,
                                                  const std::string& origin) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (!header[i].empty() && header[i] == header[j]) {
        fail(origin, 1, "column '" + header[i] + "' appears twice");
      }
    }
  }
  std::vector<std::optional<Located>> where(kCount);
  const auto& cols = navColumns();
  // A simulator log carries both the true state (x_m, ...) and the navigation sample the tick
  // was given (nav_x_m, ...): the sample is what a replay must feed, so it is read alone.
  const bool simulator_log = std::find(header.begin(), header.end(), "nav_x_m") != header.end();
  for (std::size_t q = 0; q < cols.size(); ++q) {
    for (const NavColumnName& n : cols[q].names) {
      const bool sample_column = simulator_log && q != kTime;
      if (sample_column && std::string(n.name) != cols[q].quantity) {
        continue;  // a simulator log: the canonical nav_ names only
      }
      const std::string wanted = sample_column ? "nav_" + std::string(n.name) : std::string(n.name);
      for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] != wanted) {
          continue;
        }
        if (where[q]) {
          fail(origin, 1, "columns '" + where[q]->name + "' and '" + header[i] + "' both give " + cols[q].quantity);
        }
        where[q] = Located{i, n.scale, header[i]};
      }
    }
    if (cols[q].required && !where[q]) {
      std::string names;
      for (const NavColumnName& n : cols[q].names) {
        names += (names.empty() ? "" : ", ") + std::string(n.name);
      }
      fail(origin, 1, std::string("missing required column '") + cols[q].quantity + "' (accepted names: " + names + ")");
    }
  }
  return where;
}

}  // namespace

const std::vector<NavColumn>& navColumns() {
  static const std::vector<NavColumn> kColumns{
      {"t_s", true, {{"t_s", 1.0}, {"time", 1.0}, {"time_s", 1.0}, {"t", 1.0}}},
      {"x_m", true, {{"x_m", 1.0}, {"north_m", 1.0}, {"n_m", 1.0}}},
      {"y_m", true, {{"y_m", 1.0}, {"east_m", 1.0}, {"e_m", 1.0}}},
      {"z_m", true, {{"z_m", 1.0}, {"depth_m", 1.0}, {"down_m", 1.0}}},
      {"phi_rad", false, {{"phi_rad", 1.0}, {"roll_rad", 1.0}, {"roll_deg", kDeg}}},
      {"theta_rad", false, {{"theta_rad", 1.0}, {"pitch_rad", 1.0}, {"pitch_deg", kDeg}}},
      {"psi_rad", false, {{"psi_rad", 1.0}, {"heading_rad", 1.0}, {"yaw_rad", 1.0}, {"heading_deg", kDeg},
                          {"yaw_deg", kDeg}}},
      {"u_mps", false, {{"u_mps", 1.0}, {"surge_mps", 1.0}}},
      {"q_radps", false, {{"q_radps", 1.0}, {"pitch_rate_radps", 1.0}, {"q_degps", kDeg}}},
      {"r_radps", false, {{"r_radps", 1.0}, {"yaw_rate_radps", 1.0}, {"r_degps", kDeg}}},
      {"v_mps", false, {{"v_mps", 1.0}, {"sway_mps", 1.0}}},
  };
  return kColumns;
}

std::vector<std::string> NavLog::missingControlInputs() const {
  std::vector<std::string> missing;
  const auto& cols = navColumns();
  const bool has[] = {has_heading, has_pitch, has_surge, has_pitch_rate, has_yaw_rate};
  const Quantity which[] = {kHeading, kPitch, kSurge, kPitchRate, kYawRate};
  for (std::size_t i = 0; i < 5; ++i) {
    if (!has[i]) {
      missing.emplace_back(cols[which[i]].quantity);
    }
  }
  return missing;
}

NavLog parseNavLog(std::istream& in, const std::string& origin) {
  NavLog log;
  log.origin = origin;
  std::string line;
  if (!std::getline(in, line) || trim(line).empty()) {
    fail(origin, 1, "no header line");
  }
  if (line.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    line.erase(0, 3);  // UTF-8 byte-order mark
  }
  const std::vector<std::string> header = splitCells(line);
  const std::vector<std::optional<Located>> where = locateColumns(header, origin);
  log.has_roll = where[kRoll].has_value();
  log.has_pitch = where[kPitch].has_value();
  log.has_heading = where[kHeading].has_value();
  log.has_surge = where[kSurge].has_value();
  log.has_pitch_rate = where[kPitchRate].has_value();
  log.has_yaw_rate = where[kYawRate].has_value();

  std::size_t line_no = 1;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) {
      continue;
    }
    const std::vector<std::string> cells = splitCells(line);
    if (cells.size() != header.size()) {
      fail(origin, line_no,
           "expected " + std::to_string(header.size()) + " cells as in the header, got " + std::to_string(cells.size()));
    }
    double v[kCount] = {};
    for (std::size_t q = 0; q < kCount; ++q) {
      if (!where[q]) {
        continue;
      }
      const std::string& cell = cells[where[q]->cell];
      const std::optional<double> x = parseNumber(cell);
      if (!x) {
        fail(origin, line_no,
             "column '" + where[q]->name + "': " + (cell.empty() ? std::string("empty cell") : "not a number (got '" + cell + "')"));
      }
      v[q] = *x * where[q]->scale;
    }
    NavSample s;
    s.t_s = v[kTime];
    s.nav.pos_ned = Vec3<double>(v[kX], v[kY], v[kZ]);
    s.nav.roll_rad = v[kRoll];
    s.nav.pitch_rad = v[kPitch];
    s.nav.heading_rad = v[kHeading];
    s.nav.surge_mps = v[kSurge];
    s.nav.pitch_rate_radps = v[kPitchRate];
    s.nav.yaw_rate_radps = v[kYawRate];
    s.nav.sway_mps = v[kSway];
    log.rows.push_back(s);
  }
  if (in.bad()) {
    fail(origin, line_no, "read error");
  }
  if (log.rows.empty()) {
    fail(origin, line_no, "no data rows");
  }
  return log;
}

NavLog readNavLog(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw NavLogError(path + ": cannot open the navigation log");
  }
  return parseNavLog(in, path);
}

}  // namespace auvlos::sim
