// Fuzz target: the scenario loader, loadScenarioFromString(text, "fuzz.yaml", overrides).
//
// Input: YAML text. Leading lines of the form `#set KEY=VALUE` (YAML comments, so the text
// still parses the same) are also passed as `--set` overrides, in order.
//
// Contract under test (include/auvlos/sim/scenario/loader.hpp): the loader returns a Scenario
// or throws one ScenarioError whose message names the origin. Anything else escaping (a
// YAML::Exception, another std::exception, a non-standard type), an empty or unnamed message,
// a crash or a sanitizer report is a finding. A returned scenario must satisfy the cross-key
// checks the loader documents (waypoint segments at least kScenarioMinSegment_m).
#include "fuzz_input.hpp"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <typeinfo>
#include <vector>

#include "auvlos/sim/scenario/loader.hpp"

namespace {

constexpr const char* kOrigin = "fuzz.yaml";

/// The `#set KEY=VALUE` lines at the head of the text.
std::vector<std::string> overridesOf(const std::string& text) {
  std::vector<std::string> out;
  const std::string tag = "#set ";
  std::size_t at = 0;
  while (text.compare(at, tag.size(), tag) == 0) {
    const std::size_t end = text.find('\n', at);
    const std::size_t stop = end == std::string::npos ? text.size() : end;
    out.push_back(text.substr(at + tag.size(), stop - at - tag.size()));
    if (end == std::string::npos) {
      break;
    }
    at = end + 1;
  }
  return out;
}

void checkScenario(const auvlos::sim::Scenario& s) {
  if (s.path_source != auvlos::sim::PathSource::kWaypoints) {
    return;
  }
  for (std::size_t i = 1; i < s.waypoints.size(); ++i) {
    const double len = (s.waypoints[i].pos_ned_m - s.waypoints[i - 1].pos_ned_m).norm();
    AUVLOS_FUZZ_CHECK(len >= auvlos::sim::kScenarioMinSegment_m);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::vector<std::string> overrides = overridesOf(text);
  try {
    checkScenario(auvlos::sim::loadScenarioFromString(text, kOrigin, overrides));
  } catch (const auvlos::sim::ScenarioError& e) {
    const std::string message = e.what();
    AUVLOS_FUZZ_CHECK(message.rfind(kOrigin, 0) == 0);  // names the file first
    AUVLOS_FUZZ_CHECK(message.size() > std::string(kOrigin).size() + 2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "loader leaked %s: %s\n", typeid(e).name(), e.what());
    AUVLOS_FUZZ_FAIL("only ScenarioError may escape the loader");
  } catch (...) {
    AUVLOS_FUZZ_FAIL("a non-standard exception escaped the loader");
  }
  return 0;
}
