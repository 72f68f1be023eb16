/// @file
/// The resolved scenario of a run (scenario.json): every key of the table with the value the
/// run uses, written by the key table's emitters, and its hash.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "auvlos/sim/log/version.hpp"
#include "schema.hpp"

namespace auvlos::sim {

namespace {

using loader::Json;

/// The scenario's keys as a tree of sections: every key of the schema but those of the path
/// sources the scenario does not use, so the tree loads back as the same scenario.
Json resolvedTree(const Scenario& scenario) {
  Scenario s = scenario;  // the emitters read through the parser's (non-const) refs
  Json tree = Json::object();
  for (const auto& e : loader::schema()) {
    const std::string& key = e.doc.key;
    const std::string head = key.substr(0, key.find('.'));
    bool other_source = false;
    for (const auto& [name, source] : detail::choices<PathSource>()) {
      other_source = other_source || (head == name && source != s.path_source);
    }
    if (other_source) {
      continue;
    }
    Json* node = &tree;
    std::size_t at = 0;
    for (std::size_t dot = key.find('.'); dot != std::string::npos; at = dot + 1, dot = key.find('.', at)) {
      node = &(*node)[key.substr(at, dot - at)];
    }
    (*node)[key.substr(at)] = e.emit(s);
  }
  return tree;
}

}  // namespace

std::string resolvedScenarioJson(const Scenario& s, const std::vector<Vec3<double>>& path_ned_m) {
  Json doc = Json::object();
  doc["auvlos_version"] = toolVersion();
  doc["scenario_file"] = s.source_file;
  doc["scenario_hash"] = scenarioHash(s);
  doc["scenario"] = resolvedTree(s);
  Json path = Json::array();
  for (const auto& p : path_ned_m) {
    path.push_back(loader::jsonVec(p));
  }
  doc["path_ned_m"] = path;
  return doc.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::string scenarioHash(const Scenario& s) {
  const std::string text = resolvedTree(s).dump(-1, ' ', false, Json::error_handler_t::replace);
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64 bit
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    h = (h ^ c) * 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace auvlos::sim
