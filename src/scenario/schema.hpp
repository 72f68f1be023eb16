/// @file
/// What the parts of the scenario loader share (private to src/scenario, never installed):
/// the context that knows where each key came from and fails with `FILE:LINE: key '...': ...`,
/// the value parsers, the key table's `Entry` and the builders of its rows, and the passes
/// over a YAML tree. The parts:
///  - schema_engine.cpp: the value parsers, the `Entry` builders, the walker;
///  - keys.cpp: the key table `schema()` and its docs; keys_vehicle.cpp: its `vehicle:` keys;
///  - cross_checks.cpp: the checks that involve several keys;
///  - loader.cpp: `--set` overrides, the one YAML document, `load`; resolved.cpp: the resolved
///    scenario (scenario.json) and its hash.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "choices.hpp"

namespace auvlos::sim::loader {

using YAML::Node;

// Input limits (docs/input-limits.md).
inline constexpr std::size_t kMaxScenarioBytes = std::size_t{256} * 1024;  ///< largest scenario file read [bytes]
inline constexpr double kScenarioMaxCoordinate_m = 1e6;        ///< bound on |x|, |y|, |z| of every point [m]
inline constexpr std::size_t kScenarioMaxFaults = 256;         ///< most scheduled navigation faults
inline constexpr double kScenarioMaxSteps = 1e9;               ///< most simulation steps, sim.t_max_s / sim.dt_s
inline constexpr double kScenarioMaxMagnitude = 1e9;           ///< bound on |v| of every number: squares stay finite

std::string formatNumber(double v);
std::string formatVec(const Vec3<double>& v);

/// Longest value quoted back in a message [bytes].
inline constexpr std::size_t kMaxShownBytes = 80;

/// What the user wrote, for "(got ...)" in messages: on one line (a block-style value is
/// shown in flow style, line breaks of a scalar as \n) and cut after kMaxShownBytes.
std::string shown(const Node& n);

/// A scalar quoted back in a message, on one line.
std::string scalarText(const Node& n);

int nodeLine(const Node& n);

/// Where keys came from, and the one way to fail.
class Context {
 public:
  Context(std::string origin, std::map<std::string, std::string> overrides)
      : origin_(std::move(origin)), overrides_(std::move(overrides)) {}

  void note(const std::string& key, const Node& n) {
    const int line = nodeLine(n);
    if (line > 0) {
      lines_.emplace(key, line);
    }
    seen_.insert(key);
  }
  bool seen(const std::string& key) const { return seen_.count(key) != 0; }

  /// Line of `key`, else of its closest enclosing key, else 1.
  int lineOf(std::string key) const {
    for (;;) {
      if (auto it = lines_.find(key); it != lines_.end()) {
        return it->second;
      }
      const auto cut = key.find_last_of(".[");
      if (cut == std::string::npos) {
        return 1;
      }
      key.erase(cut);
    }
  }

  [[noreturn]] void fail(const std::string& key, int line, const std::string& what) const {
    throw ScenarioError(where(key, line) + "key '" + key + "': " + what);
  }
  [[noreturn]] void fail(const std::string& key, const Node& n, const std::string& what) const {
    fail(key, nodeLine(n) > 0 ? nodeLine(n) : lineOf(key), what);
  }
  [[noreturn]] void failAt(const std::string& key, const std::string& what) const {
    fail(key, lineOf(key), what);
  }

 private:
  std::string where(const std::string& key, int line) const {
    for (const auto& [okey, text] : overrides_) {
      if (key == okey || key.rfind(okey + ".", 0) == 0 || key.rfind(okey + "[", 0) == 0) {
        return origin_ + ": --set " + text + ": ";
      }
    }
    // A section blamed as a whole (a core refusal) names an override of a key inside it.
    for (const auto& [okey, text] : overrides_) {
      if (okey.rfind(key + ".", 0) == 0 && lines_.count(okey) == 0) {
        return origin_ + ": --set " + text + ": ";
      }
    }
    return origin_ + ":" + std::to_string(line) + ": ";
  }

  std::string origin_;
  std::map<std::string, std::string> overrides_;  // overridden key -> "key=value"
  std::map<std::string, int> lines_;              // full key -> 1-based line
  std::set<std::string> seen_;                    // keys present in the tree
};

// --- value parsers -----------------------------------------------------------------------

/// Accepted interval of a number, and its wording.
struct Range {
  double lo{-std::numeric_limits<double>::infinity()};
  double hi{std::numeric_limits<double>::infinity()};
  bool lo_open{false};
  bool hi_open{false};

  bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text() const {
    const bool has_lo = std::isfinite(lo);
    const bool has_hi = std::isfinite(hi);
    if (has_lo && has_hi) {
      return std::string(lo_open ? "(" : "[") + formatNumber(lo) + ", " + formatNumber(hi) +
             (hi_open ? ")" : "]");
    }
    if (has_lo) {
      return std::string(lo_open ? "> " : ">= ") + formatNumber(lo);
    }
    if (has_hi) {
      return std::string(hi_open ? "< " : "<= ") + formatNumber(hi);
    }
    return "any";
  }
};

inline Range positive() { return Range{0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range nonNegative() { return Range{0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range any() { return Range{}; }
inline Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }
inline Range openClosed(double lo, double hi) { return Range{lo, hi, true, false}; }

/// A finite number in `range`; integers (bounded by their own ranges) skip the magnitude bound.
double parseNumber(const Node& n, const std::string& key, const Context& ctx, const Range& range,
                   bool bounded = true);
long long parseInteger(const Node& n, const std::string& key, const Context& ctx, const Range& range);
bool parseBool(const Node& n, const std::string& key, const Context& ctx);
std::string parseString(const Node& n, const std::string& key, const Context& ctx);
Vec3<double> parseVec3(const Node& n, const std::string& key, Context& ctx);

template <class E>
std::string choiceText() {
  std::string text;
  for (const auto& [name, v] : detail::choices<E>()) {
    text += (text.empty() ? "" : "|") + std::string(name);
  }
  return text;
}

template <class E>
E parseChoice(const Node& n, const std::string& key, const Context& ctx) {
  if (n.IsScalar()) {
    for (const auto& [name, v] : detail::choices<E>()) {
      if (n.Scalar() == name) {
        return v;
      }
    }
  }
  ctx.fail(key, n, "must be one of " + choiceText<E>() + " (got " + shown(n) + ")");
}

/// Parse the map items of a list element against its own little key table.
void checkItemKeys(const Node& n, const std::string& key, Context& ctx,
                   const std::set<std::string>& allowed, const std::set<std::string>& required);

/// Most items a list key accepts: what the simulator can hold.
std::size_t listCapacity(const std::string& key);

/// A YAML list, each item parsed by `item(node, "key[i]", ctx)`.
template <class T, class ItemParser>
std::vector<T> parseList(const Node& n, const std::string& key, Context& ctx, const char* what, ItemParser item) {
  if (!n.IsSequence()) {
    ctx.fail(key, n, std::string("must be a list of ") + what + " (got " + shown(n) + ")");
  }
  // Refused before any item is parsed: a huge list fails at once, not after being read whole.
  const std::size_t capacity = listCapacity(key);
  if (n.size() > capacity) {
    ctx.failAt(key, "at most " + std::to_string(capacity) + " " + what + " (got " + std::to_string(n.size()) + ")");
  }
  std::vector<T> out;
  out.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string ikey = key + "[" + std::to_string(i) + "]";
    ctx.note(ikey, n[i]);
    out.push_back(item(n[i], ikey, ctx));
  }
  return out;
}

// --- the schema ----------------------------------------------------------------------------

template <class T>
using Ref = std::function<T&(Scenario&)>;
/// Several places one key sets: a file value that more than one core struct reads (a vehicle's
/// actuator limit is also its controllers' saturation). Their defaults must agree.
template <class T>
using Refs = std::vector<Ref<T>>;
using Parse = std::function<void(const Node&, const std::string&, Scenario&, Context&)>;
using Json = nlohmann::ordered_json;
/// The value of a key as the file would spell it (degrees for `*_deg` keys); it only reads the
/// scenario (the refs it goes through are the parser's, hence the non-const reference).
using Emit = std::function<Json(Scenario&)>;

/// One key of the format: its documentation row, whether it is required once its section is
/// present, the routine that parses and stores its value, and the one that writes it back.
struct Entry {
  KeyDoc doc;
  bool required{false};
  Parse parse;
  Emit emit;
};

Json jsonVec(const Vec3<double>& v);

/// A scenario with every default (the key table's documented defaults come from it).
Scenario& defaults();

/// The one default of the places a key sets (a schema error if they disagree).
double defaultOf(const std::string& key, const Refs<double>& refs);

Entry number(std::string key, std::string unit, Range range, const Refs<double>& refs, std::string meaning);
Entry number(std::string key, std::string unit, const Range& range, const Ref<double>& ref, std::string meaning);

/// The degrees to write for an angle stored in radians: among the doubles next to
/// radToDeg(rad), one that the loader's degToRad turns back into `rad` exactly, so a written
/// scenario loads back as the same one; radToDeg(rad) itself when none of them does.
double degreesOf(double rad);

/// A `*_deg` key stored in radians.
Entry degrees(std::string key, Range range_deg, const Refs<double>& refs_rad, std::string meaning);
Entry degrees(std::string key, const Range& range_deg, const Ref<double>& ref_rad, std::string meaning);

Entry boolean(std::string key, const Ref<bool>& ref, std::string meaning);
Entry text(std::string key, std::string def, const Ref<std::string>& ref, std::string meaning);
Entry vec3(std::string key, const Ref<Vec3<double>>& ref, std::string meaning);

template <class E>
Entry choice(std::string key, Ref<E> ref, std::string meaning) {
  KeyDoc doc{std::move(key), "one of " + choiceText<E>(), "-", detail::nameOf(ref(defaults())), choiceText<E>(),
             std::move(meaning)};
  return {doc, false, [ref](const Node& n, const std::string& k, Scenario& s, Context& c) {
            ref(s) = parseChoice<E>(n, k, c);
          },
          [ref](Scenario& s) { return Json(detail::nameOf(ref(s))); }};
}

Entry required(Entry e);
Entry withDefaultText(Entry e, std::string def);

/// The place in a `Scenario` a key sets, as a `Ref` (the key table's rows).
#define AUVLOS_REF(member) ([](Scenario& s) -> auto& { return s.member; })

/// Every key of the format, in the order of the docs table (keys.cpp).
const std::vector<Entry>& schema();
/// Append the `vehicle:` keys to the table (keys_vehicle.cpp).
void vehicleKeys(std::vector<Entry>& t);

// --- the walker ---------------------------------------------------------------------------

const Entry* findEntry(const std::string& key);
bool isSection(const std::string& key);
std::string parentOf(const std::string& key);

/// Walks a YAML map: a key in the table is parsed by its entry, a section is walked,
/// anything else is an unknown key.
void walk(const Node& map, const std::string& prefix, Scenario& s, Context& ctx);
/// A required key missing from a section that is present.
void checkRequired(const Context& ctx);

// --- the checks that involve several keys (cross_checks.cpp) -------------------------------

/// The one path source, the vehicle's geometry, the waypoints' segments against the
/// acceptance radius, the planner's goal, the log rate and the time limit.
void checkCrossKeys(Scenario& s, const Context& ctx);

}  // namespace auvlos::sim::loader
