/// @file
/// auvsim: fly a YAML scenario through the REMUS 100 closed loop.
/// Exit codes (docs/exit-codes.md): 0 mission completed, 1 mission failed, 2 bad input (no
/// output touched), 3 the output could not be written.
#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../common/cli_parse.hpp"
#include "../common/exit_codes.hpp"
#include "../common/plot_script.hpp"
#include "../common/spawn.hpp"
#include "../common/tool_main.hpp"
#include "auvlos/sim/fil/firmware_source.hpp"
#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/output_dir.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/plant/performance.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace {

namespace sim = auvlos::sim;

volatile std::sig_atomic_t g_stop = 0;  // set by SIGINT/SIGTERM, read by the loop
void onSignal(int) { g_stop = 1; }

constexpr const char* kTool = "auvsim";

const char* const kFooter = R"(exit codes: 0 mission completed; 1 mission failed (time limit, local minimum,
divergence, plant singularity, planner failure, interrupted); 2 bad input
(scenario or command line; no output file is created or modified); 3 the output
could not be written (folder not creatable, in use by another run, disk full).

files: <out>/scenario.json (the resolved scenario, written when the run starts),
<out>/log.csv, <out>/summary.json.

firmware in the loop (docs/firmware-in-the-loop.md): --firmware IMAGE.elf flies the
scenario's ticks on a Cortex-M image under qemu-system-arm over the auvlos link; the
log gains the columns fw_instructions, fw_over_budget, fw_command_ulps,
fw_nav_age_ticks, link_event, the summary an object "firmware". A link that stops
answering ends the run as link_lost (exit 1); an image that refuses the scenario,
exit 2.

plots: after a run with outputs.plots true, auvsim starts
  /usr/bin/python3 plot_run.py <out>
(no shell), the script beside auvsim in a build tree or in <prefix>/share/auvlos/
of an installed auvsim; without one it skips with a note. Then (unless --no-view)
  /usr/bin/python3 auvview.py --skip-missing-libraries <out>
writes <out>/view.html, the run's interactive page (docs/figures.md).
)";

struct Options {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out_dir;
  bool no_csv{false};
  bool no_summary{false};
  bool no_plots{false};
  bool no_view{false};
  bool quiet{false};
  bool performance{false};
  std::string firmware;                   ///< --firmware IMAGE.elf
  std::string firmware_machine;
  std::string firmware_cpu;
  std::string firmware_link{"ethernet"};
  double firmware_budget{0.0};
  double firmware_clock_hz{25e6};
  double firmware_timeout_s{10.0};
  std::vector<std::string> firmware_faults;
  std::string qemu;
};

/// Parse the command line; exits 0 for --help and --print-keys, 2 for a bad command line.
Options parseArgs(int argc, char** argv) {
  Options o;
  CLI::App app{"Fly a scenario (docs/scenario-format.md) through the REMUS 100 closed loop:\n"
               "LOS guidance or a vector field, SMC/LQR autopilot, 6-DOF plant.\n"
               "Writes <out>/scenario.json, <out>/log.csv and <out>/summary.json and prints the summary.",
               kTool};
  app.add_option("SCENARIO.yaml", o.scenario, "the scenario file")->required();
  app.add_option("--set", o.overrides,
                 "override any scenario key before validation (repeatable, later wins), "
                 "e.g. --set guidance.lookahead_m=15")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  app.add_option("--out", o.out_dir, "output folder (default: outputs.dir, else out/<name>)")->type_name("DIR");
  app.add_flag("--no-csv", o.no_csv, "do not write log.csv");
  app.add_flag("--no-summary", o.no_summary, "do not write summary.json");
  app.add_flag("--no-plots", o.no_plots, "do not run the plot hook");
  app.add_flag("--no-view", o.no_view, "do not write the interactive page view.html");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  app.add_flag("--performance", o.performance,
               "measure the scenario's vehicle open loop (steady speed at the rpm limit, full-rudder "
               "turns at 1.3, 1.5, 2 m/s and speed_mps), print the figures and exit; flies no mission");
  app.add_option("--firmware", o.firmware,
                 "fly the ticks on this Cortex-M image under qemu-system-arm (firmware in the loop)")
      ->type_name("IMAGE.elf");
  app.add_option("--firmware-machine", o.firmware_machine,
                 "QEMU machine (default: from the image: Cortex-M4F mps2-an386, Cortex-M7 mps2-an500)")
      ->type_name("NAME");
  app.add_option("--firmware-cpu", o.firmware_cpu, "QEMU CPU (default: from the image)")->type_name("NAME");
  app.add_option("--firmware-link", o.firmware_link,
                 "the board's interface the link uses: ethernet (default) or uart (slow under QEMU 7.2)")
      ->check(CLI::IsMember({"ethernet", "uart"}));
  app.add_option("--firmware-budget", o.firmware_budget,
                 "instructions a tick may take before it is flagged (default: sim.dt_s x --firmware-clock-hz)")
      ->type_name("N");
  app.add_option("--firmware-clock-hz", o.firmware_clock_hz,
                 "the stated clock of the default budget, one instruction per cycle (default 25e6, the MPS2 board's)")
      ->type_name("HZ");
  app.add_option("--firmware-timeout", o.firmware_timeout_s,
                 "longest wait for an answer of the image, wall clock (default 10 s); then the link is lost")
      ->type_name("S");
  app.add_option("--firmware-fault", o.firmware_faults,
                 "inject a fault of the vehicle bus (repeatable): drop@T, late@T, corrupt@T, stuck@T+D, reset@T "
                 "(seconds of simulated time)")
      ->type_name("KIND@T")
      ->allow_extra_args(false);
  app.add_option("--qemu", o.qemu, "qemu-system-arm to run (default: the one in PATH)")->type_name("PATH");
  app.add_flag_callback(
      "--print-keys",
      [] {
        std::cout << sim::scenarioKeysMarkdown();
        std::exit(sim::kExitCompleted);
      },
      "print the table of scenario keys (Markdown) and exit");
  app.footer(kFooter);
  std::vector<std::string> args = auvlos::apps::argsOf(argc, argv);
  auvlos::apps::parseOrExit(app, args, kTool);
  auvlos::apps::requireUsablePath(kTool, "--out", o.out_dir);
  auvlos::apps::requireUsablePath(kTool, "--firmware", o.firmware);
  auvlos::apps::requireUsablePath(kTool, "--qemu", o.qemu);
  if (o.firmware.empty() && (!o.firmware_faults.empty() || !o.firmware_machine.empty() || !o.firmware_cpu.empty())) {
    auvlos::apps::usageError(kTool, "--firmware-fault, --firmware-machine and --firmware-cpu need --firmware");
  }
  return o;
}

/// Writes the resolved scenario when the run starts (with the planned waypoints) and streams
/// the samples into the CSV log, which it commits only when the run ended normally.
class RunFilesObserver : public sim::Observer {
 public:
  RunFilesObserver(std::string scenario_json, std::unique_ptr<sim::CsvLog> log,
                   const sim::fil::FirmwareTickSource* firmware)
      : scenario_json_(std::move(scenario_json)), log_(std::move(log)), firmware_(firmware) {}
  void onStart(const sim::RunStart& start) override {
    if (scenario_json_.empty()) {
      return;
    }
    try {
      sim::AtomicFile file(scenario_json_);
      file.stream() << sim::resolvedScenarioJson(*start.scenario, start.path_ned_m);
      file.commit();
    } catch (const sim::OutputError& e) {
      error_ = e.what();
    }
  }
  /// Why scenario.json could not be written; empty when it was (or was not asked for).
  const std::string& error() const { return error_; }
  void onSample(const sim::TickSample& s) override {
    if (log_) {
      log_->write(s, firmware_ != nullptr ? sim::fil::FirmwareTickSource::columnValues(firmware_->lastRecord())
                                          : std::string());
    }
  }
  void commit() {
    if (log_) {
      log_->commit();
    }
  }

 private:
  std::string scenario_json_;
  std::string error_;
  std::unique_ptr<sim::CsvLog> log_;
  const sim::fil::FirmwareTickSource* firmware_;  ///< its columns follow the host's, or nullptr
};

/// The firmware-in-the-loop tick source of the command line, or nullptr without --firmware.
/// Exits 2 on a bad option or image.
std::unique_ptr<sim::fil::FirmwareTickSource> firmwareSource(const Options& opt) {
  if (opt.firmware.empty()) {
    return nullptr;
  }
  sim::fil::FirmwareOptions f;
  f.image = opt.firmware;
  f.qemu = opt.qemu;
  f.machine = opt.firmware_machine;
  f.cpu = opt.firmware_cpu;
  f.port = opt.firmware_link == "uart" ? sim::fil::LinkPort::kUart : sim::fil::LinkPort::kEthernet;
  f.budget_instructions = opt.firmware_budget;
  f.clock_hz = opt.firmware_clock_hz;
  f.timeout_s = opt.firmware_timeout_s;
  f.stop = &g_stop;
  try {
    for (const std::string& text : opt.firmware_faults) {
      f.faults.push_back(sim::fil::parseLinkFault(text));
    }
    return std::make_unique<sim::fil::FirmwareTickSource>(std::move(f));
  } catch (const std::invalid_argument& e) {
    auvlos::apps::usageError(kTool, e.what());
  }
}

/// `--performance`: the vehicle's open-loop figures (performance.hpp), one line each.
int printPerformance(const sim::Scenario& scenario) {
  constexpr double kRadToDeg = 57.29577951308232;
  const sim::VehicleConfig& vehicle = scenario.vehicle;
  const sim::SteadySpeed top = sim::measureSteadySpeed(vehicle, vehicle.params.rpm_limit);
  std::printf("vehicle %s\n", sim::toString(vehicle.model));
  std::printf("steady speed at the rpm limit %.0f rpm: %.3f m/s\n", top.rpm, top.speed_mps);
  std::vector<double> speeds{1.3, 1.5, 2.0};
  const double own = scenario.mission.guidance.default_speed_mps;
  if (own <= top.speed_mps && std::find(speeds.begin(), speeds.end(), own) == speeds.end()) {
    speeds.push_back(own);
  }
  for (const double u : speeds) {
    if (u > top.speed_mps) {  // out of this vehicle's reach (e.g. a long hull at the rpm limit)
      continue;
    }
    const sim::SteadyTurn t = sim::measureFullRudderTurn(vehicle, u);
    std::printf("full rudder %.1f deg from %.2f m/s (%.0f rpm): %.2f deg/s, radius %.1f m, speed in the turn %.3f m/s\n",
                t.rudder_rad * kRadToDeg, u, t.rpm, t.yaw_rate_radps * kRadToDeg, t.radius_m, t.speed_mps);
  }
  return sim::kExitCompleted;
}

int run(int argc, char** argv) {
  const Options opt = parseArgs(argc, argv);
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(opt.scenario, opt.overrides);
  } catch (const sim::ScenarioError& e) {
    sim::printError("", e.what());
    return sim::kExitBadInput;
  }
  if (opt.performance) {
    return printPerformance(scenario);
  }
  const bool csv = !opt.no_csv && scenario.outputs.csv;
  const bool summary_json = !opt.no_summary && scenario.outputs.summary_json;
  std::string out_dir = opt.out_dir;
  if (out_dir.empty() && !scenario.outputs.dir.empty()) {
    out_dir = scenario.outputs.dir;
  } else if (out_dir.empty()) {
    if (const std::string problem = sim::fileNameProblem(scenario.name); !problem.empty()) {
      sim::printError(kTool, opt.scenario + ": the scenario name '" + scenario.name + "' " + problem +
                                 " (it names the folder out/<name>; give --out)");
      return sim::kExitBadInput;
    }
    out_dir = "out/" + scenario.name;
  }

  const std::unique_ptr<sim::fil::FirmwareTickSource> firmware = firmwareSource(opt);
  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::unique_ptr<sim::OutputLock> lock;
  std::unique_ptr<sim::CsvLog> log;
  try {
    if (csv || summary_json) {
      lock = std::make_unique<sim::OutputLock>(out_dir);
    }
    if (csv) {
      log = std::make_unique<sim::CsvLog>(
          out_dir + "/log.csv", firmware ? sim::fil::FirmwareTickSource::columns() : std::vector<std::string>{});
    }
  } catch (const sim::OutputError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  }
  RunFilesObserver observer(lock ? out_dir + "/scenario.json" : std::string(), std::move(log), firmware.get());
  sim::RunOptions run_options;
  run_options.stop = &g_stop;
  run_options.tick_source = firmware.get();
  sim::RunResult result;
  try {
    result = sim::runScenario(scenario, observer, run_options);
  } catch (const std::invalid_argument& e) {
    if (g_stop != 0) {
      sim::printError(kTool, "interrupted; no log written");
      return sim::exitCode(sim::MissionStatus::kInterrupted);
    }
    sim::printError("", opt.scenario + ": " + e.what());
    return sim::kExitBadInput;
  }
  if (firmware) {
    firmware->stop();  // QEMU ends with the run
    result.summary.firmware = firmware->summary();
    if (firmware->lost()) {
      sim::printError(kTool, "firmware link lost at " + std::to_string(result.summary.sim_time_s) +
                                 " s: " + firmware->lostReason());
    }
  }
  if (!observer.error().empty()) {
    sim::printError(kTool, observer.error());
    return sim::kExitOutputError;
  }
  if (result.status == sim::MissionStatus::kInterrupted) {
    sim::printError(kTool, "interrupted; no log written");
    return sim::exitCode(result.status);
  }
  try {
    observer.commit();
    if (summary_json) {
      sim::AtomicFile file(out_dir + "/summary.json");
      file.stream() << sim::toJson(result.summary);
      file.commit();
    }
  } catch (const sim::OutputError& e) {
    sim::printError(kTool, e.what());
    return sim::kExitOutputError;
  }
  if (!opt.quiet) {
    std::cout << sim::toText(result.summary);
    if (csv || summary_json) {
      std::cout << "outputs         " << sim::printable(out_dir) << "/\n";
    }
  }
  if (!opt.no_plots && scenario.outputs.plots && csv) {
    auvlos::apps::runPlotScript(kTool, "plot_run.py", out_dir, opt.quiet, "the log and summary are");
  }
  if (!opt.no_view && scenario.outputs.plots && csv) {
    auvlos::apps::runViewScript(kTool, out_dir, opt.quiet, "the log, summary and figures are");
  }
  return result.summary.exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  return sim::guardedMain(kTool, [&] { return run(argc, argv); });
}
