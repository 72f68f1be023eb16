/// @file
/// auvcampaign: run a scenario N times with seeded variation (docs/campaigns.md), or merge
/// the outputs of shards into the whole campaign.
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <exception>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../common/cli_parse.hpp"
#include "../common/exit_codes.hpp"
#include "../common/plot_script.hpp"
#include "../common/spawn.hpp"
#include "../common/tool_main.hpp"
#include "auvlos/sim/campaign/campaign.hpp"
#include "auvlos/sim/campaign/tracks.hpp"
#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/input_file.hpp"
#include "auvlos/sim/log/output_dir.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace {

namespace sim = auvlos::sim;

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT/SIGTERM: no further runs start
void onSignal(int) { g_stop = 1; }

using Vec3 = auvlos::Vec3<double>;

constexpr const char* kTool = "auvcampaign";
constexpr double kDegToRad = 3.141592653589793238462643383279502884 / 180.0;

const char* const kDescription = R"(Fly SCENARIO N times; run i draws its start offset, start heading and current from
a generator seeded with SplitMix64(seed xor i * 0x9E3779B97F4A7C15), so the results
do not depend on the thread count, the order of runs, or sharding.
Writes <out>/kpi.csv (one row per run), <out>/summary.json (success rate, percentiles),
<out>/campaign.json (what was run: scenario hash, tool version), <out>/scenario.json (the
resolved scenario), <out>/tracks.csv (runs 0..1999, a sample every 5 s), <out>/histograms.png
and the interactive page <out>/view.html. Each run is kept in <out>/kpi.partial.csv as it
finishes; a stopped shard continues with the same command and --resume (docs/slurm.md).
  auvcampaign SCENARIO.yaml --runs N [options]
  auvcampaign merge DIR... --out DIR [--no-plots])";

const char* const kFooter = R"(Numbers are plain decimals: no sign on counts, no spaces. The variation flags
override scenario values and must keep them in the scenario's ranges.
Progress: a bar on stderr when it is a terminal, else a line every 10 % or 10 s.
Threads: default the CPUs this process may run on (affinity mask), at most
SLURM_CPUS_PER_TASK where set.
exit codes (docs/exit-codes.md): 0 the campaign ran (failed runs are results, counted in
kpi.csv and summary.json; with --fail-on-failed-runs a failed run gives 1); 1 interrupted
(SIGINT/SIGTERM: the finished runs are kept, --resume continues); 2 bad input (command
line, scenario, shard folders that do not merge); 3 the output could not be written
(folder not creatable, in use by another run, disk full).
)";

constexpr unsigned long long kMaxThreads = 1024;
constexpr double kMaxOffsetDeg = 360.0;  // heading and direction offsets [deg]

[[noreturn]] void usageError(const std::string& what) { auvlos::apps::usageError(kTool, what); }

struct Options {
  bool merge{false};
  std::vector<std::string> inputs;  // scenario file, or the shard folders of a merge
  std::vector<std::string> overrides;
  sim::CampaignConfig config{};
  unsigned threads{0};
  sim::Shard shard{};
  std::string out_dir;
  bool plots{true};
  bool view{true};
  bool quiet{false};
  bool resume{false};
  bool fail_on_failed_runs{false};
  bool has_current_speed{false};
};

/// A plain decimal: optional sign, digits, optional fraction and exponent; finite.
double number(const std::string& option, const std::string& text) {
  double v = 0.0;
  const char* first = text.data();
  const char* last = first + text.size();
  const auto res = std::from_chars(first, last, v, std::chars_format::general);
  if (text.empty() || res.ec != std::errc() || res.ptr != last || !std::isfinite(v)) {
    usageError(option + ": not a number: '" + text + "'");
  }
  return v;
}

/// Digits only (no sign, no spaces), in [lo, hi].
unsigned long long whole(const std::string& option, const std::string& text, unsigned long long lo,
                         unsigned long long hi) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    usageError(option + ": not a whole number: '" + text + "'");
  }
  unsigned long long v = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), v, 10);
  if (res.ec != std::errc() || v < lo || v > hi) {
    usageError(option + ": must be >= " + std::to_string(lo) + " and <= " + std::to_string(hi) + " (got " + text + ")");
  }
  return v;
}

double range(const std::string& option, const std::string& text, double max) {
  const double v = number(option, text);
  if (v < 0.0 || v > max) {
    char bound[32];
    std::snprintf(bound, sizeof bound, "%g", max);
    usageError(option + ": must be >= 0 and <= " + bound + " (got " + text + ")");
  }
  return v;
}

Options parseArgs(int argc, char** argv) {
  Options o;
  int first = 1;
  if (argc > 1 && std::string(argv[1]) == "merge") {
    o.merge = true;
    first = 2;
  }
  CLI::App app{kDescription, kTool};
  std::string runs;
  std::string seed;
  std::string threads;
  std::string shard;
  std::string position;
  std::string depth;
  std::string heading;
  std::string current_speed;
  std::string current_direction;
  app.add_option("inputs", o.inputs, "SCENARIO.yaml, or the shard folders of a merge")->type_name("FILE|DIR");
  app.add_option("--runs", runs, "number of runs, in [1, 1000000] (required)")->type_name("N");
  app.add_option("--seed", seed, "campaign seed, in [0, 2^64 - 1] (default 1)")->type_name("S");
  app.add_option("--threads", threads,
                 "worker threads, in [1, 1024] (default: the CPUs of the affinity mask, at most SLURM_CPUS_PER_TASK)")
      ->type_name("T");
  app.add_option("--shard", shard, "run only slice K of N (0 <= K < N); merge the slices later")->type_name("K/N");
  app.add_option("--out", o.out_dir, "output folder (default out/campaign_<scenario name>)")->type_name("DIR");
  app.add_option("--set", o.overrides, "scenario override, as in auvsim (repeatable)")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  app.add_option("--position-m", position, "start north/east offsets uniform in [-R, R] (default 10)")->type_name("R");
  app.add_option("--depth-m", depth, "start depth offset uniform in [-R, R] (default 0)")->type_name("R");
  app.add_option("--heading-deg", heading, "start heading offset uniform in [-D, D], D <= 360 (default 30)")
      ->type_name("D");
  app.add_option("--current-speed-mps", current_speed, "current speed uniform in [A, B] (default: the scenario's)")
      ->type_name("A:B");
  app.add_option("--current-direction-deg", current_direction,
                 "current direction offset uniform in [-D, D] around the scenario's, D <= 360 (default 180)")
      ->type_name("D");
  bool no_plots = false;
  bool no_view = false;
  app.add_flag("--no-plots", no_plots, "do not draw the histograms");
  app.add_flag("--no-view", no_view, "do not write the interactive page view.html");
  app.add_flag("--quiet", o.quiet, "no progress and no summary lines");
  app.add_flag("--resume", o.resume,
               "continue the campaign (or shard) in --out: keep its finished runs, fly the others");
  app.add_flag("--fail-on-failed-runs", o.fail_on_failed_runs,
               "exit 1 when any run did not complete (default: 0, failed runs are results)");
  app.footer(kFooter);
  std::vector<std::string> args = auvlos::apps::argsOf(argc, argv, first);
  auvlos::apps::parseOrExit(app, args, kTool);
  o.plots = !no_plots;
  o.view = !no_view;
  auto& v = o.config.variation;
  if (!runs.empty()) {
    o.config.runs = static_cast<std::size_t>(whole("--runs", runs, 1, sim::kMaxCampaignRuns));
  }
  if (!seed.empty()) {
    o.config.seed = whole("--seed", seed, 0, std::numeric_limits<std::uint64_t>::max());
  }
  if (!threads.empty()) {
    o.threads = static_cast<unsigned>(whole("--threads", threads, 1, kMaxThreads));
  }
  if (!shard.empty()) {
    try {
      o.shard = sim::parseShard(shard);
    } catch (const sim::CampaignError& e) {
      usageError(e.what());
    }
  }
  // Offsets are bounded here by the coordinate bound of the loader; the scenario's own
  // ranges are applied to the overridden values once the scenario is known (checkOverrides).
  if (!position.empty()) {
    v.position_m = range("--position-m", position, 1e6);
  }
  if (!depth.empty()) {
    v.depth_m = range("--depth-m", depth, 1e6);
  }
  if (!heading.empty()) {
    v.heading_rad = range("--heading-deg", heading, kMaxOffsetDeg) * kDegToRad;
  }
  if (!current_speed.empty()) {
    const auto colon = current_speed.find(':');
    if (colon == std::string::npos) {
      usageError("--current-speed-mps: expected MIN:MAX, got '" + current_speed + "'");
    }
    v.current_speed_min_mps = range("--current-speed-mps", current_speed.substr(0, colon), 1e9);
    v.current_speed_max_mps = range("--current-speed-mps", current_speed.substr(colon + 1), 1e9);
    if (v.current_speed_min_mps > v.current_speed_max_mps) {
      usageError("--current-speed-mps: MIN must not exceed MAX (got '" + current_speed + "')");
    }
    o.has_current_speed = true;
  }
  if (!current_direction.empty()) {
    v.current_direction_rad = range("--current-direction-deg", current_direction, kMaxOffsetDeg) * kDegToRad;
  }
  for (const std::string& text : o.overrides) {
    if (const std::string problem = sim::utf8Problem(text); !problem.empty()) {
      usageError("--set '" + text + "' " + problem);
    }
  }
  auvlos::apps::requireUsablePath(kTool, "--out", o.out_dir);
  if (o.merge) {
    if (o.inputs.empty()) {
      usageError("merge needs the shard folders");
    }
    if (o.out_dir.empty()) {
      usageError("merge needs --out DIR");
    }
  } else {
    if (o.inputs.size() != 1) {
      usageError(o.inputs.empty() ? "missing SCENARIO.yaml"
                                  : "only one scenario file, got '" + o.inputs[0] + "' and '" + o.inputs[1] + "'");
    }
    if (runs.empty()) {
      usageError("missing --runs N");
    }
  }
  return o;
}

/// Progress on stderr: on a terminal a one-line bar, redrawn at most every 1 %; otherwise
/// (a batch log) a line each time another 10 % of the runs is done or 10 s have passed.
class Progress {
 public:
  Progress(bool quiet, bool terminal) : enabled_(!quiet), terminal_(terminal) {}
  void update(std::size_t done, std::size_t total) {
    if (!enabled_) {
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t percent = total == 0 ? 100 : done * 100 / total;
    if (terminal_) {
      if (percent == last_percent_ && done != total) {
        return;
      }
      last_percent_ = percent;
      constexpr std::size_t kWidth = 40;
      const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu runs %5.1f s", std::string(filled, '#').c_str(),
                   std::string(kWidth - filled, '.').c_str(), done, total, elapsed);
      if (done == total) {
        std::fputc('\n', stderr);
      }
      return;
    }
    const std::size_t decile = percent / 10;
    if (decile == last_decile_ && std::chrono::duration<double>(now - last_line_).count() < 10.0) {
      return;
    }
    last_decile_ = decile;
    last_line_ = now;
    std::fprintf(stderr, "%s: %zu/%zu runs (%zu %%), %.1f s\n", kTool, done, total, percent, elapsed);
  }

 private:
  bool enabled_;
  bool terminal_;
  std::size_t last_percent_{101};  // terminal: percentage last drawn
  std::size_t last_decile_{0};     // batch log: tens of percent last printed
  std::chrono::steady_clock::time_point start_{std::chrono::steady_clock::now()};
  std::chrono::steady_clock::time_point last_line_{start_};
};

/// Print the key figures and return the exit code: 0, or 1 with `fail_on_failed_runs` when
/// a run did not complete.
int report(const std::vector<sim::KpiRow>& rows, const sim::CampaignManifest& m, const std::string& out_dir,
           double wall_s, bool quiet, bool fail_on_failed_runs) {
  const sim::CampaignSummary s = sim::summarise(rows);
  if (!quiet) {
    std::printf("campaign   %s: %zu of %zu runs (shard %zu/%zu), seed %llu\n", m.scenario.c_str(), rows.size(),
                m.config.runs, m.shard.index, m.shard.count, static_cast<unsigned long long>(m.config.seed));
    std::printf("reached    %zu (%.1f %%)\n", s.reached, 100.0 * s.success_rate);
    std::printf("xtrack rms p50 %.3f m, p95 %.3f m; final error p95 %.3f m\n", s.cross_track_rms_m.p50,
                s.cross_track_rms_m.p95, s.final_position_error_m.p95);
    if (wall_s > 0.0) {
      std::printf("wall time  %.2f s (%.1f runs/s)\n", wall_s, static_cast<double>(rows.size()) / wall_s);
    }
    std::printf("outputs    %s/\n", out_dir.c_str());
  }
  return fail_on_failed_runs && s.reached != rows.size() ? sim::kExitMissionFailed : sim::kExitCompleted;
}

void writeText(const std::string& path, const std::string& text) {
  sim::AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

/// The exit code of a failure while a campaign's files are read or written, with its one line:
/// bad input (2) for a campaign or input file that does not fit, 3 for output that cannot be
/// written. Anything else goes on to guardedMain.
int fileFailure(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const sim::CampaignError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitBadInput;
  } catch (const sim::InputFileError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitBadInput;
  } catch (const sim::OutputError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  }
}

// --- tracks (tracks.hpp): tracks.partial.csv as runs finish, tracks.csv in run order ----------

constexpr const char* kTracksFile = "tracks.csv";
constexpr const char* kKeptTracksFile = "tracks.partial.csv";
constexpr std::size_t kMaxTracksBytes = std::size_t{64} * 1024 * 1024;  // 2,000 runs of 201 samples fit

std::vector<std::size_t> runsOf(const std::vector<sim::KpiRow>& rows) {
  std::vector<std::size_t> runs;
  runs.reserve(rows.size());
  for (const sim::KpiRow& r : rows) {
    runs.push_back(r.draw.run);
  }
  return runs;
}

/// The tracks file `path` grouped by run, the runs of `rows` only; none when there is no file.
std::map<std::size_t, std::string> tracksOf(const std::string& path, const std::vector<sim::KpiRow>& rows) {
  if (!std::filesystem::exists(path)) {
    return {};
  }
  return sim::groupTrackLines(sim::readInputFile(path, kMaxTracksBytes, "tracks"), path, runsOf(rows));
}

/// Write the tracks of the runs in `rows`, in run order, as DIR/tracks.csv.
void writeTracks(const std::string& dir, const std::map<std::size_t, std::string>& tracks) {
  sim::AtomicFile f(dir + "/" + kTracksFile);
  f.stream() << sim::trackCsvHeader() << "\n";
  for (const auto& run : tracks) {
    f.stream() << run.second;
  }
  f.commit();
}

/// The merged campaign's tracks: every shard's tracks.csv, each run's once. False (and no
/// file) when a shard has none.
bool mergeTracks(const std::vector<std::string>& dirs, const std::vector<sim::KpiRow>& rows, const std::string& out) {
  std::map<std::size_t, std::string> all;
  for (const std::string& d : dirs) {
    const std::string path = d + "/" + kTracksFile;
    if (!std::filesystem::exists(path)) {
      return false;
    }
    for (auto& run : tracksOf(path, rows)) {
      if (!all.emplace(run.first, std::move(run.second)).second) {
        throw sim::CampaignError(path + ": the track of run " + std::to_string(run.first) + " is in two shards");
      }
    }
  }
  writeTracks(out, all);
  return true;
}

/// DIR/scenario.json: the resolved scenario (its path the waypoints; a planner's runs plan
/// their own), for the campaign's page.
void writeResolved(const std::string& dir, const sim::Scenario& scenario) {
  std::vector<Vec3> path;
  for (const auto& w : scenario.waypoints) {
    path.push_back(w.pos_ned_m);
  }
  sim::AtomicFile f(dir + "/scenario.json");
  f.stream() << sim::resolvedScenarioJson(scenario, path);
  f.commit();
}

int runMerge(const Options& o) {
  std::pair<sim::CampaignManifest, std::vector<sim::KpiRow>> merged;
  try {
    merged = sim::mergeShards(o.inputs);
  } catch (const sim::CampaignError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitBadInput;
  }
  try {
    const sim::OutputLock lock(o.out_dir);
    sim::writeCampaign(o.out_dir, merged.first, merged.second, true);
    if (!mergeTracks(o.inputs, merged.second, o.out_dir) && !o.quiet) {
      std::printf("tracks     none (a shard has no %s)\n", kTracksFile);
    }
    const std::string resolved = o.inputs[0] + "/scenario.json";
    if (std::filesystem::exists(resolved)) {  // the same in every shard (the manifests' hashes agree)
      writeText(o.out_dir + "/scenario.json", sim::readInputFile(resolved, kMaxTracksBytes, "resolved scenario"));
    }
    if (o.plots) {
      auvlos::apps::runPlotScript(kTool, "plot_campaign.py", o.out_dir, o.quiet, "the tables are");
    }
    if (o.view) {
      auvlos::apps::runViewScript(kTool, o.out_dir, o.quiet, "the tables are");
    }
  } catch (...) {
    return fileFailure(std::current_exception());
  }
  return report(merged.second, merged.first, o.out_dir, 0.0, o.quiet, o.fail_on_failed_runs);
}

/// "x" of a number for a --set override (round-trip digits).
std::string overrideNumber(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// The scenario values the variation flags can reach, put through the loader: a flag that
/// takes a value out of the scenario's range is refused with the loader's message.
void checkOverrides(const Options& o, const sim::Scenario& base) {
  const sim::CampaignVariation& v = o.config.variation;
  const Vec3 p = base.initial.pos_ned_m;
  const double heading_deg = base.initial.heading_rad / kDegToRad;
  const double direction_deg = base.current.mean_direction_rad / kDegToRad;
  for (const double sign : {1.0, -1.0}) {
    std::vector<std::string> extreme = o.overrides;
    const double z = sign > 0 ? p.z() + v.depth_m : std::max(0.0, p.z() - v.depth_m);
    extreme.push_back("initial.position_ned_m=[" + overrideNumber(p.x() + sign * v.position_m) + ", " +
                      overrideNumber(p.y() + sign * v.position_m) + ", " + overrideNumber(z) + "]");
    extreme.push_back("initial.heading_deg=" + overrideNumber(heading_deg + sign * v.heading_rad / kDegToRad));
    extreme.push_back("current.direction_deg=" +
                      overrideNumber(direction_deg + sign * v.current_direction_rad / kDegToRad));
    if (o.has_current_speed) {
      extreme.push_back("current.speed_mps=" +
                        overrideNumber(sign > 0 ? v.current_speed_max_mps : v.current_speed_min_mps));
    }
    try {
      (void)sim::loadScenario(o.inputs[0], extreme);
    } catch (const sim::ScenarioError& e) {
      throw sim::CampaignError(std::string("a variation flag takes the scenario out of its ranges: ") + e.what());
    }
  }
}

/// The rows kept as runs finish, in the output folder until the campaign is complete.
constexpr const char* kKeptFile = "kpi.partial.csv";

/// With --resume, the runs the folder already holds (kept rows, or the whole table of a
/// finished shard), after checking that its campaign.json describes this very campaign.
std::vector<sim::KpiRow> keptRows(const Options& o, const sim::CampaignManifest& m, const std::string& out_dir) {
  if (!o.resume) {
    return {};
  }
  const std::string manifest = out_dir + "/campaign.json";
  if (!std::filesystem::exists(manifest)) {
    return {};  // nothing flown yet
  }
  const sim::CampaignManifest there = sim::readManifest(manifest);
  if (sim::toJson(there) != sim::toJson(m)) {
    throw sim::CampaignError("--resume: " + manifest + " is another campaign or shard (scenario hash " +
                             there.scenario_hash + ", shard " + std::to_string(there.shard.index) + "/" +
                             std::to_string(there.shard.count) + "); give the same command as before");
  }
  for (const std::string name : {kKeptFile, "kpi.csv"}) {
    const std::string path = out_dir + "/" + name;
    if (std::filesystem::exists(path)) {
      return sim::parseKeptRows(sim::readInputFile(path, std::size_t{512} * 1024 * 1024, "kept runs"), path,
                                m.config, m.shard);
    }
  }
  return {};
}

/// kpi.partial.csv, started anew with the header and the rows kept so far.
std::ofstream openKept(const std::string& path, const std::vector<sim::KpiRow>& done) {
  std::ofstream f(path, std::ios::trunc);
  f << sim::kpiCsvHeader() << "\n";
  for (const sim::KpiRow& r : done) {
    f << sim::toKpiCsvLine(r);
  }
  f.flush();
  if (!f) {
    throw sim::OutputError("cannot write " + path);
  }
  return f;
}

int runCampaign(const Options& o) {
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(o.inputs[0], o.overrides);
    checkOverrides(o, scenario);
  } catch (const sim::ScenarioError& e) {
    sim::printError("", e.what());
    return sim::kExitBadInput;
  } catch (const sim::CampaignError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitBadInput;
  }
  const sim::CampaignManifest manifest = sim::manifestOf(scenario, o.config, o.overrides, o.shard);
  const std::string out_dir = o.out_dir.empty() ? "out/campaign_" + scenario.name : o.out_dir;
  std::unique_ptr<sim::OutputLock> lock;
  try {
    lock = std::make_unique<sim::OutputLock>(out_dir);
  } catch (const sim::OutputError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  }

  sim::CampaignRunOptions run;
  std::ofstream kept;         // kpi.partial.csv: each row as its run finishes
  std::ofstream kept_tracks;  // tracks.partial.csv: each track as its run finishes, before its row
  try {
    run.done = keptRows(o, manifest, out_dir);
    // The tracks of the runs kept (a resume): those of the other runs go, they are flown again.
    std::map<std::size_t, std::string> tracks = tracksOf(out_dir + "/" + kKeptTracksFile, run.done);
    if (tracks.empty()) {
      tracks = tracksOf(out_dir + "/" + kTracksFile, run.done);
    }
    writeText(out_dir + "/campaign.json", sim::toJson(manifest));
    writeResolved(out_dir, scenario);
    kept = openKept(out_dir + "/" + kKeptFile, run.done);
    kept_tracks.open(out_dir + "/" + kKeptTracksFile, std::ios::trunc);
    kept_tracks << sim::trackCsvHeader() << "\n";
    for (const auto& t : tracks) {
      kept_tracks << t.second;
    }
    kept_tracks.flush();
    if (!kept_tracks) {
      throw sim::OutputError("cannot write " + out_dir + "/" + kKeptTracksFile);
    }
  } catch (...) {
    return fileFailure(std::current_exception());
  }

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  Progress progress(o.quiet, ::isatty(STDERR_FILENO) != 0);
  run.threads = o.threads;
  run.shard = o.shard;
  run.stop = &g_stop;
  run.progress = [&progress](std::size_t done, std::size_t total) { progress.update(done, total); };
  run.on_row = [&kept](const sim::KpiRow& row) { kept << sim::toKpiCsvLine(row) << std::flush; };
  run.on_track = [&kept_tracks](std::size_t r, const std::vector<sim::TrackSample>& track) {
    kept_tracks << sim::toTrackCsvLines(r, track) << std::flush;
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<sim::KpiRow> rows;
  try {
    rows = sim::runCampaign(scenario, o.config, run);
  } catch (const sim::CampaignError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitBadInput;
  } catch (const std::invalid_argument& e) {
    sim::printError(kTool, std::string("a run was refused: ") + e.what());
    return sim::kExitBadInput;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const sim::RunRange range = sim::shardRange(o.config.runs, o.shard);
  const bool whole = o.shard.count == 1;
  if (!kept || !kept_tracks) {
    sim::printError(kTool, "could not keep the finished runs in " + out_dir + "/" + (kept ? kKeptTracksFile : kKeptFile));
    return sim::kExitOutputError;
  }
  kept.close();
  kept_tracks.close();
  if (rows.size() != range.end - range.begin) {
    sim::printError(kTool, "interrupted: the finished runs are kept in " + out_dir + "/" + kKeptFile +
                               "; the same command with --resume flies the others");
    return sim::kExitMissionFailed;
  }
  try {
    sim::writeCampaign(out_dir, manifest, rows, whole);
    writeTracks(out_dir, tracksOf(out_dir + "/" + kKeptTracksFile, rows));
    std::filesystem::remove(out_dir + "/" + kKeptFile);
    std::filesystem::remove(out_dir + "/" + kKeptTracksFile);
  } catch (const sim::CampaignError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  } catch (const sim::InputFileError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  } catch (const std::filesystem::filesystem_error& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  } catch (const sim::OutputError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  }
  if (whole && o.plots) {
    auvlos::apps::runPlotScript(kTool, "plot_campaign.py", out_dir, o.quiet, "the tables are");
  }
  if (whole && o.view) {
    auvlos::apps::runViewScript(kTool, out_dir, o.quiet, "the tables are");
  }
  if (!o.quiet) {
    std::printf("threads    %u\n", o.threads != 0 ? o.threads : sim::defaultThreads());
  }
  return report(rows, manifest, out_dir, wall_s, o.quiet, o.fail_on_failed_runs);
}

}  // namespace

int main(int argc, char** argv) {
  return sim::guardedMain(kTool, [&] {
    const Options o = parseArgs(argc, argv);
    return o.merge ? runMerge(o) : runCampaign(o);
  });
}
