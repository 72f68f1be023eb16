/// @file
/// run() from Python: one scenario flown with the GIL released, its summary as a dict and its
/// log as NumPy columns (log_arrays.hpp), Ctrl-C honoured within about 50 ms of wall time.
#include <chrono>
#include <csignal>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "log_arrays.hpp"
#include "scenario_handle.hpp"
#include "sim_parts.hpp"

namespace auvlos::python {

namespace {

py::dict summaryDict(const sim::Summary& s) {
  py::dict d;
  d["scenario"] = s.scenario;
  d["vehicle"] = s.vehicle;
  d["status"] = s.status;
  d["reached"] = s.reached;
  d["waypoints_reached"] = s.waypoints_reached;
  d["waypoints_passed"] = s.waypoints_passed;
  d["waypoints_total"] = s.waypoints_total;
  d["worst_miss_m"] = s.worst_miss_m;
  d["sim_time_s"] = s.sim_time_s;
  d["path_length_m"] = s.path_length_m;
  d["captured"] = s.captured;
  d["capture_time_s"] = s.capture_time_s;
  d["cross_track_rms_m"] = s.cross_track_rms_m;
  d["cross_track_max_m"] = s.cross_track_max_m;
  d["vertical_track_rms_m"] = s.vertical_track_rms_m;
  d["vertical_track_max_m"] = s.vertical_track_max_m;
  d["final_position_error_m"] = s.final_position_error_m;
  d["wall_time_s"] = s.wall_time_s;
  d["real_time_factor"] = s.real_time_factor;
  d["nav_fault_ticks"] = s.nav_fault_ticks;
  d["nav_non_finite_ticks"] = s.nav_non_finite_ticks;
  d["nav_stale_ticks"] = s.nav_stale_ticks;
  d["nav_jump_ticks"] = s.nav_jump_ticks;
  d["nav_jumps_accepted"] = s.nav_jumps_accepted;
  d["nav_dead_reckoned_ticks"] = s.nav_dead_reckoned_ticks;
  d["nav_held_ticks"] = s.nav_held_ticks;
  d["rudder_saturated_s"] = s.rudder_saturated_s;
  d["stern_plane_saturated_s"] = s.stern_plane_saturated_s;
  d["propeller_saturated_s"] = s.propeller_saturated_s;
  d["exit_code"] = s.exit_code;
  py::list records;
  for (const sim::WaypointRecord& w : s.waypoints) {
    py::dict r;
    r["index"] = w.index;
    r["time_s"] = w.time_s;
    r["closest_m"] = w.closest_m;
    r["result"] = w.reached ? "reached" : "passed";
    records.append(r);
  }
  d["waypoints"] = records;
  return d;
}

struct PyRunResult {
  std::string status;  ///< MissionStatus name
  py::dict summary;
  py::object log;      ///< dict of arrays, or None
  py::object path_ned_m;
  std::optional<std::string> out_dir;
  std::string resolved_scenario;  ///< scenario.json's text (for auvlos.view)
};

/// Passes a run's events on to another observer and, about every 50 ms of wall time, takes the
/// GIL to let Python handle a pending signal (Ctrl-C): when a handler raises, the run is stopped
/// (RunOptions::stop) and the exception kept for the caller to raise.
class SignalCheckingObserver : public sim::Observer {
 public:
  explicit SignalCheckingObserver(sim::Observer& inner) : inner_(inner) {}

  void onStart(const sim::RunStart& start) override { inner_.onStart(start); }
  void onFinish(const sim::RunResult& result) override { inner_.onFinish(result); }
  void onSample(const sim::TickSample& sample) override {
    inner_.onSample(sample);
    const auto now = std::chrono::steady_clock::now();
    if (stop_ != 0 || now - last_check_ < std::chrono::milliseconds(50)) {
      return;
    }
    last_check_ = now;
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {
      error_ = std::make_exception_ptr(py::error_already_set());
      stop_ = 1;
    }
  }

  [[nodiscard]] sim::RunOptions options() const { return sim::RunOptions{&stop_}; }
  /// Raise what a signal handler raised during the run, if anything (with the GIL held).
  void rethrow() const {
    if (error_) {
      std::rethrow_exception(error_);
    }
  }

 private:
  sim::Observer& inner_;
  volatile std::sig_atomic_t stop_{0};
  std::exception_ptr error_;
  std::chrono::steady_clock::time_point last_check_{std::chrono::steady_clock::now()};
};

PyRunResult runOne(const ScenarioHandle& h, bool log, const py::object& out_dir, bool csv, bool summary_json) {
  const sim::Scenario& s = h.scenario;
  std::optional<std::string> dir;
  if (!out_dir.is_none()) {
    dir = pathText(out_dir);
  }
  const bool write_csv = dir && csv;
  const bool write_summary = dir && summary_json;
  sim::RunResult result;
  std::unique_ptr<ColumnObserver> observer;
  if (write_csv || write_summary) {
    makeDirs(*dir);
  }
  {
    py::gil_scoped_release nogil;
    observer = std::make_unique<ColumnObserver>(
        log, write_csv ? std::make_unique<sim::CsvLog>(*dir + "/log.csv") : nullptr);
    SignalCheckingObserver checking(*observer);
    result = sim::runScenario(s, checking, checking.options());
    if (result.status == sim::MissionStatus::kInterrupted) {  // nothing written, as auvsim
      const py::gil_scoped_acquire gil;
      checking.rethrow();
    }
    observer->commitCsv();
    if (write_csv || write_summary) {  // the resolved scenario, for the plots (plot_run.py)
      sim::AtomicFile file(*dir + "/scenario.json");
      file.stream() << sim::resolvedScenarioJson(s, result.path_ned_m);
      file.commit();
    }
    if (write_summary) {
      sim::AtomicFile file(*dir + "/summary.json");
      file.stream() << sim::toJson(result.summary);
      file.commit();
    }
  }
  PyRunResult out;
  out.status = sim::toString(result.status);
  out.summary = summaryDict(result.summary);
  out.log = log ? py::object(observer->columns()) : py::none();
  out.path_ned_m = pathArray(result.path_ned_m);
  out.out_dir = dir;
  out.resolved_scenario = sim::resolvedScenarioJson(s, result.path_ned_m);
  return out;
}

}  // namespace

void bindRuns(py::module_& m) {
  m.attr("LOG_COLUMNS") = logColumns();

  py::class_<PyRunResult>(m, "RunResult", "The outcome of run().")
      .def_readonly("status", &PyRunResult::status,
                    "mission status: completed, time_limit, local_minimum, planner_failed, divergence, "
                    "surfaced, grounded, plant_singularity, plant_non_finite, plant_integrator_failed, interrupted")
      .def_readonly("summary", &PyRunResult::summary,
                    "auvsim's summary.json as a dict (NaN where the JSON has null)")
      .def_readonly("log", &PyRunResult::log,
                    "dict {CSV column name: 1-D array} (see LOG_COLUMNS), or None with log=False")
      .def_readonly("path_ned_m", &PyRunResult::path_ned_m, "waypoints flown, (n, 3) NED [m] (planned ones for a planner)")
      .def_readonly("out_dir", &PyRunResult::out_dir, "folder written, or None")
      .def_readonly("resolved_scenario", &PyRunResult::resolved_scenario,
                    "the resolved scenario as JSON text (what scenario.json holds)")
      .def_property_readonly("reached", [](const PyRunResult& r) { return r.status == "completed"; })
      .def("__repr__", [](const PyRunResult& r) { return "<auvlos.RunResult " + r.status + ">"; });

  m.def("run", &runOne, py::arg("scenario"), py::kw_only(), py::arg("log") = true, py::arg("out_dir") = py::none(),
        py::arg("csv") = true, py::arg("summary_json") = true, R"doc(
Fly a scenario to its end (the loop of auvsim), with the GIL released.

log: keep the log as NumPy columns (RunResult.log). out_dir: also write log.csv (unless
csv=False) and summary.json (unless summary_json=False) there, byte for byte what auvsim writes,
with scenario.json, the resolved scenario plot_run.py draws from; nothing is written without it. Raises ValueError when the scenario does not fit the core.
Ctrl-C (any signal handler that raises) stops the run within about 50 ms of wall time and is
raised here; nothing is written then.)doc");
}

}  // namespace auvlos::python
