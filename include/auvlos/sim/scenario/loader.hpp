/// @file
/// Strict YAML loading of a `Scenario` (yaml-cpp), with command-line overrides.
///
/// One schema table (see `scenarioKeys()`) lists every key with its type, unit, default,
/// range and meaning; one walker applies it to the YAML tree. Anything the table does not
/// know, any wrong type, missing required value or value out of range, and the cross-key
/// checks (one path source, no degenerate waypoint segment, acceptance radius shorter than
/// every segment) raise one `ScenarioError` whose message reads
/// `FILE:LINE: key 'guidance.lookahead_m': must be > 0 (got -3)`.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "auvlos/sim/scenario/scenario.hpp"

namespace YAML {
class Node;
}

namespace auvlos::sim {

/// The one error the loader throws; `what()` is the complete, user-facing message.
class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Minimum distance between consecutive waypoints accepted in a scenario [m].
inline constexpr double kScenarioMinSegment_m = 1.0;

/// Documentation row of one schema key (the docs table is printed from these).
struct KeyDoc {
  std::string key;      ///< full dotted key, e.g. "guidance.lookahead_m"
  std::string type;     ///< "number", "integer", "bool", "string", "one of a|b", "[x, y, z]", ...
  std::string unit;     ///< SI unit as written in the file ("deg" for *_deg keys), or "-"
  std::string def;      ///< default as it would be written in the file
  std::string range;    ///< accepted values, e.g. "> 0", "[0, 90]"
  std::string meaning;  ///< one sentence
};

/// Every key of the scenario format, in the order of the docs table.
std::vector<KeyDoc> scenarioKeys();

/// The docs table (Markdown) printed from `scenarioKeys()`.
std::string scenarioKeysMarkdown();

/// Load and validate a scenario file.
/// @param path YAML file
/// @param overrides `key=value` strings (from `--set`), applied in order to the YAML tree
///        before validation; values are YAML scalars or flow sequences/maps
/// @throws ScenarioError naming file, line and full dotted key
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from YAML text (`origin` names it in messages).
Scenario loadScenarioFromString(const std::string& yaml_text, const std::string& origin,
                                const std::vector<std::string>& overrides = {});

/// Same, from a YAML tree built in memory (the Python module's dicts). The tree is copied, not
/// changed. A tree without source marks has no line numbers: messages then name line 1.
Scenario loadScenarioFromNode(const YAML::Node& root, const std::string& origin,
                              const std::vector<std::string>& overrides = {});

/// The resolved scenario of a run as JSON text (the run folder's scenario.json,
/// docs/figures.md): `auvlos_version`, `scenario_file`, `scenario_hash`, `scenario` -- every
/// key of the format with the value the run uses (after `--set`, defaults filled, `name`
/// from the file stem, angles in degrees as in the file; of the path sources only the one
/// flown), which loads back as the same scenario -- and `path_ned_m`, the waypoints flown
/// (the planned ones for a planner scenario, none for a path field).
std::string resolvedScenarioJson(const Scenario& s, const std::vector<Vec3<double>>& path_ned_m);

/// 16 hex digits (64-bit FNV-1a) of the resolved `scenario` tree: equal for scenarios that fly
/// alike whatever file and overrides they came from.
std::string scenarioHash(const Scenario& s);

}  // namespace auvlos::sim
