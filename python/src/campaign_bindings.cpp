/// @file
/// run_campaign() from Python: a Monte-Carlo campaign with the GIL released, its KPI table as
/// NumPy columns named as in kpi.csv and its summary as a dict.
#include <array>
#include <csignal>
#include <cstdint>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "auvlos/sim/campaign/campaign.hpp"
#include "log_arrays.hpp"
#include "scenario_handle.hpp"
#include "sim_parts.hpp"

namespace auvlos::python {

namespace {

py::dict statsDict(const sim::MetricStats& m) {
  py::dict d;
  d["count"] = m.count;
  d["mean"] = m.mean;
  d["min"] = m.min;
  d["p50"] = m.p50;
  d["p90"] = m.p90;
  d["p95"] = m.p95;
  d["p99"] = m.p99;
  d["max"] = m.max;
  return d;
}

py::dict campaignSummaryDict(const sim::CampaignSummary& s) {
  py::dict d;
  d["runs"] = s.runs;
  d["reached"] = s.reached;
  d["success_rate"] = s.success_rate;
  py::dict statuses;
  for (const auto& [name, n] : s.statuses) {
    statuses[py::str(name)] = n;
  }
  d["statuses"] = statuses;
  d["waypoints_passed"] = s.waypoints_passed;
  for (const sim::SummaryMetric& m : sim::kSummaryMetrics) {
    d[m.name] = statsDict(s.*m.stats);
  }
  return d;
}

/// The KPI table as columns named as in kpi.csv.
py::dict kpiColumns(const std::vector<sim::KpiRow>& rows) {
  const std::size_t n = rows.size();
  std::vector<std::uint64_t> run(n);
  std::vector<std::uint64_t> seed(n);
  std::array<std::vector<double>, 6> draw;
  std::vector<bool> reached_flags(n);
  std::vector<std::int32_t> waypoints(n);
  std::vector<std::int32_t> passed(n);
  std::vector<double> miss(n);
  std::array<std::vector<double>, 7> kpi;
  for (auto& v : draw) {
    v.resize(n);
  }
  for (auto& v : kpi) {
    v.resize(n);
  }
  NameColumn status;
  py::array_t<bool> reached(static_cast<py::ssize_t>(n));
  auto reached_w = reached.mutable_unchecked<1>();
  for (std::size_t i = 0; i < n; ++i) {
    const sim::KpiRow& r = rows[i];
    run[i] = r.draw.run;
    seed[i] = r.draw.seed;
    draw[0][i] = r.draw.north_offset_m;
    draw[1][i] = r.draw.east_offset_m;
    draw[2][i] = r.draw.depth_offset_m;
    draw[3][i] = r.draw.heading_offset_rad;
    draw[4][i] = r.draw.current_speed_mps;
    draw[5][i] = r.draw.current_direction_rad;
    reached_w(static_cast<py::ssize_t>(i)) = r.reached;
    status.push(r.status.c_str());
    waypoints[i] = r.waypoints_reached;
    passed[i] = r.waypoints_passed;
    miss[i] = r.worst_miss_m;
    kpi[0][i] = r.time_s;
    kpi[1][i] = r.cross_track_rms_m;
    kpi[2][i] = r.cross_track_max_m;
    kpi[3][i] = r.final_position_error_m;
    kpi[4][i] = r.rudder_saturated_s;
    kpi[5][i] = r.stern_plane_saturated_s;
    kpi[6][i] = r.propeller_saturated_s;
  }
  py::dict d;
  d["run"] = adopt(std::move(run));
  d["seed"] = adopt(std::move(seed));
  const char* draw_names[] = {"north_offset_m", "east_offset_m", "depth_offset_m", "heading_offset_rad",
                              "current_speed_mps", "current_direction_rad"};
  for (std::size_t k = 0; k < draw.size(); ++k) {
    d[draw_names[k]] = adopt(std::move(draw[k]));
  }
  d["reached"] = reached;
  d["status"] = status.array();
  d["waypoints_reached"] = adopt(std::move(waypoints));
  d["waypoints_passed"] = adopt(std::move(passed));
  d["worst_miss_m"] = adopt(std::move(miss));
  const char* kpi_names[] = {"time_s",           "cross_track_rms_m",       "cross_track_max_m",    "final_position_error_m",
                             "rudder_saturated_s", "stern_plane_saturated_s", "propeller_saturated_s"};
  for (std::size_t k = 0; k < kpi.size(); ++k) {
    d[kpi_names[k]] = adopt(std::move(kpi[k]));
  }
  return d;
}

struct PyCampaignResult {
  py::dict kpi;
  py::object summary;  ///< dict, or None for a shard that is not the whole campaign
  std::size_t runs{0};
  std::optional<std::string> out_dir;
};

sim::Shard shardOf(const py::object& shard) {
  if (shard.is_none()) {
    return {};
  }
  if (PyUnicode_Check(shard.ptr())) {
    return sim::parseShard(shard.cast<std::string>());
  }
  const auto t = shard.cast<py::tuple>();
  if (t.size() != 2) {
    throw py::value_error("shard: 'K/N' or a pair (K, N)");
  }
  return sim::parseShard(std::to_string(t[0].cast<long long>()) + "/" + std::to_string(t[1].cast<long long>()));
}

sim::CampaignVariation variationOf(const py::object& v) {
  sim::CampaignVariation out;
  if (v.is_none()) {
    return out;
  }
  const auto d = v.cast<py::dict>();
  for (const auto& [key_obj, value] : d) {
    const auto key = key_obj.cast<std::string>();
    const auto x = value.cast<double>();
    if (key == "position_m") {
      out.position_m = x;
    } else if (key == "depth_m") {
      out.depth_m = x;
    } else if (key == "heading_rad") {
      out.heading_rad = x;
    } else if (key == "current_speed_min_mps") {
      out.current_speed_min_mps = x;
    } else if (key == "current_speed_max_mps") {
      out.current_speed_max_mps = x;
    } else if (key == "current_direction_rad") {
      out.current_direction_rad = x;
    } else {
      throw py::key_error("variation: unknown key '" + key +
                          "' (position_m, depth_m, heading_rad, current_speed_min_mps, "
                          "current_speed_max_mps, current_direction_rad)");
    }
  }
  return out;
}

PyCampaignResult campaign(const ScenarioHandle& h, std::size_t runs, std::uint64_t seed, unsigned threads,
                          const py::object& shard, const py::object& variation, const py::object& out_dir,
                          const py::object& progress) {
  sim::CampaignConfig config;
  config.runs = runs;
  config.seed = seed;
  config.variation = variationOf(variation);
  sim::CampaignRunOptions options;
  options.threads = threads;
  options.shard = shardOf(shard);
  volatile std::sig_atomic_t stop = 0;
  options.stop = &stop;
  std::exception_ptr callback_error;
  std::mutex callback_mutex;
  // After each run: Ctrl-C (seen when the run ended on the calling thread) and progress().
  // Either raising stops the campaign: no further runs start, the exception is raised.
  options.progress = [&](std::size_t done, std::size_t total) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) {
        throw py::error_already_set();
      }
      if (!progress.is_none()) {
        progress(done, total);
      }
    } catch (py::error_already_set&) {
      const std::lock_guard<std::mutex> lock(callback_mutex);
      if (!callback_error) {
        callback_error = std::current_exception();
      }
      stop = 1;
    }
  };
  std::vector<sim::KpiRow> rows;
  {
    py::gil_scoped_release nogil;
    rows = sim::runCampaign(h.scenario, config, options);
  }
  if (callback_error) {
    std::rethrow_exception(callback_error);
  }
  const bool whole = options.shard.count == 1;
  PyCampaignResult out;
  out.runs = rows.size();
  out.kpi = kpiColumns(rows);
  out.summary = whole ? py::object(campaignSummaryDict(sim::summarise(rows))) : py::none();
  if (!out_dir.is_none()) {
    const std::string dir = pathText(out_dir);
    const sim::CampaignManifest manifest = sim::manifestOf(h.scenario, config, h.overrides, options.shard);
    py::gil_scoped_release nogil;
    sim::writeCampaign(dir, manifest, rows, whole);
    out.out_dir = dir;
  }
  return out;
}

}  // namespace

void bindCampaigns(py::module_& m) {
  py::class_<PyCampaignResult>(m, "CampaignResult", "The outcome of run_campaign().")
      .def_readonly("kpi", &PyCampaignResult::kpi, "dict {kpi.csv column: 1-D array}, rows in run order")
      .def_readonly("summary", &PyCampaignResult::summary,
                    "summary.json as a dict (None for a shard of a larger campaign)")
      .def_readonly("runs", &PyCampaignResult::runs, "rows in the table")
      .def_readonly("out_dir", &PyCampaignResult::out_dir, "folder written, or None");

  m.def("run_campaign", &campaign, py::arg("scenario"), py::kw_only(), py::arg("runs"), py::arg("seed") = 1,
        py::arg("threads") = 0, py::arg("shard") = py::none(), py::arg("variation") = py::none(),
        py::arg("out_dir") = py::none(), py::arg("progress") = py::none(), R"doc(
A Monte-Carlo campaign (docs/campaigns.md), the runs spread over threads (0: the CPUs of the affinity mask, at most SLURM_CPUS_PER_TASK) with the
GIL released; the same rows as auvcampaign for the same scenario, runs and seed.

shard: "K/N" or (K, N). variation: dict of CampaignVariation ranges (position_m, depth_m,
heading_rad, current_speed_min_mps, current_speed_max_mps, current_direction_rad).
out_dir: write campaign.json, kpi.csv (and summary.json for a whole campaign) there.
progress: called as progress(done, total) after each run; an exception from it stops the
campaign (no further runs start) and is raised. Ctrl-C does the same.)doc");
}

}  // namespace auvlos::python
