// auvcampaign's variation options end to end: the command line sets the range of each run's
// draw, the draw reaches the run, and kpi.csv reports both (the draws themselves and their
// application are tested in tests/sim/campaign; the bad-input cases in tests/campaign).
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "sim/sim_test_support.hpp"

#ifndef AUVCAMPAIGN_EXE
#error "AUVCAMPAIGN_EXE (path of the built auvcampaign) is set by tests/sim_scenarios/CMakeLists.txt"
#endif

namespace {

/// kpi.csv as one map of column name to value per row (numbers only; text columns as NaN).
std::vector<std::map<std::string, double>> readKpi(const std::string& path) {
  std::istringstream in(sim_test::readAll(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) {
    names.push_back(name);
  }
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::map<std::string, double> row;
    std::size_t k = 0;
    for (std::string field; std::getline(fields, field, ',') && k < names.size(); ++k) {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      row[names[k]] = end != field.c_str() && *end == '\0' ? v : std::nan("");
    }
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST_CASE("auvcampaign --depth-m and --current-direction-deg bound each run's draw and reach the run",
          "[auvcampaign]") {
  // 20 runs of one control tick (sim.t_max_s = dt = 0.02 s) from 10 m depth towards a waypoint
  // 30 m straight below, only the depth and the current direction drawn: --depth-m 3 draws the
  // start depth offset in [-3, 3] m, --current-direction-deg 45 the direction in [-45, 45] deg
  // around the scenario's (0: no current given, so north) at the fixed speed 0.2 m/s. Each run
  // ends one tick after its start, so its final error is the distance from its drawn start to
  // the waypoint, 30 - offset, up to the tick's motion (1.3 m/s of speed and 0.2 m/s of current
  // for 0.02 s: 0.03 m). Uniform draws over the whole range: 20 of them spread over more than
  // half of it (all within one half: probability 2 x 0.5^20, for any seed).
  const std::string dir = sim_test::freshDir("auvcampaign_variation");
  const sim_test::CommandRun r = sim_test::runArgs(
      {AUVCAMPAIGN_EXE, sim_test::sourceDir() + "/scenarios/three_wp.yaml", "--runs", "20", "--seed", "3",
       "--threads", "1", "--position-m", "0", "--heading-deg", "0", "--depth-m", "3", "--current-direction-deg", "45",
       "--current-speed-mps", "0.2:0.2", "--set", "initial.position_ned_m=[0, 0, 10]", "--set",
       "waypoints=[[0, 0, 10], [0, 0, 40]]", "--set", "sim.t_max_s=0.02", "--no-plots", "--quiet", "--out",
       dir + "/c"},
      "auvcampaign_variation");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);  // every run ends at its time limit: results, the campaign ran
  const auto rows = readKpi(dir + "/c/kpi.csv");
  REQUIRE(rows.size() == 20);
  constexpr double kDir45 = 45.0 * 3.14159265358979323846 / 180.0;
  double depth_min = 1e9;
  double depth_max = -1e9;
  double dir_min = 1e9;
  double dir_max = -1e9;
  for (const auto& row : rows) {
    const double depth = row.at("depth_offset_m");
    const double direction = row.at("current_direction_rad");
    CAPTURE(row.at("run"), depth, direction);
    CHECK(std::fabs(depth) <= 3.0);
    CHECK(std::fabs(direction) <= kDir45 + 1e-8);
    CHECK(row.at("north_offset_m") == 0.0);
    CHECK(row.at("east_offset_m") == 0.0);
    CHECK(row.at("heading_offset_rad") == 0.0);
    CHECK(row.at("current_speed_mps") == 0.2);
    CHECK(std::fabs(row.at("final_position_error_m") - (30.0 - depth)) < 0.03);
    depth_min = std::min(depth_min, depth);
    depth_max = std::max(depth_max, depth);
    dir_min = std::min(dir_min, direction);
    dir_max = std::max(dir_max, direction);
  }
  CHECK(depth_max - depth_min > 3.0);
  CHECK(dir_max - dir_min > kDir45);
}
