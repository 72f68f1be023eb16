/// @file
/// The loader's schema engine: the value parsers (numbers in a range, integers, booleans,
/// strings, [x, y, z], choices, lists), the builders of the key table's rows, and the walker
/// that applies the table to a YAML tree (schema.hpp lists the loader's parts).
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "auvlos/sim/scenario/mission_setup.hpp"
#include "schema.hpp"

namespace auvlos::sim::loader {

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string formatVec(const Vec3<double>& v) {
  return "[" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + "]";
}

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

std::string scalarText(const Node& n) { return printable(n.Scalar(), kMaxShownBytes); }

int nodeLine(const Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

// --- value parsers -----------------------------------------------------------------------

double parseNumber(const Node& n, const std::string& key, const Context& ctx, const Range& range,
                   bool bounded) {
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

std::size_t listCapacity(const std::string& key) {
  if (key == "waypoints") {
    return kSimMaxWaypoints;
  }
  if (key == "planner.obstacles") {
    return kSimMaxObstacles;
  }
  return kScenarioMaxFaults;
}

// --- the Entry builders ------------------------------------------------------------------

Json jsonVec(const Vec3<double>& v) { return Json::array({v.x(), v.y(), v.z()}); }

Scenario& defaults() {
  static Scenario d;
  return d;
}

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

Entry required(Entry e) {
  e.required = true;
  e.doc.def = "required";
  return e;
}

Entry withDefaultText(Entry e, std::string def) {
  e.doc.def = std::move(def);
  return e;
}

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

}  // namespace auvlos::sim::loader
