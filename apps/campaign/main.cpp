/// @file
/// auvcampaign: run a scenario N times with seeded variation (docs/campaigns.md), or merge
/// the outputs of shards into the whole campaign.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "auvlos/sim/campaign/campaign.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace {

namespace sim = auvlos::sim;

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT/SIGTERM: no further runs start
void onSignal(int) { g_stop = 1; }

constexpr int kExitBadInput = 2;
constexpr double kDegToRad = 3.141592653589793238462643383279502884 / 180.0;

const char* const kHelp = R"(usage: auvcampaign SCENARIO.yaml --runs N [options]
       auvcampaign merge DIR... --out DIR [--no-plots]

Fly SCENARIO N times; run i draws its start offset, start heading and current from
a generator seeded with SplitMix64(seed xor i * 0x9E3779B97F4A7C15), so the results
do not depend on the thread count, the order of runs, or sharding.
Writes <out>/kpi.csv (one row per run), <out>/summary.json (success rate, percentiles),
<out>/campaign.json (what was run) and <out>/histograms.png.

options:
  --runs N                   number of runs (>= 1, required)
  --seed S                   campaign seed (default 1)
  --threads T                worker threads (default: all cores)
  --shard K/N                run only slice K of N (0 <= K < N); merge the slices later
  --out DIR                  output folder (default out/campaign_<scenario name>)
  --set KEY=VALUE            scenario override, as in auvsim (repeatable)
  --position-m R             start north/east offsets uniform in [-R, R] (default 10)
  --depth-m R                start depth offset uniform in [-R, R] (default 0)
  --heading-deg D            start heading offset uniform in [-D, D] (default 30)
  --current-speed-mps A:B    current speed uniform in [A, B] (default: the scenario's)
  --current-direction-deg D  current direction offset uniform in [-D, D] around the
                             scenario's (default 180)
  --no-plots                 do not draw the histograms
  --quiet                    no progress bar and no summary lines
  --help                     this text

A progress bar is drawn on stderr when it is a terminal.
exit codes: 0 every run completed; 1 some run failed or the campaign was interrupted;
2 bad input (command line, scenario, shard folders).
)";

[[noreturn]] void usageError(const std::string& what) {
  std::cerr << "auvcampaign: " << what << " (see --help)\n";
  std::exit(kExitBadInput);
}

struct Options {
  bool merge{false};
  std::vector<std::string> inputs;  // scenario file, or the shard folders of a merge
  std::vector<std::string> overrides;
  sim::CampaignConfig config{};
  bool has_runs{false};
  unsigned threads{0};
  sim::Shard shard{};
  std::string out_dir;
  bool plots{true};
  bool quiet{false};
};

double number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) {
    usageError(option + ": not a number: '" + text + "'");
  }
  return v;
}

unsigned long long whole(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || text[0] == '-') {
    usageError(option + ": not a whole number: '" + text + "'");
  }
  return v;
}

double range(const std::string& option, const std::string& text) {
  const double v = number(option, text);
  if (v < 0.0) {
    usageError(option + ": must be >= 0 (got " + text + ")");
  }
  return v;
}

Options parseArgs(int argc, char** argv) {
  Options o;
  int i = 1;
  if (argc > 1 && std::string(argv[1]) == "merge") {
    o.merge = true;
    i = 2;
  }
  for (; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        usageError(a + " needs a value");
      }
      return argv[++i];
    };
    auto& v = o.config.variation;
    if (a == "--help" || a == "-h") {
      std::cout << kHelp;
      std::exit(0);
    } else if (a == "--runs") {
      o.config.runs = static_cast<std::size_t>(whole(a, value()));
      o.has_runs = true;
      if (o.config.runs == 0) {
        usageError("--runs: must be >= 1 (got 0)");
      }
    } else if (a == "--seed") {
      o.config.seed = whole(a, value());
    } else if (a == "--threads") {
      o.threads = static_cast<unsigned>(whole(a, value()));
      if (o.threads == 0) {
        usageError("--threads: must be >= 1 (got 0)");
      }
    } else if (a == "--shard") {
      try {
        o.shard = sim::parseShard(value());
      } catch (const sim::CampaignError& e) {
        usageError(e.what());
      }
    } else if (a == "--out") {
      o.out_dir = value();
    } else if (a == "--set") {
      o.overrides.push_back(value());
    } else if (a == "--position-m") {
      v.position_m = range(a, value());
    } else if (a == "--depth-m") {
      v.depth_m = range(a, value());
    } else if (a == "--heading-deg") {
      v.heading_rad = range(a, value()) * kDegToRad;
    } else if (a == "--current-speed-mps") {
      const std::string s = value();
      const auto colon = s.find(':');
      if (colon == std::string::npos) {
        usageError(a + ": expected MIN:MAX, got '" + s + "'");
      }
      v.current_speed_min_mps = range(a, s.substr(0, colon));
      v.current_speed_max_mps = range(a, s.substr(colon + 1));
      if (v.current_speed_min_mps > v.current_speed_max_mps) {
        usageError(a + ": MIN must not exceed MAX (got '" + s + "')");
      }
    } else if (a == "--current-direction-deg") {
      v.current_direction_rad = range(a, value()) * kDegToRad;
    } else if (a == "--no-plots") {
      o.plots = false;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      usageError("unknown option '" + a + "'");
    } else {
      o.inputs.push_back(a);
    }
  }
  if (o.merge) {
    if (o.inputs.empty()) {
      usageError("merge needs the shard folders");
    }
    if (o.out_dir.empty()) {
      usageError("merge needs --out DIR");
    }
  } else {
    if (o.inputs.size() != 1) {
      usageError(o.inputs.empty() ? "missing SCENARIO.yaml" : "only one scenario file, got '" + o.inputs[0] +
                                                                 "' and '" + o.inputs[1] + "'");
    }
    if (!o.has_runs) {
      usageError("missing --runs N");
    }
  }
  return o;
}

/// A one-line progress bar on stderr, redrawn at most every 1 %.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled) {}
  void update(std::size_t done, std::size_t total) {
    const std::size_t percent = total == 0 ? 100 : done * 100 / total;
    if (!enabled_ || (percent == last_percent_ && done != total)) {
      return;
    }
    last_percent_ = percent;
    constexpr std::size_t kWidth = 40;
    const std::size_t filled = total == 0 ? kWidth : done * kWidth / total;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "\r[%s%s] %zu/%zu runs %5.1f s", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, '.').c_str(), done, total, elapsed);
    if (done == total) {
      std::fputc('\n', stderr);
    }
  }

 private:
  bool enabled_;                   // stderr is a terminal and not --quiet
  std::size_t last_percent_{101};  // percentage last drawn
  std::chrono::steady_clock::time_point start_{std::chrono::steady_clock::now()};
};

void plot(const std::string& out_dir, bool quiet) {
  const std::string script = AUVCAMPAIGN_PLOT_SCRIPT;
  if (!std::filesystem::exists(script) || !std::filesystem::exists("/usr/bin/python3")) {
    if (!quiet) {
      std::cout << "plots      skipped (no /usr/bin/python3 or plot script)\n";
    }
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out_dir + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "auvcampaign: the plot script failed (the tables are complete)\n";
  }
}

/// Print the key figures and return the exit code (0 when every run completed).
int report(const std::vector<sim::KpiRow>& rows, const sim::CampaignManifest& m, const std::string& out_dir,
           double wall_s, bool quiet) {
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
  return s.reached == rows.size() ? 0 : 1;
}

int runMerge(const Options& o) {
  std::pair<sim::CampaignManifest, std::vector<sim::KpiRow>> merged;
  try {
    merged = sim::mergeShards(o.inputs);
  } catch (const sim::CampaignError& e) {
    std::cerr << "auvcampaign: " << e.what() << "\n";
    return kExitBadInput;
  }
  sim::writeCampaign(o.out_dir, merged.first, merged.second, true);
  if (o.plots) {
    plot(o.out_dir, o.quiet);
  }
  return report(merged.second, merged.first, o.out_dir, 0.0, o.quiet);
}

int runCampaign(const Options& o) {
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(o.inputs[0], o.overrides);
  } catch (const sim::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  }
  sim::CampaignManifest manifest;
  manifest.scenario = scenario.name;
  manifest.config = o.config;
  manifest.overrides = o.overrides;
  manifest.shard = o.shard;
  const std::string out_dir = o.out_dir.empty() ? "out/campaign_" + scenario.name : o.out_dir;

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  ProgressBar bar(!o.quiet && ::isatty(STDERR_FILENO) != 0);
  sim::CampaignRunOptions run;
  run.threads = o.threads;
  run.shard = o.shard;
  run.stop = &g_stop;
  run.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<sim::KpiRow> rows;
  try {
    rows = sim::runCampaign(scenario, o.config, run);
  } catch (const sim::CampaignError& e) {
    std::cerr << "auvcampaign: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "auvcampaign: a run was refused: " << e.what() << "\n";
    return kExitBadInput;
  }
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const sim::RunRange range = sim::shardRange(o.config.runs, o.shard);
  const bool whole = o.shard.count == 1;
  if (rows.size() != range.end - range.begin) {
    std::cerr << "auvcampaign: interrupted after " << rows.size() << " runs; no output written\n";
    return 1;
  }
  sim::writeCampaign(out_dir, manifest, rows, whole);
  if (whole && o.plots) {
    plot(out_dir, o.quiet);
  }
  return report(rows, manifest, out_dir, wall_s, o.quiet);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseArgs(argc, argv);
  try {
    return o.merge ? runMerge(o) : runCampaign(o);
  } catch (const std::exception& e) {
    std::cerr << "auvcampaign: " << e.what() << "\n";
    return kExitBadInput;
  }
}
