/// @file
/// What the parts of the Python module `auvlos` share: the exception types, the conversions
/// between Python values and auvlos values, and NumPy arrays that own a C++ buffer.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "auvlos/types.hpp"

namespace YAML {
class Node;
}

namespace auvlos::sim {
struct PlantState;
struct Scenario;
}  // namespace auvlos::sim

namespace auvlos::python {

namespace py = pybind11;

/// The module's exception types (made once by `makeExceptions`).
struct Exceptions {
  py::object error;           ///< auvlos.Error, base of the others (RuntimeError)
  py::object scenario_error;  ///< auvlos.ScenarioError (Error, ValueError): loader messages
  py::object campaign_error;  ///< auvlos.CampaignError (Error, ValueError)
  py::object status_error;    ///< auvlos.StatusError (Error): a core or plant status
};
Exceptions& exceptions();
void makeExceptions(py::module_& m);

/// Raise auvlos.StatusError("<where>: <status>") with `.status` = the status name.
[[noreturn]] void raiseStatus(const std::string& where, const char* status_name);

/// A Python value (dict, list, tuple, str, int, float, bool, None, NumPy scalar or array) as a
/// YAML tree without source marks. `key` names the position for the TypeError of a value that
/// has no YAML form.
YAML::Node toYaml(py::handle value, const std::string& key);

/// `--set` style overrides from None, a list of "key=value" strings or a mapping
/// {key: value} (values written as YAML flow text).
std::vector<std::string> overridesOf(py::handle overrides);

/// A 1-D NumPy array over a C++ vector, which the array then owns (no copy).
template <class V>
py::array_t<V> adopt(std::vector<V>&& values) {
  auto* owned = new std::vector<V>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<V>*>(p); });
  return py::array_t<V>(static_cast<py::ssize_t>(owned->size()), owned->data(), free_when_done);
}

/// A NumPy unicode array ('<U w') from row codes into a table of names (no Python object per row).
py::array namesArray(const std::vector<unsigned char>& codes, const std::vector<std::string>& names);

/// A float64 array of shape (K,) from a fixed-size vector.
template <int K>
py::array_t<double> toArray(const Eigen::Matrix<double, K, 1>& v) {
  py::array_t<double> out(K);
  auto w = out.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < K; ++i) {
    w(i) = v[static_cast<Eigen::Index>(i)];
  }
  return out;
}

/// A fixed-size vector from any sequence of K numbers. @throws ValueError naming `what`
template <int K>
Eigen::Matrix<double, K, 1> toVector(py::handle value, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1 || a.shape(0) != K) {
    throw py::value_error(std::string(what) + ": must be " + std::to_string(K) + " numbers");
  }
  Eigen::Matrix<double, K, 1> v;
  for (py::ssize_t i = 0; i < K; ++i) {
    v[static_cast<Eigen::Index>(i)] = a.at(i);
  }
  return v;
}
inline Vec3<double> toVec3(py::handle value, const char* what) { return toVector<3>(value, what); }

/// The plant state a run starts from: initial position, pitch, heading and surge.
sim::PlantState initialStateOf(const sim::Scenario& s);

void bindSim(py::module_& m);
void bindPlant(py::module_& m);
void bindCore(py::module_& m);

}  // namespace auvlos::python
