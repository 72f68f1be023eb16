/// @file
/// auvreplay: run a scenario's guidance (and controllers) on a navigation log, one output row
/// per input row (docs/replay.md).
/// Exit codes: 0 replayed, 2 bad input (scenario, navigation log or command line; no output
/// file is created or modified).
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "auvlos/sim/replay/navlog.hpp"
#include "auvlos/sim/replay/replay.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace {

constexpr int kExitBadInput = 2;

const char* const kHelp = R"(usage: auvreplay [options] SCENARIO.yaml NAVLOG.csv

Feed a navigation log (CSV of time and position, optionally attitude, surge
speed and body rates) to the guidance of a waypoint scenario and write the
guidance outputs for every row: t_s, psi_d_rad, theta_d_rad, u_d_mps, segment,
x_e_m, y_e_m, z_e_m, V_e_m2, switched, finished, status; when the log has
heading, pitch, surge, q and r also the controller commands delta_r_cmd_rad,
delta_s_cmd_rad, n_cmd_rpm, command_status. Columns are found by header name
(aliases: docs/replay.md). auvsim's log.csv is a valid navigation log.

options:
  --set KEY=VALUE   override any scenario key before validation (repeatable,
                    later wins), e.g. --set guidance.law=ilos
  --out FILE        write the CSV to FILE (atomically: temporary + rename);
                    default: standard output
  --quiet           print nothing but errors
  --help            this text

exit codes: 0 replayed (rows the guidance refused carry its status); 2 bad
input (scenario, navigation log or command line; no output file is created or
modified).
)";

struct Options {
  std::string scenario;
  std::string navlog;
  std::vector<std::string> overrides;
  std::string out;
  bool quiet{false};
};

[[noreturn]] void usageError(const std::string& what) {
  std::cerr << "auvreplay: " << what << " (see --help)\n";
  std::exit(kExitBadInput);
}

Options parseArgs(int argc, char** argv) {
  Options o;
  std::vector<std::string> positional;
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
    } else if (a == "--set") {
      o.overrides.push_back(value("--set"));
    } else if (a.rfind("--set=", 0) == 0) {
      o.overrides.push_back(a.substr(6));
    } else if (a == "--out") {
      o.out = value("--out");
    } else if (a.rfind("--out=", 0) == 0) {
      o.out = a.substr(6);
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a.size() > 1 && a[0] == '-') {
      usageError("unknown option '" + a + "'");
    } else {
      positional.push_back(a);
    }
  }
  if (positional.size() != 2) {
    usageError("expected SCENARIO.yaml and NAVLOG.csv, got " + std::to_string(positional.size()) + " file argument(s)");
  }
  o.scenario = positional[0];
  o.navlog = positional[1];
  return o;
}

}  // namespace

int main(int argc, char** argv) {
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
    std::cerr << "auvreplay: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const NavLogError& e) {
    std::cerr << "auvreplay: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "auvreplay: " << opt.scenario << ": " << e.what() << "\n";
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
  } catch (const std::exception& e) {
    std::cerr << "auvreplay: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!opt.quiet) {
    std::map<std::string, std::size_t> held;
    for (const ReplayRow& r : rows) {
      if (!auvlos::isValid(r.tick.status)) {
        ++held[auvlos::toString(r.tick.status)];
      }
    }
    std::ostream& info = opt.out.empty() ? std::cerr : std::cout;
    info << "auvreplay: " << rows.size() << " rows from " << opt.navlog << ", law " << toString(scenario.mission.guidance.horizontal.law);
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
      info << "wrote " << opt.out << "\n";
    }
  }
  return 0;
}
