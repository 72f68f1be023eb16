/// @file
/// Scenarios from Python: the read-only Scenario type, loading from a file, YAML text or a
/// dict (with overrides), and the table of scenario keys.
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "scenario_handle.hpp"
#include "sim_parts.hpp"

namespace auvlos::python {

namespace {

/// A dict has no lines: "<origin>:1: " (the loader's line of a tree without marks) becomes
/// "<origin>: ", the rest of the loader's message unchanged.
[[noreturn]] void rethrowWithoutLine(const sim::ScenarioError& e, const std::string& origin) {
  std::string what = e.what();
  const std::string marked = origin + ":1: ";
  if (what.rfind(marked, 0) == 0) {
    what = origin + ": " + what.substr(marked.size());
  }
  throw sim::ScenarioError(what);
}

ScenarioHandle fromDict(const py::handle& d, const std::string& origin, const py::handle& overrides) {
  if (!PyDict_Check(d.ptr()) && !py::isinstance(d, py::module_::import("collections.abc").attr("Mapping"))) {
    throw py::type_error("scenario_from_dict: a dict of scenario keys");
  }
  ScenarioHandle h;
  h.overrides = overridesOf(overrides);
  const YAML::Node tree = toYaml(d, "");
  try {
    h.scenario = sim::loadScenarioFromNode(tree, origin, h.overrides);
  } catch (const sim::ScenarioError& e) {
    rethrowWithoutLine(e, origin);
  }
  return h;
}

}  // namespace

void bindScenarios(py::module_& m) {
  py::class_<ScenarioHandle, std::shared_ptr<ScenarioHandle>>(m, "Scenario", R"doc(
A validated scenario (docs/scenario-format.md). Made by load_scenario, scenario_from_yaml or
scenario_from_dict, never half-valid; read-only. Angles are radians here (the file's *_deg
keys are converted by the loader).)doc")
      .def_property_readonly("name", [](const ScenarioHandle& h) { return h.scenario.name; })
      .def_property_readonly("description", [](const ScenarioHandle& h) { return h.scenario.description; })
      .def_property_readonly("source", [](const ScenarioHandle& h) { return h.scenario.source_file; },
                             "file name or origin it was loaded from")
      .def_property_readonly("overrides", [](const ScenarioHandle& h) { return h.overrides; },
                             "the 'key=value' overrides applied when it was loaded")
      .def_property_readonly("path_source", [](const ScenarioHandle& h) { return sim::toString(h.scenario.path_source); },
                             "waypoints, planner or path_field")
      .def_property_readonly("guidance_law", [](const ScenarioHandle& h) { return sim::toString(h.scenario.mission.guidance.horizontal.law); },
                             "law of the horizontal axis: los, ilos or alos")
      .def_property_readonly("speed_mps", [](const ScenarioHandle& h) { return h.scenario.mission.guidance.default_speed_mps; },
                             "desired surge speed u_d [m/s]")
      .def_property_readonly("dt_s", [](const ScenarioHandle& h) { return h.scenario.sim.dt_s; }, "control and plant step [s]")
      .def_property_readonly("t_max_s", [](const ScenarioHandle& h) { return h.scenario.sim.t_max_s; }, "time limit [s]")
      .def_property_readonly("log_rate_hz", [](const ScenarioHandle& h) { return h.scenario.sim.log_rate_hz; },
                             "log rows per simulated second [Hz]")
      .def_property_readonly("seed", [](const ScenarioHandle& h) { return h.scenario.sim.seed; })
      .def_property_readonly("capture_m", [](const ScenarioHandle& h) { return h.scenario.capture_m; },
                             "capture threshold of the summary's track statistics [m]")
      .def_property_readonly("waypoints_ned_m", [](const ScenarioHandle& h) {
            std::vector<Vec3<double>> w;
            for (const auto& wp : h.scenario.waypoints) {
              w.push_back(wp.pos_ned_m);
            }
            return pathArray(w);
          }, "waypoints (n, 3) NED [m] (empty unless path_source is waypoints)")
      .def_property_readonly("initial_state", [](const ScenarioHandle& h) {
            const sim::PlantState x = initialStateOf(h.scenario);
            py::dict d;
            d["eta"] = toArray<6>(x.eta);
            d["nu"] = toArray<6>(x.nu);
            return d;
          }, "start state of the plant: eta [x, y, z m, phi, theta, psi rad], nu [u, v, w m/s, p, q, r rad/s]")
      .def_property_readonly("current_mps_rad", [](const ScenarioHandle& h) {
            return py::make_tuple(h.scenario.current.mean_speed_mps, h.scenario.current.mean_direction_rad);
          }, "mean current (speed [m/s], direction it flows toward, NED [rad])")
      .def("__repr__", [](const ScenarioHandle& h) {
        return "<auvlos.Scenario '" + h.scenario.name + "' from " + h.scenario.source_file + ">";
      });

  m.def("load_scenario", [](const py::object& path, const py::object& overrides) {
        auto h = std::make_shared<ScenarioHandle>();
        h->overrides = overridesOf(overrides);
        const std::string file = pathText(path);
        py::gil_scoped_release nogil;
        h->scenario = sim::loadScenario(file, h->overrides);
        return h;
      }, py::arg("path"), py::arg("overrides") = py::none(), R"doc(
Load and validate a scenario file, as auvsim does.

path: str or os.PathLike. overrides: like auvsim's --set, a list of "key=value" strings
(values YAML) or a dict {key: value}, applied in order before validation.
Raises ScenarioError with the loader's message "FILE:LINE: key 'k': ...".)doc");

  m.def("scenario_from_yaml", [](const std::string& text, const std::string& origin, const py::object& overrides) {
        auto h = std::make_shared<ScenarioHandle>();
        h->overrides = overridesOf(overrides);
        py::gil_scoped_release nogil;
        h->scenario = sim::loadScenarioFromString(text, origin, h->overrides);
        return h;
      }, py::arg("text"), py::arg("origin") = "<string>", py::arg("overrides") = py::none(), R"doc(
A scenario from YAML text; origin names it in messages (and its stem is the default name).)doc");

  m.def("scenario_from_dict", [](const py::object& d, const std::string& origin, const py::object& overrides) {
        return std::make_shared<ScenarioHandle>(fromDict(d, origin, overrides));
      }, py::arg("data"), py::arg("origin") = "<dict>", py::arg("overrides") = py::none(), R"doc(
A scenario from a dict with the file's keys (nested dicts, lists, numbers, strings, bools; NumPy
scalars and arrays are accepted), validated by the same loader with the same messages. A dict has
no lines, so a message reads "<dict>: key 'guidance.lookahead_m': must be > 0 (got -3)".)doc");

  m.def("scenario_keys", [] {
        py::list out;
        for (const auto& k : sim::scenarioKeys()) {
          py::dict d;
          d["key"] = k.key;
          d["type"] = k.type;
          d["unit"] = k.unit;
          d["default"] = k.def;
          d["range"] = k.range;
          d["meaning"] = k.meaning;
          out.append(d);
        }
        return out;
      }, "Every scenario key: dicts with key, type, unit, default, range, meaning (the docs table).");
}

}  // namespace auvlos::python
