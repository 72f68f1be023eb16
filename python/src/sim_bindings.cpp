/// @file
/// The simulator from Python: scenarios (file, YAML text, dict) with overrides, runs whose log
/// comes back as NumPy columns, and campaigns with their KPI table (the plant: plant_bindings.cpp).
#include <array>
#include <chrono>
#include <csignal>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "auvlos/sim/campaign/campaign.hpp"
#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"
#include "bindings.hpp"
#include "scenario_handle.hpp"

namespace auvlos::python {

namespace {

using sim::kCsvColumns;

// --- the log columns ----------------------------------------------------------------------

/// How the log's columns come back: dtype, unit, meaning (in kCsvColumns order).
struct ColumnDoc {
  const char* dtype;
  const char* unit;
  const char* meaning;
};
constexpr std::array<ColumnDoc, kCsvColumns.size()> kColumnDocs{{
    {"float64", "s", "simulated time"},
    {"float64", "m", "north position x (NED)"},
    {"float64", "m", "east position y (NED)"},
    {"float64", "m", "depth z (NED, down > 0)"},
    {"float64", "rad", "roll phi"},
    {"float64", "rad", "pitch theta, > 0 nose up"},
    {"float64", "rad", "heading psi"},
    {"float64", "m/s", "surge u (body)"},
    {"float64", "m/s", "sway v (body)"},
    {"float64", "m/s", "heave w (body)"},
    {"float64", "rad/s", "roll rate p"},
    {"float64", "rad/s", "pitch rate q"},
    {"float64", "rad/s", "yaw rate r"},
    {"float64", "rad", "rudder state delta_r (the fins' equivalent), > 0 turns to starboard"},
    {"float64", "rad", "stern-plane state delta_s (the fins' equivalent), > 0 nose down"},
    {"float64", "rpm", "propeller state n"},
    {"float64", "rad", "rudder command (the autopilot's)"},
    {"float64", "rad", "stern-plane command (the autopilot's)"},
    {"float64", "rpm", "propeller command"},
    {"float64", "rad", "heading command psi_d"},
    {"float64", "rad", "pitch command theta_d (guidance or depth hold)"},
    {"float64", "m/s", "speed command u_d"},
    {"int32", "-", "active segment k (waypoint k to k+1)"},
    {"float64", "m", "along-track error x_e (field: distance flown)"},
    {"float64", "m", "cross-track error y_e, > 0 to starboard"},
    {"float64", "m", "vertical-track error z_e, > 0 below"},
    {"float64", "m^2", "V_e = (y_e^2 + z_e^2) / 2"},
    {"<U", "-", "guidance status name (auvlos::Status)"},
    {"<U", "-", "navigation health (NavHealth name)"},
    {"<U", "-", "navigation action: use, dead_reckon or hold"},
    {"float64", "s", "time since the last accepted position fix"},
    {"float64", "m", "navigation sample fed to the tick: north x (noise and faults included)"},
    {"float64", "m", "navigation sample: east y"},
    {"float64", "m", "navigation sample: depth z"},
    {"float64", "rad", "navigation sample: roll phi"},
    {"float64", "rad", "navigation sample: pitch theta"},
    {"float64", "rad", "navigation sample: heading psi"},
    {"float64", "m/s", "navigation sample: surge u"},
    {"float64", "m/s", "navigation sample: sway v"},
    {"float64", "rad/s", "navigation sample: pitch rate q"},
    {"float64", "rad/s", "navigation sample: yaw rate r"},
    {"int8", "-", "1 while the rudder command was at its limit"},
    {"int8", "-", "1 while the stern-plane command was at its limit"},
    {"int8", "-", "1 while the speed loop's propeller command was at the rpm limit"},
    {"float64", "rad", "fin 1 state (mount 270 deg: top rudder), > 0 turns to starboard"},
    {"float64", "rad", "fin 2 state (mount 90 deg: bottom rudder), > 0 turns to port"},
    {"float64", "rad", "fin 3 state (mount 180 deg: port stern plane), > 0 nose up"},
    {"float64", "rad", "fin 4 state (mount 0 deg: starboard stern plane), > 0 nose down"},
    {"float64", "rad", "fin 1 command after the allocation"},
    {"float64", "rad", "fin 2 command after the allocation"},
    {"float64", "rad", "fin 3 command after the allocation"},
    {"float64", "rad", "fin 4 command after the allocation"},
}};

constexpr std::size_t kSegmentColumn = 22;
constexpr std::size_t kStatusColumn = 27;  // status, nav_health, nav_action: 27..29
constexpr std::size_t kFlagColumn = 41;    // rudder, stern-plane, propeller saturation: 41..43
// then the fins' states and commands, 44..51, numbers

/// Names of a text column, as codes into a small table (the names are the core's static ones).
class NameColumn {
 public:
  void push(const char* name) {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (ptrs_[i] == name || names_[i] == name) {
        codes_.push_back(static_cast<unsigned char>(i));
        return;
      }
    }
    if (names_.size() == 255) {
      throw std::runtime_error("log: more than 255 distinct names in a text column");
    }
    ptrs_.push_back(name);
    names_.emplace_back(name);
    codes_.push_back(static_cast<unsigned char>(names_.size() - 1));
  }
  void reserve(std::size_t n) { codes_.reserve(n); }
  py::array array() const { return namesArray(codes_, names_); }

 private:
  std::vector<const char*> ptrs_;
  std::vector<std::string> names_;
  std::vector<unsigned char> codes_;
};

/// Fills the log column by column while the run goes on (no Python object per row; no GIL),
/// and writes the CSV too when asked.
class ColumnObserver : public sim::Observer {
 public:
  ColumnObserver(bool keep, std::unique_ptr<sim::CsvLog> csv) : keep_(keep), csv_(std::move(csv)) {}

  void onStart(const sim::RunStart& start) override {
    if (!keep_ || start.scenario == nullptr) {
      return;
    }
    const sim::SimConfig& c = start.scenario->sim;
    const double per_log = std::max(1.0, std::round(1.0 / (c.log_rate_hz * c.dt_s)));
    const double rows = std::ceil(c.t_max_s / c.dt_s) / per_log + 2.0;
    const auto n = rows < 5.0e7 ? static_cast<std::size_t>(rows) : std::size_t{0};
    for (auto& col : numbers_) {
      col.reserve(n);
    }
    segment_.reserve(n);
    for (auto& col : flags_) {
      col.reserve(n);
    }
    for (auto& col : names_) {
      col.reserve(n);
    }
  }

  void onSample(const sim::TickSample& s) override {
    if (csv_) {
      csv_->write(s);
    }
    if (!keep_) {
      return;
    }
    std::size_t i = 0;
    const auto num = [this, &i](double v) { numbers_[i++].push_back(v); };
    num(s.t_s);
    for (int k = 0; k < 6; ++k) {
      num(s.eta[k]);
    }
    for (int k = 0; k < 6; ++k) {
      num(s.nu[k]);
    }
    for (int k = 0; k < 3; ++k) {
      num(s.actuators[k]);
    }
    for (int k = 0; k < 3; ++k) {
      num(s.commands[k]);
    }
    num(s.psi_d_rad);
    num(s.theta_d_rad);
    num(s.u_d_mps);
    ++i;  // segment
    segment_.push_back(static_cast<std::int32_t>(s.segment));
    for (int k = 0; k < 3; ++k) {
      num(s.track_error_m[k]);
    }
    num(s.v_e_m2);
    names_[0].push(s.status);
    names_[1].push(s.nav_health);
    names_[2].push(s.nav_action);
    i = kStatusColumn + 3;
    num(s.nav_fix_age_s);
    const NavState<double>& n = s.nav;
    for (const double v : {n.pos_ned.x(), n.pos_ned.y(), n.pos_ned.z(), n.roll_rad, n.pitch_rad, n.heading_rad,
                           n.surge_mps, n.sway_mps, n.pitch_rate_radps, n.yaw_rate_radps}) {
      num(v);
    }
    flags_[0].push_back(static_cast<std::int8_t>(s.rudder_saturated ? 1 : 0));
    flags_[1].push_back(static_cast<std::int8_t>(s.stern_plane_saturated ? 1 : 0));
    flags_[2].push_back(static_cast<std::int8_t>(s.propeller_saturated ? 1 : 0));
    i = kFlagColumn + 3;
    for (const auto* fins : {&s.fins_rad, &s.fin_commands_rad}) {
      for (const double v : *fins) {
        num(v);
      }
    }
  }

  void commitCsv() {
    if (csv_) {
      csv_->commit();
    }
  }

  /// The columns as a dict {CSV column name: array}; the buffers move into the arrays.
  py::dict columns() {
    py::dict out;
    for (std::size_t c = 0; c < kCsvColumns.size(); ++c) {
      if (c == kSegmentColumn) {
        out[kCsvColumns[c]] = adopt(std::move(segment_));
      } else if (c >= kStatusColumn && c < kStatusColumn + 3) {
        out[kCsvColumns[c]] = names_[c - kStatusColumn].array();
      } else if (c >= kFlagColumn && c < kFlagColumn + 3) {
        out[kCsvColumns[c]] = adopt(std::move(flags_[c - kFlagColumn]));
      } else {
        out[kCsvColumns[c]] = adopt(std::move(numbers_[c]));
      }
    }
    return out;
  }

 private:
  bool keep_;
  std::unique_ptr<sim::CsvLog> csv_;
  std::array<std::vector<double>, kCsvColumns.size()> numbers_{};  // by column index (gaps unused)
  std::vector<std::int32_t> segment_;
  std::array<NameColumn, 3> names_{};
  std::array<std::vector<std::int8_t>, 3> flags_{};  // saturation flags, from kFlagColumn
};

/// mkdir -p, by Python's os.makedirs (its OSError carries the reason).
void makeDirs(const std::string& dir) {
  py::module_::import("os").attr("makedirs")(dir, py::arg("exist_ok") = true);
}

std::string pathText(py::handle p) { return py::str(py::module_::import("os").attr("fspath")(p)).cast<std::string>(); }

// --- summaries as dicts --------------------------------------------------------------------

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

// --- results -------------------------------------------------------------------------------

struct PyRunResult {
  std::string status;  ///< MissionStatus name
  py::dict summary;
  py::object log;      ///< dict of arrays, or None
  py::object path_ned_m;
  std::optional<std::string> out_dir;
  std::string resolved_scenario;  ///< scenario.json's text (for auvlos.view)
};

struct PyCampaignResult {
  py::dict kpi;
  py::object summary;  ///< dict, or None for a shard that is not the whole campaign
  std::size_t runs{0};
  std::optional<std::string> out_dir;
};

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

// --- loading ------------------------------------------------------------------------------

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

  py::list columns;
  for (std::size_t c = 0; c < kCsvColumns.size(); ++c) {
    columns.append(py::make_tuple(kCsvColumns[c], kColumnDocs[c].dtype, kColumnDocs[c].unit, kColumnDocs[c].meaning));
  }
  m.attr("LOG_COLUMNS") = columns;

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
