/// @file
/// What the parts of the simulator bindings share (sim_bindings.cpp binds them in order):
/// scenario_bindings.cpp (the Scenario type and its loaders), run_bindings.cpp (run() and its
/// result), campaign_bindings.cpp (run_campaign() and the KPI table), log_arrays.cpp (the log
/// as NumPy columns).
#pragma once

#include <string>
#include <vector>

#include "bindings.hpp"

namespace auvlos::python {

/// mkdir -p, by Python's os.makedirs (its OSError carries the reason).
void makeDirs(const std::string& dir);

/// A path-like object (str, os.PathLike) as text, by os.fspath.
std::string pathText(py::handle p);

/// Points as a float64 array of shape (n, 3).
py::array_t<double> pathArray(const std::vector<Vec3<double>>& path);

void bindScenarios(py::module_& m);
void bindRuns(py::module_& m);
void bindCampaigns(py::module_& m);

}  // namespace auvlos::python
