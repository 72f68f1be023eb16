/// @file
/// The Python module `auvlos`: its docstring, exceptions and the two halves (simulator, core).
#include "bindings.hpp"

PYBIND11_MODULE(auvlos, m) {
  m.doc() = R"doc(auvlos from Python: the REMUS 100 simulator and the path-following core, at C++ speed.

Simulator
  load_scenario(path, overrides)      a scenario file, validated as auvsim does
  scenario_from_yaml(text, origin)    the same from YAML text
  scenario_from_dict(dict, origin)    the same from a dict with the file's keys
  run(scenario, log=True, out_dir=None) -> RunResult
      .log: dict {CSV column: NumPy array} (LOG_COLUMNS: names, dtypes, units),
      .summary: auvsim's summary as a dict, .status
  run_campaign(scenario, runs=N, seed=S, threads=T, shard="K/N") -> CampaignResult
      .kpi: dict {kpi.csv column: array}, .summary
  view(result, path=None)             write the interactive page view.html of a run or campaign
                                      (shown inline in Jupyter); returns its path
  Plant(scenario), Current(scenario)  the 6-DOF plant and the scenario's current, stepped from Python
Core (double precision, configured from a scenario's keys)
  Mission(scenario)                   the whole tick (navigation check, LOS or field, autopilot):
                                      update(NavState, dt_s) -> MissionOutput
  LosGuidance(scenario), Autopilot(scenario)  its stages on their own
Errors
  ScenarioError   the loader's message ("FILE:LINE: key 'k': ...")
  StatusError     a core/plant status; .status is its name (STATUS_NAMES)
  CampaignError   bad campaign input
Units: SI and radians everywhere (the scenario file's *_deg keys are converted on loading);
NED frame, z down. Runs and campaigns release the GIL. See docs/python.md.)doc";
  m.attr("__version__") = AUVLOS_VERSION;
  auvlos::python::makeExceptions(m);
  auvlos::python::bindSim(m);
  auvlos::python::bindPlant(m);
  auvlos::python::bindCore(m);
  // The page is made by the tools' generator (apps/view/auvview.py), the package auvlos_view
  // installed beside this module; imported when first used.
  m.def(
      "view",
      [](const pybind11::object& result, const pybind11::object& path) {
        return pybind11::module_::import("auvlos_view").attr("view")(result, path);
      },
      pybind11::arg("result"), pybind11::arg("path") = pybind11::none(),
      R"doc(Write the interactive page of a run (a RunResult, from its log, summary and resolved
scenario in memory) or of a campaign (a CampaignResult with an out_dir, or a folder) and return
its path: `path`, else view.html in the result's out_dir, else in the current folder. In a
Jupyter notebook the page is also shown inline. Raises ValueError for garbled input and
RuntimeError when Debian's libjs-three or libjs-dygraphs is missing.)doc");
}
