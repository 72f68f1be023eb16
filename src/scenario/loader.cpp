/// @file
/// Schema-driven scenario loader: the `--set` overrides, the one YAML document, and `load`:
/// walk the key table (`loader::schema()`), then the checks that involve several keys
/// (`loader::checkCrossKeys`) and the core's own; schema.hpp lists the loader's parts.
#include "auvlos/sim/scenario/loader.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include "auvlos/sim/log/input_file.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "schema.hpp"

namespace auvlos::sim {

const char* toString(PathSource v) noexcept { return detail::nameOf(v); }
const char* toString(LosLaw v) noexcept { return detail::nameOf(v); }
const char* toString(HeadingLaw v) noexcept { return detail::nameOf(v); }
const char* toString(Integrator v) noexcept { return detail::nameOf(v); }
const char* toString(FieldShape v) noexcept { return detail::nameOf(v); }
const char* toString(VerticalControl v) noexcept { return detail::nameOf(v); }

namespace {

using loader::checkCrossKeys;
using loader::checkRequired;
using loader::Context;
using loader::findEntry;
using loader::formatNumber;
using loader::isSection;
using loader::kMaxScenarioBytes;
using loader::kScenarioMaxSteps;
using loader::Node;
using loader::nodeLine;
using loader::shown;
using loader::walk;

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
