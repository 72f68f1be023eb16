// Fuzz target: the command line as auvsim, auvreplay and auvcampaign read it (CLI11, with
// their `--set KEY=VALUE` and `--out DIR` options and a positional file), and the `--set` path
// into the scenario loader.
//
// Input: command-line words separated by NUL bytes. They are parsed by a CLI11 app of the
// tools' shape; the `--set` texts it collects are applied to a valid base scenario with
// loadScenarioFromString(base, "fuzz.yaml", overrides).
//
// Contract under test: CLI11 either parses or throws CLI::ParseError (nothing else); the
// loader returns a Scenario or throws one ScenarioError naming the origin first. A returned
// scenario keeps every documented input limit (docs/input-limits.md): a name usable as a
// folder name, coordinates within 1e6 m, sim.dt_s >= 1e-4, at most 1e9 steps, at most 256
// waypoints and faults, text valid UTF-8. Anything else escaping, a crash or a sanitizer
// report is a finding.
#include "fuzz_input.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include <CLI/CLI.hpp>

#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace {

constexpr const char* kOrigin = "fuzz.yaml";
constexpr const char* kBase = "waypoints: [[0, 0, 5], [100, 0, 5], [100, 100, 10]]\nsim: {t_max_s: 60}\n";

/// The words of the input, in CLI11's order (last first).
std::vector<std::string> wordsOf(const std::string& text) {
  std::vector<std::string> words;
  std::size_t start = 0;
  for (;;) {
    const std::size_t nul = text.find('\0', start);
    words.push_back(text.substr(start, nul == std::string::npos ? std::string::npos : nul - start));
    if (nul == std::string::npos) {
      break;
    }
    start = nul + 1;
  }
  return {words.rbegin(), words.rend()};
}

bool withinLimits(const auvlos::Vec3<double>& p) {
  return std::fabs(p.x()) <= 1e6 && std::fabs(p.y()) <= 1e6 && std::fabs(p.z()) <= 1e6;
}

void checkScenario(const auvlos::sim::Scenario& s) {
  AUVLOS_FUZZ_CHECK(auvlos::sim::fileNameProblem(s.name).empty());
  AUVLOS_FUZZ_CHECK(auvlos::sim::utf8Problem(s.description).empty());
  AUVLOS_FUZZ_CHECK(s.outputs.dir.empty() || auvlos::sim::pathProblem(s.outputs.dir).empty());
  AUVLOS_FUZZ_CHECK(s.sim.dt_s >= 1e-4 && s.sim.dt_s <= 1.0);
  AUVLOS_FUZZ_CHECK(s.sim.t_max_s / s.sim.dt_s <= 1e9);
  AUVLOS_FUZZ_CHECK(s.waypoints.size() <= 256);
  AUVLOS_FUZZ_CHECK(s.navigation.faults.size() <= 256);
  AUVLOS_FUZZ_CHECK(withinLimits(s.initial.pos_ned_m));
  for (const auto& w : s.waypoints) {
    AUVLOS_FUZZ_CHECK(withinLimits(w.pos_ned_m));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args = wordsOf(std::string(reinterpret_cast<const char*>(data), size));
  CLI::App app{"fuzz", "auvsim"};
  std::string scenario;
  std::vector<std::string> overrides;
  std::string out_dir;
  bool quiet = false;
  app.add_option("SCENARIO.yaml", scenario);
  app.add_option("--set", overrides)->allow_extra_args(false);
  app.add_option("--out", out_dir);
  app.add_flag("-q,--quiet", quiet);
  try {
    app.parse(args);
  } catch (const CLI::ParseError&) {
    return 0;  // a usage error: the tools print it and exit 2
  } catch (const std::exception& e) {
    std::fprintf(stderr, "CLI11 leaked %s: %s\n", typeid(e).name(), e.what());
    AUVLOS_FUZZ_FAIL("only CLI::ParseError may escape the command-line parser");
  }
  try {
    checkScenario(auvlos::sim::loadScenarioFromString(kBase, kOrigin, overrides));
  } catch (const auvlos::sim::ScenarioError& e) {
    const std::string message = e.what();
    AUVLOS_FUZZ_CHECK(message.rfind(kOrigin, 0) == 0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loader leaked %s: %s\n", typeid(e).name(), e.what());
    AUVLOS_FUZZ_FAIL("only ScenarioError may escape the loader");
  } catch (...) {
    AUVLOS_FUZZ_FAIL("a non-standard exception escaped");
  }
  return 0;
}
