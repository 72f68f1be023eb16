// The auvsim command line: exit code 2 and untouched outputs for every malformed scenario,
// overrides, and a byte-identical log for the same scenario and seed.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "sim/sim_test_support.hpp"

#ifndef AUVSIM_EXE
#error "AUVSIM_EXE (path of the built auvsim) is set by tests/sim_scenarios/CMakeLists.txt"
#endif

using sim_test::readAll;
using sim_test::sourceDir;
using Run = sim_test::CommandRun;

namespace {

Run auvsim(const std::string& args) {
  return sim_test::runCaptured(std::string(AUVSIM_EXE) + " " + args + " --quiet --no-plots", "auvsim_cli");
}

std::string freshDir(const char* stem) { return sim_test::freshDir(std::string("auvsim_cli_") + stem); }

}  // namespace

TEST_CASE("every malformed scenario exits with code 2 and leaves the earlier outputs untouched", "[auvsim]") {
  const auto [file, fragment] = GENERATE(table<std::string, std::string>({
      {"unknown_key.yaml", ":5: key 'guidance.lookahed_m': unknown key"},
      {"out_of_range.yaml", ":5: key 'guidance.lookahead_m': must be > 0 (got -3)"},
      {"degenerate_segment.yaml", ":5: key 'waypoints[2]': degenerate segment"},
      {"acceptance_radius.yaml", ":8: key 'guidance.acceptance_radius_m': must be shorter than every segment"},
      {"syntax_error.yaml", ":3: YAML syntax error"},
      {"no_path.yaml", ":1: key 'waypoints': missing required value"},
      {"lqr_not_converged.yaml", ":6: key 'control.heading.lqr': rejected by the LQR heading controller"},
      {"too_many_waypoints.yaml", ":2: key 'waypoints': at most 256 waypoints"},
  }));
  CAPTURE(file);
  const std::string out = freshDir("bad");
  {
    std::ofstream(out + "/log.csv") << "earlier\n";
  }
  const Run r = auvsim(sourceDir() + "/tests/scenarios_bad/" + file + " --out " + out);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains(file + fragment));
  CHECK(readAll(out + "/log.csv") == "earlier\n");
  CHECK_FALSE(std::ifstream(out + "/summary.json").good());
  CHECK_FALSE(std::ifstream(out + "/log.csv.tmp").good());
}

TEST_CASE("a bad override exits with code 2 naming the key", "[auvsim]") {
  const std::string out = freshDir("override");
  const std::string scenario = sourceDir() + "/scenarios/three_wp.yaml --out " + out + "/x";
  const Run unknown = auvsim(scenario + " --set guidance.nope=1");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Matchers::Contains("key 'guidance.nope': unknown key"));
  const Run range = auvsim(scenario + " --set guidance.lookahead_m=-3");
  CHECK(range.exit_code == 2);
  CHECK_THAT(range.err, Catch::Matchers::Contains("key 'guidance.lookahead_m': must be > 0 (got -3)"));
  CHECK_FALSE(std::ifstream(out + "/x/log.csv").good());
  CHECK(auvsim("--no-such-option").exit_code == 2);
  CHECK(auvsim("").exit_code == 2);
}

TEST_CASE("the same scenario and seed give a byte-identical log", "[auvsim]") {
  const std::string out = freshDir("same");
  const std::string base = sourceDir() + "/scenarios/cross_current_alos.yaml --set sim.t_max_s=60 "
                           "--set current.variation.speed_stddev_mps=0.05 --set sim.seed=7";
  REQUIRE(auvsim(base + " --out " + out + "/a").exit_code == 1);  // time limit before the end
  REQUIRE(auvsim(base + " --out " + out + "/b").exit_code == 1);
  const std::string a = readAll(out + "/a/log.csv");
  CHECK(a.size() > 10000);
  CHECK(a == readAll(out + "/b/log.csv"));
  // Another seed changes the varying current, hence the log.
  REQUIRE(auvsim(base + " --set sim.seed=8 --out " + out + "/c").exit_code == 1);
  CHECK(a != readAll(out + "/c/log.csv"));
}

TEST_CASE("a completed mission exits with 0 and writes both outputs", "[auvsim]") {
  const std::string out = freshDir("ok");
  const Run r = auvsim(sourceDir() + "/scenarios/three_wp.yaml --out " + out);
  CHECK(r.exit_code == 0);
  CHECK(readAll(out + "/log.csv").rfind("t_s,x_m,y_m,z_m,", 0) == 0);
  CHECK(readAll(out + "/summary.json").find("\"status\": \"completed\"") != std::string::npos);
}
