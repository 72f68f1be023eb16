/// @file
/// auvsim: fly a YAML scenario through the REMUS 100 closed loop.
/// Exit codes: 0 mission completed, 1 mission failed, 2 bad input (no output touched).
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <sys/stat.h>
#include <vector>

#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace {

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT/SIGTERM, read by the loop
void onSignal(int) { g_stop = 1; }

constexpr int kExitBadInput = 2;

const char* const kHelp = R"(usage: auvsim [options] SCENARIO.yaml

Fly a scenario (docs/scenario-format.md) through the REMUS 100 closed loop:
LOS guidance or a vector field, SMC/LQR autopilot, 6-DOF plant.
Writes <out>/log.csv and <out>/summary.json and prints the summary.

options:
  --set KEY=VALUE   override any scenario key before validation (repeatable,
                    later wins), e.g. --set guidance.lookahead_m=15
  --out DIR         output folder (default: outputs.dir, else out/<name>)
  --no-csv          do not write log.csv
  --no-summary      do not write summary.json
  --no-plots        do not run the plot hook
  --quiet           print nothing but errors
  --print-keys      print the table of scenario keys (Markdown) and exit
  --help            this text

exit codes: 0 mission completed; 1 mission failed (time limit, local minimum,
divergence, plant singularity, planner failure, interrupted); 2 bad input
(scenario or command line; no output file is created or modified).

plots: after a run with outputs.plots true, auvsim calls
  /usr/bin/python3 <source>/apps/auvsim/plot_run.py <out>
if that script exists; otherwise it skips with a note.
)";

struct Options {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out_dir;
  bool csv{true};
  bool summary{true};
  bool plots{true};
  bool quiet{false};
};

[[noreturn]] void usageError(const std::string& what) {
  std::cerr << "auvsim: " << what << " (see --help)\n";
  std::exit(kExitBadInput);
}

Options parseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) {
        usageError(std::string(name) + " needs a value");
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::cout << kHelp;
      std::exit(0);
    } else if (a == "--print-keys") {
      std::cout << auvlos::sim::scenarioKeysMarkdown();
      std::exit(0);
    } else if (a == "--set") {
      o.overrides.push_back(value("--set"));
    } else if (a.rfind("--set=", 0) == 0) {
      o.overrides.push_back(a.substr(6));
    } else if (a == "--out") {
      o.out_dir = value("--out");
    } else if (a == "--no-csv") {
      o.csv = false;
    } else if (a == "--no-summary") {
      o.summary = false;
    } else if (a == "--no-plots") {
      o.plots = false;
    } else if (a == "--quiet" || a == "-q") {
      o.quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      usageError("unknown option '" + a + "'");
    } else if (o.scenario.empty()) {
      o.scenario = a;
    } else {
      usageError("only one scenario file, got '" + o.scenario + "' and '" + a + "'");
    }
  }
  if (o.scenario.empty()) {
    usageError("missing SCENARIO.yaml");
  }
  return o;
}

/// mkdir -p
void makeDirs(const std::string& dir) {
  for (std::size_t at = 1; at <= dir.size(); ++at) {
    if (at == dir.size() || dir[at] == '/') {
      const std::string part = dir.substr(0, at);
      if (::mkdir(part.c_str(), 0755) != 0) {
        struct stat st {};
        if (::stat(part.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
          throw std::runtime_error("cannot create the output folder " + part);
        }
      }
    }
  }
}

/// Streams the samples into the CSV log; commits it only when the run ended normally.
class CsvObserver : public auvlos::sim::Observer {
 public:
  explicit CsvObserver(std::unique_ptr<auvlos::sim::CsvLog> log) : log_(std::move(log)) {}
  void onSample(const auvlos::sim::TickSample& s) override {
    if (log_) {
      log_->write(s);
    }
  }
  void commit() {
    if (log_) {
      log_->commit();
    }
  }

 private:
  std::unique_ptr<auvlos::sim::CsvLog> log_;
};

void runPlotHook(const std::string& out_dir, bool quiet) {
  const std::string script = AUVSIM_PLOT_SCRIPT;
  struct stat st {};
  if (::stat(script.c_str(), &st) != 0) {
    if (!quiet) {
      std::cout << "plots           skipped (no apps/auvsim/plot_run.py yet)\n";
    }
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + out_dir + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "auvsim: the plot script failed (the log and summary are complete)\n";
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parseArgs(argc, argv);
  auvlos::sim::Scenario scenario;
  try {
    scenario = auvlos::sim::loadScenario(opt.scenario, opt.overrides);
  } catch (const auvlos::sim::ScenarioError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  }
  const std::string out_dir =
      !opt.out_dir.empty() ? opt.out_dir
                           : (!scenario.outputs.dir.empty() ? scenario.outputs.dir : "out/" + scenario.name);
  const bool csv = opt.csv && scenario.outputs.csv;
  const bool summary_json = opt.summary && scenario.outputs.summary_json;

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  try {
    if (csv || summary_json) {
      makeDirs(out_dir);
    }
    CsvObserver observer(csv ? std::make_unique<auvlos::sim::CsvLog>(out_dir + "/log.csv") : nullptr);
    auvlos::sim::RunOptions run_options;
    run_options.stop = &g_stop;
    const auvlos::sim::RunResult result = auvlos::sim::runScenario(scenario, observer, run_options);
    if (result.status == auvlos::sim::MissionStatus::kInterrupted) {
      std::cerr << "auvsim: interrupted; no log written\n";
      return auvlos::sim::exitCode(result.status);
    }
    observer.commit();
    if (summary_json) {
      auvlos::sim::AtomicFile file(out_dir + "/summary.json");
      file.stream() << auvlos::sim::toJson(result.summary);
      file.commit();
    }
    if (!opt.quiet) {
      std::cout << auvlos::sim::toText(result.summary);
      if (csv || summary_json) {
        std::cout << "outputs         " << out_dir << "/\n";
      }
    }
    if (opt.plots && scenario.outputs.plots && csv) {
      runPlotHook(out_dir, opt.quiet);
    }
    return result.summary.exit_code;
  } catch (const std::invalid_argument& e) {
    std::cerr << opt.scenario << ": " << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "auvsim: " << e.what() << '\n';
    return 1;
  }
}
