// The auvreplay command line: exit code 2, one message and untouched outputs for malformed
// navigation logs; the simulator's own log.csv replayed end to end.
#include <catch2/catch.hpp>

#ifdef AUVREPLAY_EXE  // set by apps/replay/CMakeLists.txt when the apps are built

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "sim/sim_test_support.hpp"

using sim_test::readAll;
using sim_test::sourceDir;
using Run = sim_test::CommandRun;

namespace {

Run auvreplay(const std::string& args) {
  return sim_test::runCaptured(std::string(AUVREPLAY_EXE) + " " + args, "auvreplay_cli");
}

std::string freshDir(const char* stem) { return sim_test::freshDir(std::string("auvreplay_cli_") + stem); }

std::size_t lineCount(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) {
    n += c == '\n' ? 1 : 0;
  }
  return n;
}

/// The header names of a CSV text.
std::string headerOf(const std::string& text) { return text.substr(0, text.find('\n')); }

std::vector<std::string> cellsOf(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    cells.push_back(cell);
  }
  return cells;
}

/// Every cell of the column `name` of a CSV text, by header name.
std::vector<std::string> columnOf(const std::string& text, const std::string& name) {
  std::stringstream ss(text);
  std::string line;
  std::getline(ss, line);
  const std::vector<std::string> header = cellsOf(line);
  const auto at = static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  REQUIRE(at < header.size());
  std::vector<std::string> column;
  while (std::getline(ss, line)) {
    column.push_back(cellsOf(line).at(at));
  }
  return column;
}

}  // namespace

TEST_CASE("a malformed navigation log exits with code 2 naming file line and column and writes nothing", "[replay]") {
  const auto [content, fragment] = GENERATE(table<std::string, std::string>({
      {"t_s,x_m,y_m\n0,0,0\n", ":1: missing required column 'z_m' (accepted names: z_m, depth_m, down_m)"},
      {"t_s,x_m,y_m,z_m\n0,0,0,5\n0.1,1,zero,5\n", ":3: column 'y_m': not a number (got 'zero')"},
      {"t_s,x_m,y_m,z_m\n0,0,0,5\n0.1,1,0\n", ":3: expected 4 cells as in the header, got 3"},
  }));
  const std::string dir = freshDir("bad");
  const std::string nav = dir + "/nav.csv";
  std::ofstream(nav) << content;
  std::ofstream(dir + "/replay.csv") << "earlier\n";
  const Run r = auvreplay(sourceDir() + "/scenarios/three_wp.yaml " + nav + " --out " + dir + "/replay.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "auvreplay: " + nav + fragment + "\n");
  CHECK(readAll(dir + "/replay.csv") == "earlier\n");
  CHECK_FALSE(std::ifstream(dir + "/replay.csv.tmp").good());
}

TEST_CASE("a missing navigation log or a planner scenario exits with code 2", "[replay]") {
  const std::string dir = freshDir("missing");
  Run r = auvreplay(sourceDir() + "/scenarios/three_wp.yaml " + dir + "/none.csv --out " + dir + "/replay.csv");
  CHECK(r.exit_code == 2);
  CHECK(r.err == "auvreplay: " + dir + "/none.csv: cannot open the navigation log\n");
  CHECK_FALSE(std::ifstream(dir + "/replay.csv").good());
  std::ofstream(dir + "/nav.csv") << "t_s,x_m,y_m,z_m\n0,0,0,5\n";
  r = auvreplay(sourceDir() + "/scenarios/obstacles_planner.yaml " + dir + "/nav.csv --out " + dir + "/replay.csv");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("replay needs a 'waypoints:' or 'path_field:' scenario"));
  CHECK_FALSE(std::ifstream(dir + "/replay.csv").good());
  r = auvreplay(sourceDir() + "/scenarios/three_wp.yaml " + dir + "/nav.csv --set guidance.lookahed_m=3");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("guidance.lookahed_m"));
  r = auvreplay(dir + "/nav.csv");
  CHECK(r.exit_code == 2);
}

TEST_CASE("the simulator's log.csv replays end to end with commands and the same segments", "[replay]") {
  using namespace auvlos::sim;
  const std::string dir = freshDir("good");
  // Plain LOS logged every tick: the printed positions carry 9 significant digits, so the
  // replay's printed psi_d may differ in its last digits (bounded in test_replay_sim.cpp);
  // segment, status and speed are exact.
  const std::vector<std::string> sets{"sim.t_max_s=20", "sim.log_rate_hz=50"};
  const Scenario s = loadScenario(sourceDir() + "/scenarios/three_wp.yaml", sets);
  {
    class Logging : public Observer {
     public:
      explicit Logging(const std::string& p) : log_(p) {}
      void onSample(const TickSample& smp) override { log_.write(smp); }
      void onFinish(const RunResult&) override { log_.commit(); }

     private:
      CsvLog log_;
    } logging(dir + "/log.csv");
    runScenario(s, logging);
  }
  const Run r = auvreplay(sourceDir() + "/scenarios/three_wp.yaml " + dir + "/log.csv --set sim.t_max_s=20 --out " +
                          dir + "/replay.csv");
  CHECK(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK_THAT(r.out, Catch::Matchers::Contains("1001 rows"));
  const std::string replay = readAll(dir + "/replay.csv");
  CHECK(headerOf(replay) ==
        "t_s,psi_d_rad,theta_d_rad,u_d_mps,segment,x_e_m,y_e_m,z_e_m,V_e_m2,switched,finished,status,"
        "delta_r_cmd_rad,delta_s_cmd_rad,n_cmd_rpm,command_status");
  CHECK(lineCount(replay) == 1 + 1001);
  const std::string log = readAll(dir + "/log.csv");
  for (const char* exact : {"segment", "status", "u_d_mps"}) {
    CAPTURE(exact);
    CHECK(columnOf(replay, exact) == columnOf(log, exact));
  }
  CHECK(columnOf(replay, "t_s") == columnOf(log, "t_s"));
  const std::vector<std::string> command_status = columnOf(replay, "command_status");
  CHECK(std::count(command_status.begin(), command_status.end(), "ok") == 1001);

  // Without attitude columns: guidance only, to standard output.
  std::ofstream(dir + "/pos.csv") << "time,north_m,east_m,depth_m\n0,0,0,5\n0.02,0.026,0,5\n";
  const Run g = auvreplay(sourceDir() + "/scenarios/three_wp.yaml " + dir + "/pos.csv --quiet");
  CHECK(g.exit_code == 0);
  CHECK(g.err.empty());
  CHECK(g.out ==
        "t_s,psi_d_rad,theta_d_rad,u_d_mps,segment,x_e_m,y_e_m,z_e_m,V_e_m2,switched,finished,status\n"
        "0,0,0,1.3,0,0,0,0,0,0,0,ok\n"
        "0.02,0,0,1.3,0,0.026,0,0,0,0,0,ok\n");
}

#endif  // AUVREPLAY_EXE
