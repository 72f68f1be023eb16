/// @file
/// Schema-driven scenario loader: one table of keys (`schema()`), one walker (`Walker`),
/// then the checks that involve several keys (`checkCrossKeys`).
#include "auvlos/sim/scenario/loader.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "auvlos/sim/log/input_file.hpp"
#include "auvlos/sim/log/version.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "choices.hpp"

namespace auvlos::sim {

const char* toString(PathSource v) noexcept { return detail::nameOf(v); }
const char* toString(LosLaw v) noexcept { return detail::nameOf(v); }
const char* toString(HeadingLaw v) noexcept { return detail::nameOf(v); }
const char* toString(Integrator v) noexcept { return detail::nameOf(v); }
const char* toString(FieldShape v) noexcept { return detail::nameOf(v); }
const char* toString(VerticalControl v) noexcept { return detail::nameOf(v); }

namespace {

using YAML::Node;

// Input limits (docs/input-limits.md).
constexpr std::size_t kMaxScenarioBytes = std::size_t{256} * 1024;  ///< largest scenario file read [bytes]
constexpr double kScenarioMaxCoordinate_m = 1e6;        ///< bound on |x|, |y|, |z| of every point [m]
constexpr std::size_t kScenarioMaxFaults = 256;         ///< most scheduled navigation faults
constexpr double kScenarioMaxSteps = 1e9;               ///< most simulation steps, sim.t_max_s / sim.dt_s
constexpr double kScenarioMaxMagnitude = 1e9;           ///< bound on |v| of every number: squares stay finite

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string formatVec(const Vec3<double>& v) {
  return "[" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + "]";
}

/// Longest value quoted back in a message [bytes].
constexpr std::size_t kMaxShownBytes = 80;

/// What the user wrote, for "(got ...)" in messages: on one line (a block-style value is
/// shown in flow style, line breaks of a scalar as \n) and cut after kMaxShownBytes.
std::string shown(const Node& n) {
  if (!n || n.IsNull()) {
    return "nothing";
  }
  if (n.IsScalar()) {
    return printable(n.Scalar(), kMaxShownBytes);
  }
  YAML::Emitter out;
  out << YAML::Flow << n;
  return printable(out.c_str(), kMaxShownBytes);
}

/// A scalar quoted back in a message, on one line.
std::string scalarText(const Node& n) { return printable(n.Scalar(), kMaxShownBytes); }

int nodeLine(const Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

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

Range positive() { return Range{0.0, std::numeric_limits<double>::infinity(), true, false}; }
Range nonNegative() { return Range{0.0, std::numeric_limits<double>::infinity(), false, false}; }
Range any() { return Range{}; }
Range closed(double lo, double hi) { return Range{lo, hi, false, false}; }
Range openClosed(double lo, double hi) { return Range{lo, hi, true, false}; }

/// A finite number in `range`; integers (bounded by their own ranges) skip the magnitude bound.
double parseNumber(const Node& n, const std::string& key, const Context& ctx, const Range& range,
                   bool bounded = true) {
  if (!n.IsScalar()) {
    ctx.fail(key, n, "must be a number (got " + shown(n) + ")");
  }
  double v = 0.0;
  if (!YAML::convert<double>::decode(n, v)) {
    ctx.fail(key, n, "must be a number (got '" + scalarText(n) + "')");
  }
  if (!std::isfinite(v)) {
    ctx.fail(key, n, "must be finite (got " + scalarText(n) + ")");
  }
  if (!range.contains(v)) {
    ctx.fail(key, n, "must be " + range.text() + " (got " + scalarText(n) + ")");
  }
  if (bounded && std::fabs(v) > kScenarioMaxMagnitude) {
    ctx.fail(key, n, "must be at most " + formatNumber(kScenarioMaxMagnitude) + " in magnitude (got " + scalarText(n) +
                         ")");
  }
  return v;
}

long long parseInteger(const Node& n, const std::string& key, const Context& ctx,
                       const Range& range) {
  const double v = parseNumber(n, key, ctx, any(), false);
  if (v != std::floor(v) || std::fabs(v) > 9.0e15) {
    ctx.fail(key, n, "must be an integer (got " + scalarText(n) + ")");
  }
  if (!range.contains(v)) {
    ctx.fail(key, n, "must be " + range.text() + " (got " + scalarText(n) + ")");
  }
  return static_cast<long long>(v);
}

bool parseBool(const Node& n, const std::string& key, const Context& ctx) {
  bool v = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
    ctx.fail(key, n, "must be true or false (got " + shown(n) + ")");
  }
  return v;
}

std::string parseString(const Node& n, const std::string& key, const Context& ctx) {
  if (!n.IsScalar()) {
    ctx.fail(key, n, "must be a string (got " + shown(n) + ")");
  }
  const std::string& v = n.Scalar();
  if (v.find('\0') != std::string::npos) {
    ctx.fail(key, n, "must not contain a NUL character (at byte " + std::to_string(v.find('\0')) + ")");
  }
  if (const std::string problem = utf8Problem(v); !problem.empty()) {
    ctx.fail(key, n, "the text " + problem);
  }
  return v;
}

Vec3<double> parseVec3(const Node& n, const std::string& key, Context& ctx) {
  if (!n.IsSequence() || n.size() != 3) {
    ctx.fail(key, n, "must be a list of 3 numbers [x, y, z] (got " + shown(n) + ")");
  }
  Vec3<double> v;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string ikey = key + "[" + std::to_string(i) + "]";
    ctx.note(ikey, n[i]);
    v[static_cast<Eigen::Index>(i)] =
        parseNumber(n[i], ikey, ctx, closed(-kScenarioMaxCoordinate_m, kScenarioMaxCoordinate_m));
  }
  return v;
}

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
                   const std::set<std::string>& allowed, const std::set<std::string>& required) {
  std::set<std::string> present;
  for (const auto& kv : n) {
    const std::string name = kv.first.Scalar();
    const std::string ikey = key + "." + name;
    if (allowed.count(name) == 0) {
      ctx.fail(ikey, kv.first, "unknown key");
    }
    if (!present.insert(name).second) {
      ctx.fail(ikey, kv.first, "duplicate key");
    }
    ctx.note(ikey, kv.second);
  }
  for (const auto& name : required) {
    if (present.count(name) == 0) {
      ctx.fail(key + "." + name, n, "missing required value");
    }
  }
}

/// Most items a list key accepts: what the simulator can hold.
std::size_t listCapacity(const std::string& key) {
  if (key == "waypoints") {
    return kSimMaxWaypoints;
  }
  if (key == "planner.obstacles") {
    return kSimMaxObstacles;
  }
  return kScenarioMaxFaults;
}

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

/// The speed commands' range, for a leg's `speed_mps` and the top-level `speed_mps` alike.
Range speedCommandRange() { return openClosed(0.0, kMaxSpeedCommand_mps); }

ScenarioWaypoint parseWaypoint(const Node& item, const std::string& key, Context& ctx) {
  ScenarioWaypoint wp;
  if (!item.IsMap()) {
    wp.pos_ned_m = parseVec3(item, key, ctx);
    return wp;
  }
  checkItemKeys(item, key, ctx, {"pos", "speed_mps"}, {"pos"});
  wp.pos_ned_m = parseVec3(item["pos"], key + ".pos", ctx);
  if (item["speed_mps"]) {
    wp.speed_mps = parseNumber(item["speed_mps"], key + ".speed_mps", ctx, speedCommandRange());
  }
  return wp;
}

ScenarioObstacle parseObstacle(const Node& item, const std::string& key, Context& ctx) {
  if (!item.IsMap()) {
    ctx.fail(key, item, "must be a map {center: [x, y, z], radius_m: r} (got " + shown(item) + ")");
  }
  checkItemKeys(item, key, ctx, {"center", "radius_m"}, {"center", "radius_m"});
  ScenarioObstacle ob;
  ob.center_ned_m = parseVec3(item["center"], key + ".center", ctx);
  ob.radius_m = parseNumber(item["radius_m"], key + ".radius_m", ctx, positive());
  return ob;
}

NavFault parseFault(const Node& item, const std::string& key, Context& ctx) {
  if (!item.IsMap()) {
    ctx.fail(key, item, "must be a map {type: drop|freeze|nan|jump, t_s: t, duration_s: d} (got " + shown(item) + ")");
  }
  checkItemKeys(item, key, ctx, {"type", "t_s", "duration_s", "offset_m"}, {"type", "t_s", "duration_s"});
  NavFault f;
  f.type = parseChoice<NavFaultType>(item["type"], key + ".type", ctx);
  f.t_s = parseNumber(item["t_s"], key + ".t_s", ctx, nonNegative());
  f.duration_s = parseNumber(item["duration_s"], key + ".duration_s", ctx, positive());
  if (f.type == NavFaultType::kJump) {
    if (!item["offset_m"]) {
      ctx.fail(key + ".offset_m", item, "missing required value (a jump needs its offset)");
    }
    f.offset_m = parseVec3(item["offset_m"], key + ".offset_m", ctx);
  } else if (item["offset_m"]) {
    ctx.fail(key + ".offset_m", item["offset_m"], "only a jump has an offset");
  }
  return f;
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

Json jsonVec(const Vec3<double>& v) { return Json::array({v.x(), v.y(), v.z()}); }

Scenario& defaults() {
  static Scenario d;
  return d;
}

/// The one default of the places a key sets (a schema error if they disagree).
double defaultOf(const std::string& key, const Refs<double>& refs) {
  const double d = refs.front()(defaults());
  for (const auto& r : refs) {
    if (r(defaults()) != d) {
      throw std::logic_error("scenario schema: the places key '" + key + "' sets have different defaults");
    }
  }
  return d;
}

Entry number(std::string key, std::string unit, Range range, const Refs<double>& refs, std::string meaning) {
  const double def = defaultOf(key, refs);
  KeyDoc doc{std::move(key), "number", std::move(unit), formatNumber(def), range.text(), std::move(meaning)};
  return {doc, false, [range, refs](const Node& n, const std::string& k, Scenario& s, Context& c) {
            const double v = parseNumber(n, k, c, range);
            for (const auto& r : refs) {
              r(s) = v;
            }
          },
          [ref = refs.front()](Scenario& s) { return Json(ref(s)); }};
}
Entry number(std::string key, std::string unit, const Range& range, const Ref<double>& ref, std::string meaning) {
  return number(std::move(key), std::move(unit), range, Refs<double>{ref}, std::move(meaning));
}

/// The degrees to write for an angle stored in radians: among the doubles next to
/// radToDeg(rad), one that the loader's degToRad turns back into `rad` exactly, so a written
/// scenario loads back as the same one; radToDeg(rad) itself when none of them does.
double degreesOf(double rad) {
  const double deg = radToDeg(rad);
  double below = deg;
  double above = deg;
  for (int i = 0; i < 8; ++i) {
    if (degToRad(below) == rad) {
      return below;
    }
    if (degToRad(above) == rad) {
      return above;
    }
    below = std::nextafter(below, -std::numeric_limits<double>::infinity());
    above = std::nextafter(above, std::numeric_limits<double>::infinity());
  }
  return deg;
}

/// A `*_deg` key stored in radians.
Entry degrees(std::string key, Range range_deg, const Refs<double>& refs_rad, std::string meaning) {
  const double def = defaultOf(key, refs_rad);
  KeyDoc doc{std::move(key), "number", "deg", formatNumber(radToDeg(def)), range_deg.text(), std::move(meaning)};
  return {doc, false, [range_deg, refs_rad](const Node& n, const std::string& k, Scenario& s, Context& c) {
            const double v = degToRad(parseNumber(n, k, c, range_deg));
            for (const auto& r : refs_rad) {
              r(s) = v;
            }
          },
          [ref = refs_rad.front()](Scenario& s) { return Json(degreesOf(ref(s))); }};
}
Entry degrees(std::string key, const Range& range_deg, const Ref<double>& ref_rad, std::string meaning) {
  return degrees(std::move(key), range_deg, Refs<double>{ref_rad}, std::move(meaning));
}

Entry boolean(std::string key, const Ref<bool>& ref, std::string meaning) {
  KeyDoc doc{std::move(key), "bool", "-", ref(defaults()) ? "true" : "false", "true, false", std::move(meaning)};
  return {doc, false, [ref](const Node& n, const std::string& k, Scenario& s, Context& c) {
            ref(s) = parseBool(n, k, c);
          },
          [ref](Scenario& s) { return Json(ref(s)); }};
}

Entry text(std::string key, std::string def, const Ref<std::string>& ref, std::string meaning) {
  KeyDoc doc{std::move(key), "string", "-", std::move(def), "any", std::move(meaning)};
  return {doc, false, [ref](const Node& n, const std::string& k, Scenario& s, Context& c) {
            ref(s) = parseString(n, k, c);
          },
          [ref](Scenario& s) { return Json(ref(s)); }};
}

Entry vec3(std::string key, const Ref<Vec3<double>>& ref, std::string meaning) {
  KeyDoc doc{std::move(key), "[x, y, z]", "m", formatVec(ref(defaults())), "each in [-1e6, 1e6]", std::move(meaning)};
  return {doc, false, [ref](const Node& n, const std::string& k, Scenario& s, Context& c) {
            ref(s) = parseVec3(n, k, c);
          },
          [ref](Scenario& s) { return jsonVec(ref(s)); }};
}

template <class E>
Entry choice(std::string key, Ref<E> ref, std::string meaning) {
  KeyDoc doc{std::move(key), "one of " + choiceText<E>(), "-", detail::nameOf(ref(defaults())), choiceText<E>(),
             std::move(meaning)};
  return {doc, false, [ref](const Node& n, const std::string& k, Scenario& s, Context& c) {
            ref(s) = parseChoice<E>(n, k, c);
          },
          [ref](Scenario& s) { return Json(detail::nameOf(ref(s))); }};
}

Entry required(Entry e) {
  e.required = true;
  e.doc.def = "required";
  return e;
}

Entry withDefaultText(Entry e, std::string def) {
  e.doc.def = std::move(def);
  return e;
}

/// The four keys of a sliding-mode block under `prefix`: the gains of a core SMC controller's
/// parameters (HeadingSmc::Params or PitchSmc::Params, which name them alike).
template <class Params>
void smcKeys(std::vector<Entry>& t, const std::string& prefix, const Ref<Params>& params, const std::string& axis) {
  const auto field = [params](double Params::*m) -> Ref<double> {
    return [params, m](Scenario& s) -> double& { return params(s).*m; };
  };
  t.push_back(number(prefix + ".lambda_radps", "1/s", positive(), field(&Params::lambda_radps),
                     axis + " error-dynamics bandwidth lambda"));
  t.push_back(number(prefix + ".damping_gain", "-", nonNegative(), field(&Params::damping_gain),
                     axis + " linear gain K_d on the sliding variable"));
  t.push_back(number(prefix + ".switching_gain_radps", "rad/s", nonNegative(), field(&Params::switching_gain_radps),
                     axis + " switching gain K_sigma"));
  t.push_back(number(prefix + ".boundary_layer_radps", "rad/s", positive(), field(&Params::boundary_layer_radps),
                     axis + " boundary-layer thickness phi"));
}

/// The keys of an angle reference model under `prefix` (rates in deg/s in the file), set in
/// every controller of the axis that has one (the heading's SMC and LQR share the key).
void referenceKeys(std::vector<Entry>& t, const std::string& prefix,
                   const std::vector<Ref<AngleReferenceModel<double>::Params>>& refs, const std::string& axis) {
  using RefParams = AngleReferenceModel<double>::Params;
  const auto field = [&refs](double RefParams::*m) {
    Refs<double> out;
    for (const auto& ref : refs) {
      out.push_back([ref, m](Scenario& s) -> double& { return ref(s).*m; });
    }
    return out;
  };
  t.push_back(number(prefix + ".natural_frequency_radps", "rad/s", positive(), field(&RefParams::natural_frequency_radps),
                     axis + " reference model natural frequency"));
  t.push_back(number(prefix + ".damping_ratio", "-", positive(), field(&RefParams::damping_ratio),
                     axis + " reference model damping ratio"));
  t.push_back(degrees(prefix + ".rate_limit_deg_s", openClosed(0, 90), field(&RefParams::rate_limit_radps),
                      axis + " reference model rate limit"));
  t.back().doc.unit = "deg/s";
  t.push_back(degrees(prefix + ".accel_limit_deg_s2", openClosed(0, 90), field(&RefParams::accel_limit_radps2),
                      axis + " reference model acceleration limit"));
  t.back().doc.unit = "deg/s^2";
}

#define AUVLOS_REF(member) ([](Scenario& s) -> auto& { return s.member; })

/// A member of some of the torpedo's fins.
Refs<double> finRefs(const std::vector<std::size_t>& fins, double TorpedoFin::*m) {
  Refs<double> out;
  for (const std::size_t k : fins) {
    out.push_back([k, m](Scenario& s) -> double& { return s.vehicle.torpedo.fins[k].*m; });
  }
  return out;
}

Refs<double> joined(Refs<double> a, const Refs<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// The `vehicle:` keys. A key both models have sets both (only the chosen one flies); the
/// torpedo's rudders are its fins 1 and 2, its stern planes fins 3 and 4.
void vehicleKeys(std::vector<Entry>& t) {
  const std::vector<std::size_t> kAll{0, 1, 2, 3};
  const std::vector<std::size_t> kRudders{0, 1};
  const std::vector<std::size_t> kSternPlanes{2, 3};
  // An actuator limit is the plant's and the saturation of the controllers driving it.
  t.push_back(degrees("vehicle.rudder_limit_deg", openClosed(0, 45),
                      joined({AUVLOS_REF(vehicle.params.rudder_limit_rad), AUVLOS_REF(mission.control.heading_smc.rudder_limit_rad),
                              AUVLOS_REF(mission.control.heading_lqr.rudder_limit_rad)},
                             finRefs(kRudders, &TorpedoFin::limit_rad)),
                      "rudder deflection limit |delta_r| (plant and heading controller; torpedo: fins 1 and 2)"));
  t.push_back(degrees("vehicle.stern_plane_limit_deg", openClosed(0, 45),
                      joined({AUVLOS_REF(vehicle.params.stern_plane_limit_rad),
                              AUVLOS_REF(mission.control.pitch.stern_plane_limit_rad)},
                             finRefs(kSternPlanes, &TorpedoFin::limit_rad)),
                      "stern-plane deflection limit |delta_s| (plant and pitch controller; torpedo: fins 3 and 4)"));
  t.push_back(number("vehicle.rpm_limit", "rpm", openClosed(0, 3000),
                     {AUVLOS_REF(vehicle.params.rpm_limit), AUVLOS_REF(vehicle.torpedo.hull.rpm_limit),
                      AUVLOS_REF(mission.control.speed.rpm_limit)},
                     "propeller speed limit |n| (plant and speed controller; the torpedo's thrust saturates there)"));
  t.push_back(number("vehicle.net_buoyancy_n", "N", closed(-50, 50),
                     {AUVLOS_REF(vehicle.params.net_buoyancy_n), AUVLOS_REF(vehicle.torpedo.hull.net_buoyancy_n)},
                     "B - W (> 0 floats up)"));
  // Geometry: mass, inertia, added mass, damping and hull lift/drag are derived from it.
  t.push_back(number("vehicle.length_m", "m", closed(0.5, 10),
                     {AUVLOS_REF(vehicle.params.length_m), AUVLOS_REF(vehicle.torpedo.hull.length_m)},
                     "hull length L (spheroid hull: mass, inertia, added mass, damping derived; fins at -L/2)"));
  t.push_back(number("vehicle.diameter_m", "m", closed(0.05, 1),
                     {AUVLOS_REF(vehicle.params.diameter_m), AUVLOS_REF(vehicle.torpedo.hull.diameter_m)},
                     "hull diameter d, at most L/4"));
  t.push_back(number("vehicle.cg_z_m", "m", openClosed(0, 0.5),
                     {AUVLOS_REF(vehicle.params.cg_body_m.z()), AUVLOS_REF(vehicle.torpedo.hull.cg_body_m.z())},
                     "centre of gravity below the centre of buoyancy z_g (roll and pitch stiffness)"));
  t.push_back(number("vehicle.fin_area_m2", "m^2", openClosed(0, 0.2),
                     joined({AUVLOS_REF(vehicle.params.fin_area_m2)}, finRefs(kAll, &TorpedoFin::area_m2)),
                     "area of one fin"));
  t.push_back(number("vehicle.rudder_lift_slope", "1/rad", openClosed(0, 5),
                     joined({AUVLOS_REF(vehicle.params.rudder_lift_slope)}, finRefs(kRudders, &TorpedoFin::lift_slope)),
                     "rudder lift slope CL_delta_r (torpedo: fins 1 and 2)"));
  t.push_back(number("vehicle.stern_plane_lift_slope", "1/rad", openClosed(0, 5),
                     joined({AUVLOS_REF(vehicle.params.stern_plane_lift_slope)},
                            finRefs(kSternPlanes, &TorpedoFin::lift_slope)),
                     "stern-plane lift slope CL_delta_s (torpedo: fins 3 and 4)"));
  t.push_back(number("vehicle.fin_time_constant_s", "s", openClosed(0, 5),
                     joined({AUVLOS_REF(vehicle.params.fin_time_constant_s)}, finRefs(kAll, &TorpedoFin::time_constant_s)),
                     "first-order lag T_delta of every fin"));
  t.push_back(number("vehicle.propeller_diameter_m", "m", openClosed(0, 1),
                     {AUVLOS_REF(vehicle.params.propeller_diameter_m), AUVLOS_REF(vehicle.torpedo.hull.propeller_diameter_m)},
                     "propeller diameter D_p"));
  t.push_back(number("vehicle.remus100.propeller_time_constant_s", "s", openClosed(0, 10),
                     AUVLOS_REF(vehicle.params.propeller_time_constant_s), "REMUS 100 propeller lag T_n"));
  t.push_back(number("vehicle.torpedo.propeller_time_constant_s", "s", openClosed(0, 10),
                     AUVLOS_REF(vehicle.torpedo.hull.propeller_time_constant_s),
                     "torpedo propeller lag T_n (the published torpedo's 0.1 s)"));
  t.push_back(number("vehicle.torpedo.fin_radius_m", "m", closed(0, 1), finRefs(kAll, &TorpedoFin::radius_m),
                     "distance c of each fin's centre of pressure from the hull axis"));
  t.push_back(number("vehicle.torpedo.fin_x_from_tail_m", "m", closed(0, 10), finRefs(kAll, &TorpedoFin::x_from_tail_m),
                     "fins' centre of pressure forward of the tail (x = -L/2 + this), less than length_m"));
  t.push_back(number("vehicle.torpedo.propeller_roll_torque_factor", "-", closed(0, 1),
                     AUVLOS_REF(vehicle.torpedo.propeller_roll_torque_factor),
                     "roll moment per propeller torque (the published 1/10)"));
  t.push_back(choice<FinSpeed>("vehicle.torpedo.fin_speed", AUVLOS_REF(vehicle.torpedo.fin_speed),
                               "fin in-plane speed: published sum of squares, or projected (corrected; differs "
                               "only off the 90-degree mounts)"));
  // The tail's roll: every fin's mount angle turned by the same angle (0 = cross, 45 = X tail).
  t.push_back({{"vehicle.torpedo.tail_roll_deg", "number", "deg", "0", "[-90, 90]",
                "fin mount angles turned about x: 0 = cross tail (fins at 270, 90, 180, 0 deg), 45 = X tail"},
               false,
               [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                 const double roll = degToRad(parseNumber(n, k, c, closed(-90, 90)));
                 const auto fins = torpedoDefaultFins();
                 for (std::size_t i = 0; i < fins.size(); ++i) {
                   s.vehicle.torpedo.fins[i].mount_angle_rad = fins[i].mount_angle_rad + roll;
                 }
               },
               [](Scenario& s) { return Json(degreesOf(s.vehicle.torpedo.fins[3].mount_angle_rad)); }});
}


const std::vector<Entry>& schema() {
  static const std::vector<Entry> table = [] {
    const double kHuge = 1e9;
    std::vector<Entry> t;
    t.push_back(withDefaultText(text("name", "", AUVLOS_REF(name), "scenario name (summary, plots)"),
                                "file stem"));
    t.push_back(text("description", "", AUVLOS_REF(description), "free text"));
    // vehicle
    t.push_back(choice<VehicleModel>("vehicle.model", AUVLOS_REF(vehicle.model),
                                     "plant model: REMUS 100, or the torpedo with four fins (docs/simulator.md)"));
    vehicleKeys(t);
    // initial state
    t.push_back(vec3("initial.position_ned_m", AUVLOS_REF(initial.pos_ned_m), "start position, NED (z = depth)"));
    t.push_back(degrees("initial.heading_deg", closed(-360, 360), AUVLOS_REF(initial.heading_rad),
                        "start heading psi (0 = north, 90 = east)"));
    t.push_back(degrees("initial.pitch_deg", closed(-60, 60), AUVLOS_REF(initial.pitch_rad),
                        "start pitch theta (> 0 nose up)"));
    t.push_back(number("initial.speed_mps", "m/s", closed(0, 5), AUVLOS_REF(initial.speed_mps), "start surge speed u"));
    // path sources
    t.push_back({{"waypoints", "list of [x, y, z] or {pos: [x, y, z], speed_mps: u}", "m", "-",
                  ">= 2 waypoints, segments >= 1 m",
                  "waypoints flown by LOS guidance (one of waypoints, planner, path_field)"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.waypoints = parseList<ScenarioWaypoint>(n, k, c, "waypoints", parseWaypoint);
                 },
                 [](Scenario& s) {
                   Json list = Json::array();
                   for (const auto& w : s.waypoints) {
                     // A leg without its own speed flies speed_mps: written as flown.
                     const double speed = w.speed_mps > 0.0 ? w.speed_mps : s.mission.guidance.default_speed_mps;
                     list.push_back(Json{{"pos", jsonVec(w.pos_ned_m)}, {"speed_mps", speed}});
                   }
                   return list;
                 }});
    t.push_back(withDefaultText(vec3("planner.start_ned_m", AUVLOS_REF(planner.start_ned_m), "plan start"),
                                "initial.position_ned_m"));
    t.back().parse = [](const Node& n, const std::string& k, Scenario& s, Context& c) {
      s.planner.start_ned_m = parseVec3(n, k, c);
      s.planner.has_start = true;
    };
    t.back().emit = [](Scenario& s) {
      return jsonVec(s.planner.has_start ? s.planner.start_ned_m : s.initial.pos_ned_m);
    };
    t.push_back(required(vec3("planner.goal_ned_m", AUVLOS_REF(planner.goal_ned_m), "plan goal")));
    t.push_back({{"planner.obstacles", "list of {center: [x, y, z], radius_m: r}", "m", "[]", "radius_m > 0",
                  "spherical obstacles"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.planner.obstacles = parseList<ScenarioObstacle>(n, k, c, "obstacles", parseObstacle);
                 },
                 [](Scenario& s) {
                   Json list = Json::array();
                   for (const auto& o : s.planner.obstacles) {
                     list.push_back(Json{{"center", jsonVec(o.center_ned_m)}, {"radius_m", o.radius_m}});
                   }
                   return list;
                 }});
    t.push_back(number("planner.attractive_gain", "-", positive(), AUVLOS_REF(planner.field.attractive_gain),
                       "attractive gain zeta of U_att"));
    t.push_back(number("planner.conic_distance_m", "m", positive(), AUVLOS_REF(planner.field.switch_distance_m),
                       "distance d* where U_att turns from quadratic to conic"));
    t.push_back(number("planner.repulsive_gain", "-", positive(), AUVLOS_REF(planner.field.repulsive_gain),
                       "repulsive gain eta of U_rep"));
    t.push_back(number("planner.influence_m", "m", positive(), AUVLOS_REF(planner.field.influence_distance_m),
                       "influence distance rho0 of each obstacle"));
    t.push_back(number("planner.step_m", "m", openClosed(0, 100), AUVLOS_REF(planner.plan.step_m),
                       "streamline step ds"));
    t.push_back(number("planner.waypoint_spacing_m", "m", positive(), AUVLOS_REF(planner.plan.max_spacing_m),
                       "spacing of the waypoints taken from the streamline"));
    t.push_back(number("planner.goal_tolerance_m", "m", positive(), AUVLOS_REF(planner.plan.goal_tolerance_m),
                       "the plan ends this close to the goal"));
    t.push_back(number("planner.min_force", "-", positive(), AUVLOS_REF(planner.plan.min_force),
                       "|F| below this away from the goal is a local minimum"));
    t.push_back({{"planner.max_steps", "integer", "-", std::to_string(defaults().planner.plan.max_steps),
                  "[1, 1000000]", "streamline step budget"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.planner.plan.max_steps = static_cast<std::size_t>(parseInteger(n, k, c, closed(1, 1e6)));
                 },
                 [](Scenario& s) { return Json(s.planner.plan.max_steps); }});
    t.push_back({{"planner.stall_window_steps", "integer", "-", std::to_string(defaults().planner.plan.stall_window_steps),
                  "[2, 1000000]", "stall check: steps per window W"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.planner.plan.stall_window_steps = static_cast<std::size_t>(parseInteger(n, k, c, closed(2, 1e6)));
                 },
                 [](Scenario& s) { return Json(s.planner.plan.stall_window_steps); }});
    t.push_back(number("planner.stall_fraction", "-", Range{0, 1, true, true}, AUVLOS_REF(planner.plan.stall_fraction),
                       "stalled when the net displacement over a window is below this times W * step_m"));
    t.push_back(degrees("planner.max_heading_change_deg", openClosed(0, 180),
                        AUVLOS_REF(planner.plan.max_heading_change_rad), "streamline turn that starts a new waypoint"));
    t.push_back(number("planner.min_segment_m", "m", positive(), AUVLOS_REF(planner.plan.min_segment_m),
                       "shortest planned segment (capped at waypoint_spacing_m)"));
    t.push_back(required(choice<FieldShape>("path_field.shape", AUVLOS_REF(path_field.shape),
                                            "vector field: straight line or circular orbit")));
    t.push_back(vec3("path_field.origin_ned_m", AUVLOS_REF(path_field.origin_ned_m),
                     "line: a point on it; orbit: its centre (z ignored, see depth_m)"));
    t.push_back(degrees("path_field.course_deg", closed(-360, 360), AUVLOS_REF(path_field.course_rad),
                        "line: its course chi_q"));
    t.push_back(number("path_field.radius_m", "m", positive(), AUVLOS_REF(path_field.radius_m), "orbit radius rho"));
    t.push_back(boolean("path_field.clockwise", AUVLOS_REF(path_field.clockwise), "orbit direction seen from above"));
    t.push_back(degrees("path_field.chi_inf_deg", openClosed(0, 90), AUVLOS_REF(mission.line.approach_angle_rad),
                        "line: course offset far from the line chi_inf"));
    t.push_back({{"path_field.k", "number", "1/m (line), - (orbit)",
                  formatNumber(defaults().mission.line.gain_per_m) + " (line), " +
                      formatNumber(defaults().mission.orbit.gain) + " (orbit)",
                  "> 0", "convergence gain k of the field"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   const double v = parseNumber(n, k, c, positive());
                   s.mission.line.gain_per_m = v;  // the shape decides which field flies
                   s.mission.orbit.gain = v;
                 },
                 [](Scenario& s) {
                   return Json(s.path_field.shape == FieldShape::kLine ? s.mission.line.gain_per_m : s.mission.orbit.gain);
                 }});
    t.push_back(number("path_field.depth_m", "m", closed(0, 100), AUVLOS_REF(path_field.depth_m), "depth held"));
    t.push_back(number("path_field.length_m", "m", positive(), AUVLOS_REF(path_field.length_m),
                       "mission ends after this distance flown along the path"));
    t.push_back(number("speed_mps", "m/s", speedCommandRange(), AUVLOS_REF(mission.guidance.default_speed_mps),
                       "desired surge speed u_d (legs without their own, and path_field missions)"));
    // guidance
    t.push_back(choice<LosLaw>("guidance.law", AUVLOS_REF(mission.guidance.horizontal.law),
                                    "LOS, integral LOS or adaptive LOS (current compensation); both axes "
                                    "unless vertical_law is given"));
    t.push_back(withDefaultText(choice<LosLaw>("guidance.vertical_law", AUVLOS_REF(mission.guidance.vertical.law),
                                               "law of the vertical axis (overrides guidance.law there)"),
                                "guidance.law"));
    t.push_back(number("guidance.lookahead_m", "m", positive(), AUVLOS_REF(mission.guidance.lookahead_h_m),
                       "horizontal look-ahead distance Delta_h"));
    t.push_back(number("guidance.lookahead_vertical_m", "m", positive(), {AUVLOS_REF(mission.guidance.lookahead_v_m), AUVLOS_REF(mission.line.vertical.lookahead_m),
                        AUVLOS_REF(mission.orbit.vertical.lookahead_m)},
                       "vertical look-ahead distance Delta_v (also of path_field depth keeping)"));
    t.push_back(choice<VerticalMode>("guidance.vertical", AUVLOS_REF(mission.guidance.vertical_mode),
                                     "vertical LOS: coupled (seed eq. 10b) or decoupled"));
    t.push_back(degrees("guidance.max_pitch_deg", Range{0, 90, true, true}, {AUVLOS_REF(mission.guidance.max_pitch_rad), AUVLOS_REF(mission.line.vertical.max_pitch_rad),
                         AUVLOS_REF(mission.orbit.vertical.max_pitch_rad)},
                        "limit of the pitch command |theta_d| (also of path_field depth keeping)"));
    t.push_back(choice<SwitchRule>("guidance.switching", AUVLOS_REF(mission.guidance.switch_rule),
                                   "waypoint switching: along-track fraction p* >= 1, remaining along-track "
                                   "distance <= R, sphere of radius R, or turn anticipation at the wheel-over "
                                   "point turn_radius_m x tan(turn / 2) before the waypoint (at most half the leg)"));
    t.push_back(number("guidance.acceptance_radius_m", "m", positive(), AUVLOS_REF(mission.guidance.switch_radius_m),
                       "acceptance radius R: a waypoint is reached when the vehicle comes within R of it (3-D), "
                       "else passed; the radius/sphere rules switch at R (then shorter than every segment)"));
    t.push_back(number("guidance.turn_radius_m", "m", positive(), AUVLOS_REF(mission.guidance.turn_radius_m),
                       "radius of the turn the wheel_over rule anticipates (REMUS 100: 21 m at full rudder, "
                       "24.8 m at 1.3 m/s and the 3 deg/s heading rate limit)"));
    t.push_back(number("guidance.integral_gain_mps", "m/s", nonNegative(),
                       {AUVLOS_REF(mission.guidance.horizontal.integral_gain), AUVLOS_REF(mission.guidance.vertical.integral_gain)},
                       "ILOS integral gain kappa (both axes)"));
    t.push_back(number("guidance.adaptive_gain_h", "1/(m s)", nonNegative(),
                       AUVLOS_REF(mission.guidance.horizontal.adaptive_gain), "ALOS horizontal adaptation gain gamma_h"));
    t.push_back(number("guidance.adaptive_gain_v", "1/(m s)", nonNegative(),
                       AUVLOS_REF(mission.guidance.vertical.adaptive_gain), "ALOS vertical adaptation gain gamma_v"));
    t.push_back(degrees("guidance.crab_bound_deg", Range{0, 90, true, true},
                        {AUVLOS_REF(mission.guidance.horizontal.crab_bound_rad), AUVLOS_REF(mission.guidance.vertical.crab_bound_rad)},
                        "bound M of the ALOS crab estimates (both axes)"));
    t.push_back(number("guidance.capture_m", "m", positive(), AUVLOS_REF(capture_m),
                       "|y_e| and |z_e| below this count as captured (summary statistics start there)"));
    t.push_back(number("guidance.monitor.max_track_error_m", "m", positive(),
                       AUVLOS_REF(mission.guidance.divergence.max_track_error_m),
                       "divergence: capture bound on |e| = sqrt(y_e^2 + z_e^2); once captured, |e| above this "
                       "and not decreased over track_error_time_s is divergence"));
    t.push_back(number("guidance.monitor.track_error_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.track_error_time_s),
                       "divergence: window over which a large |e| must decrease"));
    t.push_back(number("guidance.monitor.min_progress_mps", "m/s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.min_progress_mps),
                       "divergence: least mean gain of x_e - |e| (advance along or closing on the leg) over a window"));
    t.push_back(number("guidance.monitor.progress_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.progress_time_s),
                       "divergence: progress window once the leg is captured"));
    t.push_back(number("guidance.monitor.approach_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.approach_time_s),
                       "divergence: progress window before capture and after a switch (a 180 deg turn-around fits)"));
    t.push_back(number("guidance.monitor.transient_time_s", "s", nonNegative(),
                       AUVLOS_REF(mission.guidance.divergence.transient_time_s),
                       "divergence: post-switch transient, progress checked only (a U-turn at 3 deg/s fits)"));
    // control
    t.push_back(choice<VerticalControl>("control.vertical", AUVLOS_REF(mission.control.vertical),
                                        "vertical loop: pitch command from guidance, or depth hold on the "
                                        "path's depth (control.depth)"));
    t.push_back(choice<HeadingLaw>("control.heading.law", AUVLOS_REF(mission.control.heading_law),
                                   "heading controller: sliding mode or LQR"));
    t.push_back(number("control.heading.nomoto_gain_1ps", "1/s", positive(),
                       {AUVLOS_REF(mission.control.heading_smc.nomoto_gain_1ps),
                        AUVLOS_REF(mission.control.heading_lqr.nomoto_gain_1ps)}, "Nomoto gain K (steady yaw rate per rudder angle)"));
    t.push_back(number("control.heading.nomoto_time_constant_s", "s", positive(),
                       {AUVLOS_REF(mission.control.heading_smc.nomoto_time_constant_s),
                        AUVLOS_REF(mission.control.heading_lqr.nomoto_time_constant_s)}, "Nomoto time constant T"));
    smcKeys<HeadingSmc<double>::Params>(
        t, "control.heading.smc",
        [](Scenario& s) -> HeadingSmc<double>::Params& { return s.mission.control.heading_smc; }, "heading");
    t.push_back(number("control.heading.lqr.q_heading", "1/rad^2", positive(),
                       AUVLOS_REF(mission.control.heading_lqr.q_heading_per_rad2), "LQR weight on the heading error squared"));
    t.push_back(number("control.heading.lqr.q_rate", "1/(rad/s)^2", nonNegative(),
                       AUVLOS_REF(mission.control.heading_lqr.q_rate_per_radps2), "LQR weight on the yaw-rate error squared"));
    t.push_back(number("control.heading.lqr.q_integral", "1/(rad s)^2", nonNegative(),
                       AUVLOS_REF(mission.control.heading_lqr.q_integral_per_rad2s2),
                       "LQR weight on the heading-error integral squared (0: no integral state)"));
    t.push_back(number("control.heading.lqr.r_rudder", "1/rad^2", positive(),
                       AUVLOS_REF(mission.control.heading_lqr.r_rudder_per_rad2), "LQR weight on the rudder angle squared"));
    referenceKeys(t, "control.heading.reference",
                  {[](Scenario& s) -> AngleReferenceModel<double>::Params& { return s.mission.control.heading_smc.reference; },
                   [](Scenario& s) -> AngleReferenceModel<double>::Params& { return s.mission.control.heading_lqr.reference; }},
                  "heading");
    t.push_back(number("control.pitch.pitch_gain_1ps", "1/s", positive(), AUVLOS_REF(mission.control.pitch.pitch_gain_1ps),
                       "pitch model gain K_theta (nose-down rate per stern-plane angle)"));
    t.push_back(number("control.pitch.pitch_time_constant_s", "s", positive(),
                       AUVLOS_REF(mission.control.pitch.pitch_time_constant_s), "pitch model time constant T_theta"));
    smcKeys<PitchSmc<double>::Params>(
        t, "control.pitch.smc", [](Scenario& s) -> PitchSmc<double>::Params& { return s.mission.control.pitch; },
        "pitch");
    referenceKeys(t, "control.pitch.reference",
                  {[](Scenario& s) -> AngleReferenceModel<double>::Params& { return s.mission.control.pitch.reference; }},
                  "pitch");
    t.push_back(number("control.depth.look_ahead_m", "m", positive(), AUVLOS_REF(mission.control.depth.look_ahead_m),
                       "depth hold: depth error that asks for 45 deg (before the limit)"));
    t.push_back(degrees("control.depth.max_pitch_deg", openClosed(0, 60), AUVLOS_REF(mission.control.depth.max_pitch_rad),
                        "depth hold: pitch command limit"));
    t.push_back(number("control.depth.integral_gain_1ps", "1/s", nonNegative(),
                       AUVLOS_REF(mission.control.depth.integral_gain_1ps), "depth hold: integral gain (0: none)"));
    t.push_back(number("control.speed.feedforward_slope_rpm_per_mps", "rpm/(m/s)", positive(),
                       AUVLOS_REF(mission.control.speed.feedforward_slope_rpm_per_mps), "steady-state rpm map slope a"));
    t.push_back(number("control.speed.feedforward_offset_rpm", "rpm", any(),
                       AUVLOS_REF(mission.control.speed.feedforward_offset_rpm), "steady-state rpm map offset b"));
    t.push_back(number("control.speed.kp_rpm_per_mps", "rpm/(m/s)", nonNegative(),
                       AUVLOS_REF(mission.control.speed.kp_rpm_per_mps), "speed loop proportional gain"));
    t.push_back(number("control.speed.ki_rpm_per_m", "rpm/m", nonNegative(), AUVLOS_REF(mission.control.speed.ki_rpm_per_m),
                       "speed loop integral gain"));
    // current
    t.push_back(number("environment.seabed_depth_m", "m", nonNegative(), AUVLOS_REF(environment.seabed_depth_m),
                       "depth of a flat seabed; reaching it ends the run as grounded (0: no seabed)"));
    t.push_back(number("current.speed_mps", "m/s", closed(0, 3), AUVLOS_REF(current.mean_speed_mps),
                       "current speed V_c (mean, with variation)"));
    t.push_back(degrees("current.direction_deg", closed(-360, 360), AUVLOS_REF(current.mean_direction_rad),
                        "direction the water flows toward, beta_c (0 = north, 90 = east)"));
    t.push_back(number("current.variation.time_constant_s", "s", positive(), AUVLOS_REF(current.time_constant_s),
                       "Gauss-Markov correlation time tau of speed and direction"));
    t.push_back(number("current.variation.speed_stddev_mps", "m/s", closed(0, 3), AUVLOS_REF(current.speed_stddev_mps),
                       "stationary standard deviation of the speed (0 = constant)"));
    t.push_back(degrees("current.variation.direction_stddev_deg", closed(0, 90),
                        AUVLOS_REF(current.direction_stddev_rad),
                        "stationary standard deviation of the direction (0 = constant)"));
    t.push_back(number("current.variation.max_speed_deviation_mps", "m/s", closed(0, 3),
                       AUVLOS_REF(current.max_speed_deviation_mps), "bound on |V_c - mean|"));
    t.push_back(degrees("current.variation.max_direction_deviation_deg", closed(0, 180),
                        AUVLOS_REF(current.max_direction_deviation_rad), "bound on |beta_c - mean|"));
    // navigation
    t.push_back(number("navigation.noise_pos_m", "m", closed(0, 100), AUVLOS_REF(navigation.noise_pos_m),
                       "standard deviation of the white position noise, per axis"));
    t.push_back(degrees("navigation.noise_heading_deg", closed(0, 90), AUVLOS_REF(navigation.noise_heading_rad),
                        "standard deviation of the white heading noise"));
    t.push_back({{"navigation.faults", "list of {type: drop|freeze|nan|jump, t_s, duration_s, offset_m}", "s, m",
                  "[]", "t_s >= 0, duration_s > 0; offset_m [x, y, z] for jump only",
                  "scheduled navigation faults (docs/simulator.md)"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.navigation.faults = parseList<NavFault>(n, k, c, "faults", parseFault);
                 },
                 [](Scenario& s) {
                   Json list = Json::array();
                   for (const auto& f : s.navigation.faults) {
                     Json item{{"type", detail::nameOf(f.type)}, {"t_s", f.t_s}, {"duration_s", f.duration_s}};
                     if (f.type == NavFaultType::kJump) {
                       item["offset_m"] = jsonVec(f.offset_m);
                     }
                     list.push_back(item);
                   }
                   return list;
                 }});
    t.push_back(number("navigation.monitor.max_speed_mps", "m/s", positive(),
                       AUVLOS_REF(mission.navigation.max_speed_mps),
                       "health check: fastest credible speed (a farther fix is a jump)"));
    t.push_back(number("navigation.monitor.jump_margin_m", "m", nonNegative(),
                       AUVLOS_REF(mission.navigation.jump_margin_m),
                       "health check: noise allowed on top of max speed times the fix age"));
    t.push_back(number("navigation.monitor.still_tolerance_m", "m", nonNegative(),
                       AUVLOS_REF(mission.navigation.still_tolerance_m),
                       "health check: a fix this close to the last one is not new"));
    t.push_back(number("navigation.monitor.min_moving_speed_mps", "m/s", nonNegative(),
                       AUVLOS_REF(mission.navigation.min_moving_speed_mps),
                       "health check: below this surge a still fix is not stale"));
    t.push_back(number("navigation.monitor.stale_time_s", "s", positive(), AUVLOS_REF(mission.navigation.stale_time_s),
                       "health check: a fix older than this is reported stale"));
    t.push_back({{"navigation.monitor.confirm_samples", "integer", "-",
                  std::to_string(defaults().mission.navigation.confirm_samples), "[1, 65535]",
                  "health check: consistent fixes that accept a jumped track"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.mission.navigation.confirm_samples =
                       static_cast<std::uint16_t>(parseInteger(n, k, c, closed(1, 65535)));
                 },
                 [](Scenario& s) { return Json(s.mission.navigation.confirm_samples); }});
    // sim
    t.push_back(number("sim.dt_s", "s", closed(1e-4, 1),
                       {AUVLOS_REF(sim.dt_s), AUVLOS_REF(mission.control.heading_lqr.sample_time_s)},
                       "control period; the plant is integrated in sub-steps of at most 0.05 s within it "
                       "(also the LQR heading design's sample time)"));
    t.push_back(number("sim.t_max_s", "s", openClosed(0, kHuge), AUVLOS_REF(sim.t_max_s), "time limit"));
    t.push_back(number("sim.log_rate_hz", "Hz", positive(), AUVLOS_REF(sim.log_rate_hz),
                       "CSV rows per simulated second (<= 1/dt_s)"));
    t.push_back(choice<Integrator>("sim.integrator", AUVLOS_REF(sim.integrator),
                                   "plant integrator: fixed-step RK4 or adaptive Dormand-Prince 5"));
    t.push_back({{"sim.seed", "integer", "-", std::to_string(defaults().sim.seed), "[0, 4294967295]",
                  "random seed (current variation)"},
                 false,
                 [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                   s.sim.seed = static_cast<std::uint32_t>(parseInteger(n, k, c, closed(0, 4294967295.0)));
                 },
                 [](Scenario& s) { return Json(s.sim.seed); }});
    // outputs
    t.push_back(text("outputs.dir", "out/<name>", AUVLOS_REF(outputs.dir),
                     "output folder (relative to the working directory)"));
    t.push_back(boolean("outputs.csv", AUVLOS_REF(outputs.csv), "write log.csv"));
    t.push_back(boolean("outputs.summary_json", AUVLOS_REF(outputs.summary_json), "write summary.json"));
    t.push_back(boolean("outputs.plots", AUVLOS_REF(outputs.plots), "run the plot script and write view.html after the run"));
    for (const auto& e : t) {
      if (!e.emit) {
        throw std::logic_error("scenario schema: key '" + e.doc.key + "' has no emitter");
      }
    }
    return t;
  }();
  return table;
}

#undef AUVLOS_REF

const Entry* findEntry(const std::string& key) {
  for (const auto& e : schema()) {
    if (e.doc.key == key) {
      return &e;
    }
  }
  return nullptr;
}

bool isSection(const std::string& key) {
  for (const auto& e : schema()) {
    if (e.doc.key.rfind(key + ".", 0) == 0) {
      return true;
    }
  }
  return false;
}

std::string parentOf(const std::string& key) {
  const auto cut = key.rfind('.');
  return cut == std::string::npos ? std::string() : key.substr(0, cut);
}

// --- the walker ---------------------------------------------------------------------------

/// Walks a YAML map: a key in the table is parsed by its entry, a section is walked,
/// anything else is an unknown key.
void walk(const Node& map, const std::string& prefix, Scenario& s, Context& ctx) {
  if (!map.IsMap()) {
    ctx.fail(prefix, map, "must be a map of keys (got " + shown(map) + ")");
  }
  std::set<std::string> present;
  for (const auto& kv : map) {
    if (!kv.first.IsScalar()) {
      ctx.fail(prefix.empty() ? shown(kv.first) : prefix, kv.first, "keys must be plain names");
    }
    const std::string name = kv.first.Scalar();
    const std::string key = prefix.empty() ? name : prefix + "." + name;
    if (!present.insert(name).second) {
      ctx.fail(key, kv.first, "duplicate key");
    }
    ctx.note(key, kv.first);
    if (const Entry* e = findEntry(key)) {
      if (!kv.second || kv.second.IsNull()) {
        ctx.fail(key, kv.first, "missing value");
      }
      e->parse(kv.second, key, s, ctx);
    } else if (isSection(key)) {
      walk(kv.second, key, s, ctx);
    } else {
      ctx.fail(key, kv.first, "unknown key");
    }
  }
}

void checkRequired(const Context& ctx) {
  for (const auto& e : schema()) {
    const std::string parent = parentOf(e.doc.key);
    if (e.required && ctx.seen(parent) && !ctx.seen(e.doc.key)) {
      ctx.failAt(e.doc.key, "missing required value");
    }
  }
}

void checkPathSource(Scenario& s, const Context& ctx) {
  std::vector<PathSource> given;
  for (const auto& [name, source] : detail::choices<PathSource>()) {
    if (ctx.seen(name)) {
      if (!given.empty()) {
        ctx.failAt(name, std::string("conflicts with '") + detail::nameOf(given.front()) +
                             "' (give only one of waypoints, planner, path_field)");
      }
      given.push_back(source);
    }
  }
  if (given.empty()) {
    ctx.fail("waypoints", 1, "missing required value (give one of waypoints, planner, path_field)");
  }
  s.path_source = given.front();
}

void checkWaypoints(const Scenario& s, const Context& ctx) {
  const auto& w = s.waypoints;
  if (w.size() < 2) {
    ctx.failAt("waypoints", "needs at least 2 waypoints (got " + std::to_string(w.size()) + ")");
  }
  const double seabed = s.environment.seabed_depth_m;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double z = w[i].pos_ned_m.z();
    const std::string key = "waypoints[" + std::to_string(i) + "]";
    if (z < 0.0) {
      ctx.failAt(key, "z = " + formatNumber(z) + " m is above the sea surface (z is depth, NED): waypoints need z >= 0");
    }
    if (seabed > 0.0 && z >= seabed) {
      ctx.failAt(key, "z = " + formatNumber(z) + " m is at or below the seabed (environment.seabed_depth_m = " +
                          formatNumber(seabed) + ")");
    }
  }
  double shortest = std::numeric_limits<double>::infinity();
  std::size_t shortest_at = 1;
  for (std::size_t i = 1; i < w.size(); ++i) {
    const double len = (w[i].pos_ned_m - w[i - 1].pos_ned_m).norm();
    if (len < kScenarioMinSegment_m) {
      ctx.failAt("waypoints[" + std::to_string(i) + "]",
                 "degenerate segment: " + formatNumber(len) + " m from waypoints[" + std::to_string(i - 1) +
                     "] (segments must be at least " + formatNumber(kScenarioMinSegment_m) + " m)");
    }
    if (len < shortest) {
      shortest = len;
      shortest_at = i;
    }
  }
  const auto& g = s.mission.guidance;
  const bool radius_rule =
      g.switch_rule == SwitchRule::kAlongTrackDistance || g.switch_rule == SwitchRule::kAcceptanceSphere;
  if (radius_rule && !(g.switch_radius_m < shortest)) {
    const std::string key = "guidance.acceptance_radius_m";
    const std::string what = "must be shorter than every segment (got " + formatNumber(g.switch_radius_m) +
                             ", segment to waypoints[" + std::to_string(shortest_at) + "] is " +
                             formatNumber(shortest) + " m)";
    if (ctx.seen(key)) {
      ctx.failAt(key, what);
    }
    ctx.fail(key, ctx.lineOf("waypoints[" + std::to_string(shortest_at) + "]"), what);
  }
}

void checkVehicle(const Scenario& s, const Context& ctx) {
  const Remus100Params& p = s.vehicle.params;
  if (!(4.0 * p.diameter_m <= p.length_m)) {
    ctx.failAt(ctx.seen("vehicle.diameter_m") ? "vehicle.diameter_m" : "vehicle.length_m",
               "the hull must be slender, diameter_m <= length_m / 4 (got d = " + formatNumber(p.diameter_m) +
                   " m, L = " + formatNumber(p.length_m) + " m)");
  }
  const TorpedoFin& fin = s.vehicle.torpedo.fins[0];
  if (!(fin.x_from_tail_m < p.length_m)) {
    ctx.failAt("vehicle.torpedo.fin_x_from_tail_m", "must be less than vehicle.length_m = " + formatNumber(p.length_m) +
                                                        " (got " + formatNumber(fin.x_from_tail_m) + ")");
  }
}

void checkCrossKeys(Scenario& s, const Context& ctx) {
  checkPathSource(s, ctx);
  checkVehicle(s, ctx);
  if (!ctx.seen("guidance.vertical_law")) {
    s.mission.guidance.vertical.law = s.mission.guidance.horizontal.law;  // guidance.law: both axes
  }
  if (s.path_source == PathSource::kWaypoints) {
    checkWaypoints(s, ctx);
  }
  if (s.path_source == PathSource::kPlanner) {
    const Vec3<double> start = s.planner.has_start ? s.planner.start_ned_m : s.initial.pos_ned_m;
    if ((s.planner.goal_ned_m - start).norm() <= s.planner.plan.goal_tolerance_m) {
      ctx.failAt("planner.goal_ned_m", "must be farther than planner.goal_tolerance_m from the start (got " +
                                           formatVec(s.planner.goal_ned_m) + ")");
    }
  }
  if (s.sim.log_rate_hz * s.sim.dt_s > 1.0 + 1e-9) {
    ctx.failAt("sim.log_rate_hz", "must be <= 1/sim.dt_s = " + formatNumber(1.0 / s.sim.dt_s) + " (got " +
                                      formatNumber(s.sim.log_rate_hz) + ")");
  }
  if (s.sim.t_max_s < s.sim.dt_s) {
    ctx.failAt("sim.t_max_s", "must be >= sim.dt_s (got " + formatNumber(s.sim.t_max_s) + ")");
  }
}

// --- overrides ----------------------------------------------------------------------------

struct Override {
  std::string key;
  std::string value;
  std::string text;  // as given
};

Override splitOverride(const std::string& origin, const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ScenarioError(origin + ": --set " + text + ": expected KEY=VALUE");
  }
  return {text.substr(0, eq), text.substr(eq + 1), text};
}

void applyOverride(Node& root, const Override& o, const std::string& origin) {
  if (findEntry(o.key) == nullptr && !isSection(o.key)) {
    throw ScenarioError(origin + ": --set " + o.text + ": key '" + o.key + "': unknown key");
  }
  Node value;
  try {
    value = YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    throw ScenarioError(origin + ": --set " + o.text + ": key '" + o.key + "': not a YAML value (" + e.msg + ")");
  }
  std::vector<std::string> parts;
  std::stringstream ss(o.key);
  for (std::string p; std::getline(ss, p, '.');) {
    parts.push_back(p);
  }
  Node cur;
  cur.reset(root);
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    if (!cur[parts[i]] || !cur[parts[i]].IsMap()) {
      cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
    }
    Node next = cur[parts[i]];
    cur.reset(next);
  }
  cur[parts.back()] = value;
}

Scenario load(Node root, const std::string& origin, const std::string& stem,
              const std::vector<std::string>& overrides) {
  std::map<std::string, std::string> override_keys;
  std::vector<Override> parsed;
  for (const auto& text : overrides) {
    parsed.push_back(splitOverride(origin, text));
    override_keys[parsed.back().key] = text;
  }
  if (!root || root.IsNull()) {
    root = YAML::Node(YAML::NodeType::Map);
  }
  Context ctx(origin, override_keys);
  if (!root.IsMap()) {
    throw ScenarioError(origin + ":" + std::to_string(nodeLine(root) > 0 ? nodeLine(root) : 1) +
                        ": the scenario must be a map of keys (got " + shown(root) + ")");
  }
  for (const auto& o : parsed) {
    applyOverride(root, o, origin);
  }
  Scenario s;
  walk(root, "", s, ctx);
  checkRequired(ctx);
  checkCrossKeys(s, ctx);
  if (const auto refused = checkCoreParams(s)) {
    ctx.failAt(refused->key, refused->what);
  }
  if (s.sim.t_max_s / s.sim.dt_s > kScenarioMaxSteps) {
    ctx.failAt("sim.t_max_s", "needs more than " + formatNumber(kScenarioMaxSteps) + " steps of sim.dt_s (got " +
                                  formatNumber(s.sim.t_max_s) + " s at " + formatNumber(s.sim.dt_s) + " s)");
  }
  if (!s.outputs.dir.empty()) {
    if (const std::string problem = pathProblem(s.outputs.dir); !problem.empty()) {
      ctx.failAt("outputs.dir", "the folder name " + problem);
    }
  }
  if (s.name.empty()) {
    s.name = stem;
    if (const std::string problem = fileNameProblem(s.name); !problem.empty()) {
      throw ScenarioError(printable(origin) + ": the scenario name taken from the file name " + problem +
                          " (give the key 'name')");
    }
  } else if (const std::string problem = fileNameProblem(s.name); !problem.empty()) {
    ctx.failAt("name", "must be usable as a folder name (out/<name>): it " + problem);
  }
  return s;
}

std::string stemOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

/// The one YAML document of the text; several documents, or text after `...`, are refused.
/// The 1-based line where a second YAML document starts, or 0 when the text holds one.
/// A line that begins with `---` or `...` followed by a space, a tab or its end is a document
/// marker wherever it stands (YAML 1.2 forbids such a line inside any scalar), so the text can
/// be scanned line by line: one `---` before any content is allowed; any further `---`, and
/// any content after a `...`, starts a second document. (yaml-cpp's LoadAll is not used: it
/// loops without end on some malformed inputs, which fuzzing found.)
int secondDocumentLine(const std::string& text) {
  const auto isMarker = [](const std::string& line, const char* marker) {
    return line.compare(0, 3, marker) == 0 &&
           (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
  };
  const auto isContent = [](const std::string& line) {
    const auto first = line.find_first_not_of(" \t\r");
    return first != std::string::npos && line[first] != '#';
  };
  bool content = false;
  bool ended = false;
  int line_no = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string line = text.substr(start, end - start);
    ++line_no;
    if (isMarker(line, "---")) {
      if (content || ended) {
        // The second document's first content line (the marker's own line if it has content
        // or nothing follows), as a parser would report it.
        if (isContent(line.substr(3))) {
          return line_no;
        }
        int n = line_no + 1;
        for (std::size_t at = end + 1; at < text.size(); ++n) {
          const std::size_t stop = std::min(text.find('\n', at), text.size());
          if (isContent(text.substr(at, stop - at))) {
            return n;
          }
          at = stop + 1;
        }
        return line_no;
      }
      content = isContent(line.substr(3));
    } else if (isMarker(line, "...")) {
      ended = true;
      if (isContent(line.substr(3))) {
        return line_no;
      }
    } else if (isContent(line)) {
      if (ended) {
        return line_no;
      }
      content = content || line[0] != '%';  // directives come before the document
    }
    start = end + 1;
  }
  return 0;
}

Node parseYaml(const std::string& text, const std::string& origin) {
  if (const int line = secondDocumentLine(text); line > 0) {
    throw ScenarioError(origin + ":" + std::to_string(line) +
                        ": a second YAML document (after '---' or '...'); a scenario file holds one document");
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // yaml-cpp's own guard; its message says only "bad file"
    throw ScenarioError(origin + ":" + std::to_string(e.mark.line + 1) + ": sequences or maps nested " +
                        std::to_string(e.depth()) + " levels deep, the parser's limit (a scenario needs a few)");
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(origin + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + printable(e.msg));
  }
}

}  // namespace

std::vector<KeyDoc> scenarioKeys() {
  std::vector<KeyDoc> docs;
  for (const auto& e : schema()) {
    docs.push_back(e.doc);
  }
  return docs;
}

std::string scenarioKeysMarkdown() {
  std::string md = "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& e : schema()) {
    const auto& d = e.doc;
    const auto cell = [](std::string v) {
      for (std::size_t at = v.find('|'); at != std::string::npos; at = v.find('|', at + 2)) {
        v.insert(at, "\\");
      }
      return v;
    };
    md += "| `" + d.key + "` | " + cell(d.type) + " | " + d.unit + " | " + (d.def.empty() ? "\"\"" : d.def) +
          " | " + cell(d.range) + " | " + cell(d.meaning) + " |\n";
  }
  return md;
}

namespace {

/// The scenario's keys as a tree of sections: every key of the schema but those of the path
/// sources the scenario does not use, so the tree loads back as the same scenario.
Json resolvedTree(const Scenario& scenario) {
  Scenario s = scenario;  // the emitters read through the parser's (non-const) refs
  Json tree = Json::object();
  for (const auto& e : schema()) {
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
    path.push_back(jsonVec(p));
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

Scenario loadScenarioFromString(const std::string& yaml_text, const std::string& origin,
                                const std::vector<std::string>& overrides) {
  Scenario s = load(parseYaml(yaml_text, origin), origin, stemOf(origin), overrides);
  s.source_file = origin;
  return s;
}

Scenario loadScenarioFromNode(const YAML::Node& root, const std::string& origin,
                              const std::vector<std::string>& overrides) {
  Scenario s = load(YAML::Clone(root), origin, stemOf(origin), overrides);
  s.source_file = origin;
  return s;
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = readInputFile(path, kMaxScenarioBytes, "scenario file");
  } catch (const InputFileError& e) {
    throw ScenarioError(e.what());
  }
  return loadScenarioFromString(text, path, overrides);
}

}  // namespace auvlos::sim
