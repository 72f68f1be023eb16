/// @file
/// Python values <-> YAML trees and auvlos values; the module's exceptions.
#include <cmath>
#include <cstring>

#include <yaml-cpp/yaml.h>

#include "bindings.hpp"

#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::python {

Exceptions& exceptions() {
  static Exceptions* e = new Exceptions();  // lives as long as the interpreter: never destroyed
  return *e;
}

namespace {

py::object newException(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string full = std::string("auvlos.") + name;
  py::object type = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc(full.c_str(), doc, bases.ptr(), nullptr));
  if (!type) {
    throw py::error_already_set();
  }
  m.attr(name) = type;
  return type;
}

}  // namespace

void makeExceptions(py::module_& m) {
  Exceptions& e = exceptions();
  const py::object runtime_error = py::reinterpret_borrow<py::object>(PyExc_RuntimeError);
  const py::object value_error = py::reinterpret_borrow<py::object>(PyExc_ValueError);
  e.error = newException(m, "Error", py::make_tuple(runtime_error), "Base of the errors auvlos raises.");
  e.scenario_error = newException(
      m, "ScenarioError", py::make_tuple(e.error, value_error),
      "A scenario the loader refuses. str(e) is the loader's message, e.g.\n"
      "\"three_wp.yaml:12: key 'guidance.lookahead_m': must be > 0 (got -3)\"\n"
      "(a dict has no lines: \"<dict>: key ...\").");
  e.campaign_error = newException(m, "CampaignError", py::make_tuple(e.error, value_error),
                                  "Bad campaign input (options, shard specs).");
  e.status_error = newException(
      m, "StatusError", py::make_tuple(e.error),
      "A core or plant call refused its input. .status is the project's status name\n"
      "(auvlos::Status or PlantStatus, e.g. 'invalid_parameter', 'non_finite_input').");
  e.status_error.attr("status") = py::str("");
}

void raiseStatus(const std::string& where, const char* status_name) {
  const py::object err = exceptions().status_error(where + ": " + status_name);
  err.attr("status") = py::str(status_name);
  PyErr_SetObject(exceptions().status_error.ptr(), err.ptr());
  throw py::error_already_set();
}

YAML::Node toYaml(py::handle value, const std::string& key) {
  const std::string where = key.empty() ? "the scenario" : "key '" + key + "'";
  if (value.is_none()) {
    return YAML::Node(YAML::NodeType::Null);
  }
  if (PyBool_Check(value.ptr())) {
    return YAML::Node(value.cast<bool>() ? "true" : "false");
  }
  if (PyLong_Check(value.ptr())) {
    return YAML::Node(py::str(py::int_(py::reinterpret_borrow<py::object>(value))).cast<std::string>());
  }
  if (PyFloat_Check(value.ptr())) {
    const double v = value.cast<double>();
    if (std::isnan(v)) {
      return YAML::Node(".nan");
    }
    if (std::isinf(v)) {
      return YAML::Node(v > 0 ? ".inf" : "-.inf");
    }
    return YAML::Node(py::repr(py::float_(v)).cast<std::string>());  // shortest text that round-trips
  }
  if (PyUnicode_Check(value.ptr())) {
    return YAML::Node(value.cast<std::string>());
  }
  if (PyDict_Check(value.ptr()) || py::isinstance(value, py::module_::import("collections.abc").attr("Mapping"))) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto item : py::reinterpret_borrow<py::object>(value).attr("items")()) {
      const auto pair = item.cast<py::tuple>();
      if (!PyUnicode_Check(pair[0].ptr())) {
        throw py::type_error(where + ": keys must be strings (got " + py::repr(pair[0]).cast<std::string>() + ")");
      }
      const auto name = pair[0].cast<std::string>();
      map[name] = toYaml(pair[1], key.empty() ? name : key + "." + name);
    }
    return map;
  }
  if (PyList_Check(value.ptr()) || PyTuple_Check(value.ptr())) {
    YAML::Node seq(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const auto item : value) {
      seq.push_back(toYaml(item, key + "[" + std::to_string(i++) + "]"));
    }
    return seq;
  }
  if (py::hasattr(value, "tolist")) {  // NumPy arrays (nested lists) and scalars (int, float, bool)
    return toYaml(value.attr("tolist")(), key);
  }
  throw py::type_error(where + ": " + py::repr(py::type::handle_of(value)).cast<std::string>() +
                       " has no scenario form (use dict, list, str, int, float, bool or None)");
}

std::vector<std::string> overridesOf(py::handle overrides) {
  std::vector<std::string> out;
  if (overrides.is_none()) {
    return out;
  }
  if (PyUnicode_Check(overrides.ptr())) {
    throw py::type_error("overrides: a list of 'key=value' strings or a dict, not one string");
  }
  if (PyDict_Check(overrides.ptr()) ||
      py::isinstance(overrides, py::module_::import("collections.abc").attr("Mapping"))) {
    for (const auto item : py::reinterpret_borrow<py::object>(overrides).attr("items")()) {
      const auto pair = item.cast<py::tuple>();
      const auto key = py::str(pair[0]).cast<std::string>();
      YAML::Emitter text;
      text << YAML::Flow << toYaml(pair[1], key);
      out.push_back(key + "=" + text.c_str());
    }
    return out;
  }
  for (const auto item : overrides) {
    if (!PyUnicode_Check(item.ptr())) {
      throw py::type_error("overrides: each item must be a 'key=value' string (got " +
                           py::repr(item).cast<std::string>() + ")");
    }
    out.push_back(item.cast<std::string>());
  }
  return out;
}

py::array namesArray(const std::vector<unsigned char>& codes, const std::vector<std::string>& names) {
  std::size_t width = 1;
  for (const auto& n : names) {
    width = n.size() > width ? n.size() : width;
  }
  py::array out(py::dtype("<U" + std::to_string(width)), std::vector<py::ssize_t>{static_cast<py::ssize_t>(codes.size())});
  auto* cells = static_cast<char32_t*>(out.mutable_data());
  std::memset(cells, 0, codes.size() * width * sizeof(char32_t));
  for (std::size_t row = 0; row < codes.size(); ++row) {
    const std::string& name = names[codes[row]];
    for (std::size_t c = 0; c < name.size(); ++c) {
      cells[row * width + c] = static_cast<unsigned char>(name[c]);  // status names are ASCII
    }
  }
  return out;
}

sim::PlantState initialStateOf(const sim::Scenario& s) {
  sim::PlantState x;
  x.eta.head<3>() = s.initial.pos_ned_m;
  x.eta[4] = s.initial.pitch_rad;
  x.eta[5] = s.initial.heading_rad;
  x.nu[0] = s.initial.speed_mps;
  return x;
}

}  // namespace auvlos::python
