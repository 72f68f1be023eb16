// The auvsim command line: exit code 2 and untouched outputs for every malformed scenario,
// overrides, and a byte-identical log for the same scenario and seed.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "auvlos/sim/log/output_dir.hpp"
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

TEST_CASE("auvsim --performance measures the scenario's own vehicle and only the speeds it can reach", "[auvsim]") {
  // The 2.5 m torpedo hull: three times the REMUS 100's length at the same rpm limit, so its
  // top speed is below 2 m/s (its hull drag grows with the wetted area faster than the thrust)
  // and its full-rudder circle is several times wider (the fin moment grows with the tail arm
  // but the yaw inertia with L^3). The REMUS 100 reaches 2 m/s.
  const Run hull = auvsim(sourceDir() + "/scenarios/three_wp_torpedo_2_5m.yaml --performance");
  INFO(hull.out << hull.err);
  CHECK(hull.exit_code == 0);
  CHECK(hull.out.find("vehicle torpedo\n") != std::string::npos);
  CHECK(hull.out.find("from 1.30 m/s") != std::string::npos);
  CHECK(hull.out.find("from 2.00 m/s") == std::string::npos);
  const Run remus = auvsim(sourceDir() + "/scenarios/three_wp.yaml --performance");
  CHECK(remus.exit_code == 0);
  CHECK(remus.out.find("vehicle remus100\n") != std::string::npos);
  CHECK(remus.out.find("from 2.00 m/s") != std::string::npos);
  CHECK(remus.out != hull.out);
}

// --- hostile input ------------------------------------------------------------------------------

namespace {

/// auvsim started without a shell, in `cwd`: every argument arrives as it is.
Run auvsimArgs(std::vector<std::string> args, const std::string& cwd = "") {
  args.insert(args.begin(), AUVSIM_EXE);
  return sim_test::runArgs(args, "auvsim_cli", cwd);
}

bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::size_t lineCount(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) {
    n += c == '\n' ? 1 : 0;
  }
  return n;
}

}  // namespace

TEST_CASE("a scenario name full of shell syntax reaches no shell and names its folder as written", "[auvsim][hostile]") {
  const std::string dir = freshDir("hostile_name");
  const std::string name = "x'; touch PWNED; echo '$(touch PWNED2)`touch PWNED3`\"; touch PWNED4 #";
  std::ofstream(dir + "/s.yaml") << "name: '" << "x''; touch PWNED; echo ''$(touch PWNED2)`touch PWNED3`\"; touch PWNED4 #"
                                 << "'\nwaypoints: [[0, 0, 5], [60, 0, 5]]\nsim: {t_max_s: 5}\noutputs: {plots: true}\n";
  // With the plot hook on: the name reaches the plot script as one argument, never a shell.
  const Run r = auvsimArgs({dir + "/s.yaml", "--quiet"}, dir);
  CHECK((r.exit_code == 0 || r.exit_code == 1));
  for (const char* pwned : {"PWNED", "PWNED2", "PWNED3", "PWNED4"}) {
    CAPTURE(pwned);
    CHECK_FALSE(exists(dir + "/" + pwned));
    CHECK_FALSE(exists(dir + "/out/" + pwned));
  }
  CHECK(readAll(dir + "/out/" + name + "/log.csv").rfind("t_s,", 0) == 0);
}

TEST_CASE("names and paths that would leave or corrupt the output folder are refused naming the problem",
          "[auvsim][hostile]") {
  const auto [file, fragment] = GENERATE(table<std::string, std::string>({
      {"name_path_separator.yaml", ":2: key 'name': must be usable as a folder name (out/<name>): it contains a path "
                                   "separator '/' at byte 2"},
      {"name_nul.yaml", ":2: key 'name': must not contain a NUL character"},
      {"name_control.yaml", ":2: key 'name': must be usable as a folder name (out/<name>): it contains a control "
                            "character (\\x0A) at byte 4"},
      {"name_invalid_utf8.yaml", ":2: key 'name': the text is not valid UTF-8 (byte 3 is \\xFF)"},
      {"multi_document.yaml", ":4: a second YAML document"},
      {"text_after_end.yaml", ":4: a second YAML document"},
      {"huge_coordinate.yaml", ":2: key 'waypoints[1][0]': must be [-1e+06, 1e+06] (got 1e300)"},
      {"tiny_dt.yaml", ":4: key 'sim.dt_s': must be [0.0001, 1] (got 1e-300)"},
      {"block_value.yaml", ":4: key 'guidance.lookahead_m': must be a number (got 'ten\\nmetres\\n')"},
  }));
  CAPTURE(file);
  const std::string dir = freshDir("refused");
  const Run r = auvsimArgs({sourceDir() + "/tests/scenarios_bad/" + file, "--quiet", "--no-plots"}, dir);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains(file + fragment));
  CHECK(lineCount(r.err) == 1);  // one message, one line
  CHECK_FALSE(exists(dir + "/out"));
  // An output path with a control character is refused before anything is created.
  const Run bad_out = auvsimArgs({sourceDir() + "/scenarios/three_wp.yaml", "--out", dir + "/a\nb", "--quiet"});
  CHECK(bad_out.exit_code == 2);
  CHECK_THAT(bad_out.err, Catch::Matchers::Contains("contains a control character (\\x0A)"));
  CHECK(lineCount(bad_out.err) == 1);
}

TEST_CASE("a scenario path that is a folder missing or too large says what failed", "[auvsim][hostile]") {
  const std::string dir = freshDir("paths");
  const Run folder = auvsimArgs({dir, "--quiet"});
  CHECK(folder.exit_code == 2);
  CHECK_THAT(folder.err, Catch::Matchers::Contains(dir + ": is a folder, not a scenario file"));
  const Run missing = auvsimArgs({dir + "/none.yaml", "--quiet"});
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Matchers::Contains("none.yaml: cannot open the scenario file: No such file"));
  // 8 MB of waypoints: refused by its size before any parsing.
  {
    std::ofstream big(dir + "/big.yaml");
    big << "waypoints:\n";
    const std::string row = "  - [1, 2, 3]\n";
    for (std::size_t bytes = 0; bytes < 8u << 20; bytes += row.size()) {
      big << row;
    }
  }
  const Run big = auvsimArgs({dir + "/big.yaml", "--quiet"});
  CHECK(big.exit_code == 2);
  CHECK_THAT(big.err, Catch::Matchers::Contains("big.yaml: larger than the 256 KiB limit of a scenario file"));
  // Below the size limit, a long list is refused by its length before its items are read.
  {
    std::ofstream many(dir + "/many.yaml");
    many << "waypoints: [";
    for (int i = 0; i < 20000; ++i) {
      many << (i == 0 ? "" : ",") << "[" << i << ",0,5]";
    }
    many << "]\n";
  }
  const Run many = auvsimArgs({dir + "/many.yaml", "--quiet"});
  CHECK(many.exit_code == 2);
  CHECK_THAT(many.err, Catch::Matchers::Contains("many.yaml:1: key 'waypoints': at most 256 waypoints (got 20000)"));
  CHECK_FALSE(exists(dir + "/out"));
}

TEST_CASE("an output folder that is a file is an output error not a mission outcome", "[auvsim][hostile]") {
  const std::string dir = freshDir("file_out");
  std::ofstream(dir + "/taken") << "a file\n";
  const std::string scenario = sourceDir() + "/scenarios/three_wp.yaml";
  for (const std::string& out : {dir + "/taken", dir + "/taken/sub"}) {
    CAPTURE(out);
    const Run r = auvsimArgs({scenario, "--out", out, "--quiet", "--no-plots", "--set", "sim.t_max_s=5"});
    CHECK(r.exit_code == 3);
    CHECK_THAT(r.err, Catch::Matchers::Contains("taken is a file, not a folder"));
  }
  CHECK(readAll(dir + "/taken") == "a file\n");
}

TEST_CASE("a second run into a locked output folder is refused and the first run's files stay whole",
          "[auvsim][hostile]") {
  const std::string dir = freshDir("locked");
  const std::string scenario = sourceDir() + "/scenarios/three_wp.yaml";
  std::ofstream(dir + "/log.csv") << "earlier\n";
  {
    // This test process is the first run: it holds the folder's lock.
    const auvlos::sim::OutputLock first(dir);
    const Run second = auvsimArgs({scenario, "--out", dir, "--quiet", "--no-plots", "--set", "sim.t_max_s=5"});
    CHECK(second.exit_code == 3);
    CHECK_THAT(second.err, Catch::Matchers::Contains("is in use by another run"));
    CHECK(readAll(dir + "/log.csv") == "earlier\n");
  }
  // Two auvsim processes at once: whichever order they run in, the log is one run's, whole.
  const std::vector<std::string> args{AUVSIM_EXE, scenario, "--out", dir, "--quiet", "--no-plots",
                                      "--set", "sim.t_max_s=120"};
  std::vector<pid_t> pids;
  for (int i = 0; i < 2; ++i) {
    std::vector<char*> argv;
    for (const std::string& a : args) {
      argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    REQUIRE(::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) == 0);
    pids.push_back(pid);
  }
  int refused = 0;
  for (const pid_t pid : pids) {
    int status = 0;
    REQUIRE(::waitpid(pid, &status, 0) == pid);
    REQUIRE(WIFEXITED(status));
    const int code = WEXITSTATUS(status);
    CHECK((code == 1 || code == 3));  // 120 s ends at the time limit, or refused
    refused += code == 3 ? 1 : 0;
  }
  CHECK(refused <= 1);
  const std::string log = readAll(dir + "/log.csv");
  REQUIRE(log.rfind("t_s,", 0) == 0);
  CHECK(log.find("t_s,", 1) == std::string::npos);  // one header: rows of one run only
  const Run alone = auvsimArgs({scenario, "--out", dir + "/alone", "--quiet", "--no-plots", "--set", "sim.t_max_s=120"});
  CHECK(alone.exit_code == 1);
  CHECK(log == readAll(dir + "/alone/log.csv"));
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);  // no temporary left
  }
}

TEST_CASE("the summary JSON is valid for names with quotes backslashes and non-ASCII text", "[auvsim][hostile]") {
  const std::string dir = freshDir("json");
  const std::string name = "q\"uote \\back\\slash \u00e9t\u00e9 \u6f5c\u6c34 {\"a\": [1]} <script>";
  nlohmann::json scenario;
  scenario["name"] = name;
  scenario["waypoints"] = {{0, 0, 5}, {60, 0, 5}};
  scenario["sim"] = {{"t_max_s", 5}};
  std::ofstream(dir + "/s.yaml") << scenario.dump();  // JSON is YAML
  const Run r = auvsimArgs({dir + "/s.yaml", "--quiet", "--no-plots"}, dir);
  REQUIRE(r.exit_code == 1);  // 5 s: the time limit
  const std::string text = readAll(dir + "/out/" + name + "/summary.json");
  nlohmann::json summary;
  REQUIRE_NOTHROW(summary = nlohmann::json::parse(text));  // throws on anything but RFC 8259 JSON
  CHECK(summary.at("scenario") == name);
  CHECK(summary.at("status") == "time_limit");
  CHECK(summary.at("capture_time_s").is_null());
  CHECK(summary.at("exit_code") == 1);
}

// --- output switches and signals -----------------------------------------------------------------

TEST_CASE("auvsim --no-csv and --no-summary leave out their file and keep an earlier one as it was", "[auvsim]") {
  const std::string dir = freshDir("switches");
  const std::string scenario = sourceDir() + "/scenarios/three_wp.yaml";
  const std::vector<std::string> quick{"--no-plots", "--set", "sim.t_max_s=20"};
  // --no-csv: the summary is written (and printed), an earlier log.csv is neither replaced nor removed.
  std::filesystem::create_directories(dir + "/a");
  std::ofstream(dir + "/a/log.csv") << "earlier\n";
  std::vector<std::string> args{scenario, "--out", dir + "/a", "--no-csv"};
  args.insert(args.end(), quick.begin(), quick.end());
  const Run no_csv = auvsimArgs(args);
  CHECK(no_csv.exit_code == 1);  // 20 s: the time limit
  CHECK(readAll(dir + "/a/log.csv") == "earlier\n");
  CHECK(nlohmann::json::parse(readAll(dir + "/a/summary.json")).at("status") == "time_limit");
  CHECK_THAT(no_csv.out, Catch::Matchers::Contains("time_limit"));
  // --no-summary: the log is written, an earlier summary.json stays; the summary is still printed.
  std::filesystem::create_directories(dir + "/b");
  std::ofstream(dir + "/b/summary.json") << "earlier\n";
  args = {scenario, "--out", dir + "/b", "--no-summary"};
  args.insert(args.end(), quick.begin(), quick.end());
  const Run no_summary = auvsimArgs(args);
  CHECK(no_summary.exit_code == 1);
  CHECK(readAll(dir + "/b/summary.json") == "earlier\n");
  CHECK(readAll(dir + "/b/log.csv").rfind("t_s,x_m,", 0) == 0);
  CHECK_THAT(no_summary.out, Catch::Matchers::Contains("time_limit"));
  // Both: nothing to write, so no output folder is made at all; the summary is printed.
  args = {scenario, "--out", dir + "/c", "--no-csv", "--no-summary"};
  args.insert(args.end(), quick.begin(), quick.end());
  const Run neither = auvsimArgs(args);
  CHECK(neither.exit_code == 1);
  CHECK_FALSE(std::filesystem::exists(dir + "/c"));
  CHECK_THAT(neither.out, Catch::Matchers::Contains("time_limit"));
}

namespace {

/// auvsim started in the background on a scenario far longer than the test, its output in files.
struct Background {
  pid_t pid{0};
  std::string err_path;
};

Background startAuvsim(const std::vector<std::string>& args, const std::string& err_path) {
  std::vector<std::string> all{AUVSIM_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (const std::string& a : all) {
    argv.push_back(const_cast<char*>(a.c_str()));
  }
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  REQUIRE(::posix_spawn_file_actions_init(&actions) == 0);
  ::posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  ::posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  Background b;
  b.err_path = err_path;
  const int spawned = ::posix_spawn(&b.pid, argv[0], &actions, nullptr, argv.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  REQUIRE(spawned == 0);
  return b;
}

}  // namespace

TEST_CASE("SIGINT and SIGTERM stop a run with exit 1 and write no log or summary", "[auvsim][signal]") {
  // One 1000 km leg at 1.3 m/s: 770,000 s to fly, 3.9e7 ticks of 0.02 s (tens of seconds of CPU
  // at about 1 us a tick), so the run is in its loop when the signal comes. The signal is sent
  // once scenario.json exists (written as the loop starts). Had auvsim not stopped on it, the run
  // would end much later at its time limit (exit 1 too) with a log and a summary, and without
  // the message: the checks below tell the two apart.
  const std::string dir = freshDir("signal");
  std::ofstream(dir + "/long.yaml") << "name: long_leg\nwaypoints: [[0, 0, 5], [1000000, 0, 5]]\n"
                                       "sim: {t_max_s: 800000, log_rate_hz: 1}\n";
  for (const int sig : {SIGINT, SIGTERM}) {
    CAPTURE(sig);
    const std::string out = dir + "/out" + std::to_string(sig);
    std::filesystem::create_directories(out);
    std::ofstream(out + "/log.csv") << "earlier\n";
    std::ofstream(out + "/summary.json") << "earlier\n";
    const Background run = startAuvsim({dir + "/long.yaml", "--out", out, "--quiet"}, dir + "/err.txt");
    int status = 0;
    bool exited = false;
    for (int i = 0; i < 3000 && !std::filesystem::exists(out + "/scenario.json"); ++i) {  // up to 30 s
      if (::waitpid(run.pid, &status, WNOHANG) == run.pid) {
        exited = true;
        break;
      }
      ::usleep(10000);
    }
    REQUIRE_FALSE(exited);
    REQUIRE(std::filesystem::exists(out + "/scenario.json"));
    REQUIRE(::kill(run.pid, sig) == 0);
    REQUIRE(::waitpid(run.pid, &status, 0) == run.pid);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(readAll(run.err_path) == "auvsim: interrupted; no log written\n");
    CHECK(readAll(out + "/log.csv") == "earlier\n");
    CHECK(readAll(out + "/summary.json") == "earlier\n");
    for (const auto& entry : std::filesystem::directory_iterator(out)) {
      CHECK(entry.path().filename().string().find(".tmp") == std::string::npos);  // no temporary left
    }
  }
}
