/// @file
/// auvreplay: run a scenario's guidance (and controllers) on a navigation log, one output row
/// per input row (docs/replay.md).
/// Exit codes (docs/exit-codes.md): 0 replayed, 2 bad input (scenario, navigation log or
/// command line; no output file is created or modified), 3 the output could not be written.
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "../common/cli_parse.hpp"
#include "../common/exit_codes.hpp"
#include "../common/tool_main.hpp"
#include "auvlos/sim/log/output_dir.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/replay/navlog.hpp"
#include "auvlos/sim/replay/replay.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace {

namespace sim = auvlos::sim;

constexpr const char* kTool = "auvreplay";

const char* const kDescription = R"(Feed a navigation log (CSV of time and position, optionally attitude, surge
speed and body rates) to the guidance of a waypoint scenario and write the
guidance outputs for every row: t_s, psi_d_rad, theta_d_rad, u_d_mps, segment,
x_e_m, y_e_m, z_e_m, V_e_m2, switched, finished, status; when the log has
heading, pitch, surge, q and r also the controller commands delta_r_cmd_rad,
delta_s_cmd_rad, n_cmd_rpm, command_status. Columns are found by header name
(aliases: docs/replay.md). auvsim's log.csv is a valid navigation log.)";

const char* const kFooter = R"(exit codes: 0 replayed (rows the guidance refused carry its status); 2 bad
input (scenario, navigation log or command line; no output file is created or
modified); 3 the output could not be written.
)";

struct Options {
  std::string scenario;
  std::string navlog;
  std::vector<std::string> overrides;
  std::string out;
  bool quiet{false};
};

/// Parse the command line; exits 0 for --help, 2 for a bad command line.
Options parseArgs(int argc, char** argv) {
  Options o;
  CLI::App app{kDescription, kTool};
  app.add_option("SCENARIO.yaml", o.scenario, "the scenario file")->required();
  app.add_option("NAVLOG.csv", o.navlog, "the navigation log")->required();
  app.add_option("--set", o.overrides,
                 "override any scenario key before validation (repeatable, later wins), e.g. --set guidance.law=ilos")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false);
  app.add_option("--out", o.out,
                 "write the CSV to FILE (atomically: a temporary beside it, renamed); default: standard output")
      ->type_name("FILE");
  app.add_flag("-q,--quiet", o.quiet, "print nothing but errors");
  app.footer(kFooter);
  std::vector<std::string> args = auvlos::apps::argsOf(argc, argv);
  auvlos::apps::parseOrExit(app, args, kTool);
  auvlos::apps::requireUsablePath(kTool, "--out", o.out);
  return o;
}

int run(int argc, char** argv) {
  using namespace auvlos::sim;
  const Options opt = parseArgs(argc, argv);
  Scenario scenario;
  NavLog log;
  std::vector<ReplayRow> rows;
  try {
    scenario = loadScenario(opt.scenario, opt.overrides);
    log = readNavLog(opt.navlog);
    rows = replayLog(scenario, log);
  } catch (const ScenarioError& e) {
    printError(kTool, e.what());
    return kExitBadInput;
  } catch (const NavLogError& e) {
    printError(kTool, e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    printError(kTool, opt.scenario + ": " + e.what());
    return kExitBadInput;
  }
  const bool with_commands = log.hasControlInputs();
  try {
    if (opt.out.empty()) {
      std::cout << replayCsvHeader(with_commands);
      for (const ReplayRow& r : rows) {
        std::cout << replayCsvRow(r, with_commands);
      }
      std::cout.flush();
    } else {
      writeReplayCsv(opt.out, rows, with_commands);
    }
  } catch (const OutputError& e) {
    printError(kTool, e.what());
    return kExitOutputError;
  }
  if (!opt.quiet) {
    std::map<std::string, std::size_t> held;
    for (const ReplayRow& r : rows) {
      if (!auvlos::isValid(r.tick.status)) {
        ++held[auvlos::toString(r.tick.status)];
      }
    }
    std::ostream& info = opt.out.empty() ? std::cerr : std::cout;
    info << "auvreplay: " << rows.size() << " rows from " << printable(opt.navlog) << ", law " << toString(scenario.mission.guidance.horizontal.law);
    for (const auto& [status, count] : held) {
      info << ", " << count << " held (" << status << ")";
    }
    if (with_commands) {
      info << ", commands replayed\n";
    } else {
      std::string missing;
      for (const std::string& m : log.missingControlInputs()) {
        missing += (missing.empty() ? "" : ", ") + m;
      }
      info << ", no commands (missing " << missing << ")\n";
    }
    if (!opt.out.empty()) {
      info << "wrote " << printable(opt.out) << "\n";
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return sim::guardedMain(kTool, [&] { return run(argc, argv); });
}
