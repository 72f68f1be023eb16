/// @file
/// The simulator from Python: scenarios (file, YAML text, dict) with overrides, runs whose log
/// comes back as NumPy columns, and campaigns with their KPI table (the plant: plant_bindings.cpp).
/// This file binds the parts in order (sim_parts.hpp) and holds what they share.
#include <exception>
#include <string>
#include <vector>

#include "auvlos/sim/campaign/campaign.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "sim_parts.hpp"

namespace auvlos::python {

void makeDirs(const std::string& dir) {
  py::module_::import("os").attr("makedirs")(dir, py::arg("exist_ok") = true);
}

std::string pathText(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>(); }

py::array_t<double> pathArray(const std::vector<Vec3<double>>& path) {
  py::array_t<double> out({static_cast<py::ssize_t>(path.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (py::ssize_t k = 0; k < 3; ++k) {
      w(static_cast<py::ssize_t>(i), k) = path[i][static_cast<Eigen::Index>(k)];
    }
  }
  return out;
}

void bindSim(py::module_& m) {
  // pybind11 takes translators as void(*)(std::exception_ptr): the parameter is by value.
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
    try {
      if (p) {
        std::rethrow_exception(p);
      }
    } catch (const sim::ScenarioError& e) {
      PyErr_SetString(exceptions().scenario_error.ptr(), e.what());
    } catch (const sim::CampaignError& e) {
      PyErr_SetString(exceptions().campaign_error.ptr(), e.what());
    }
  });

  bindScenarios(m);
  bindRuns(m);
  bindCampaigns(m);
}

}  // namespace auvlos::python
