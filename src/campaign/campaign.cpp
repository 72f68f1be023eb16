/// @file
/// Monte-Carlo campaigns: seeded draws, the thread pool, KPI CSV, summary, manifest, merge.
#include "auvlos/sim/campaign/campaign.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <sched.h>
#include <set>
#include <thread>
#include <utility>

#include "../log/json_out.hpp"
#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/input_file.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/log/version.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace auvlos::sim {

namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;  // 2^64 / golden ratio, SplitMix64's increment
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// SplitMix64 as a stream: each next() advances by the golden increment and finalises.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) noexcept : state_(seed) {}
  std::uint64_t next() noexcept {
    state_ += kGolden;
    return splitMix64(state_);
  }
  /// Uniform in [0, 1) from the top 53 bits.
  double uniform() noexcept { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [-r, r).
  double symmetric(double r) noexcept { return r * (2.0 * uniform() - 1.0); }

 private:
  std::uint64_t state_;  // generator state
};

/// A number as the KPI CSV and the summary write it ("nan" for NaN).
std::string number(double v) {
  if (std::isnan(v)) {
    return "nan";
  }
  std::string s;
  appendNumber(s, v);
  return s;
}

/// The value the KPI CSV keeps of v (what parsing its text gives back).
double keep(double v) { return std::isnan(v) ? kNaN : std::strtod(number(v).c_str(), nullptr); }



void requireValid(const CampaignConfig& c) {
  if (c.runs == 0 || c.runs > kMaxCampaignRuns) {
    throw CampaignError("runs: must be in [1, " + std::to_string(kMaxCampaignRuns) + "] (got " + std::to_string(c.runs) +
                        ")");
  }
  const CampaignVariation& v = c.variation;
  const double ranges[] = {v.position_m, v.depth_m, v.heading_rad, v.current_speed_min_mps, v.current_speed_max_mps,
                           v.current_direction_rad};
  for (const double r : ranges) {
    if (!std::isfinite(r) || r < 0.0) {
      throw CampaignError("variation: every range must be finite and >= 0");
    }
  }
  if (v.current_speed_min_mps > v.current_speed_max_mps) {
    throw CampaignError("variation: current speed min must not exceed max");
  }
}

KpiRow kpiOf(const RunDraw& draw, const RunResult& r) {
  KpiRow row;
  row.draw = draw;
  row.reached = r.summary.reached;
  row.status = r.summary.status;
  row.waypoints_reached = r.summary.waypoints_reached;
  row.waypoints_passed = r.summary.waypoints_passed;
  row.worst_miss_m = r.summary.worst_miss_m;
  row.time_s = r.summary.sim_time_s;
  row.cross_track_rms_m = r.summary.cross_track_rms_m;
  row.cross_track_max_m = r.summary.cross_track_max_m;
  row.final_position_error_m = r.summary.final_position_error_m;
  row.rudder_saturated_s = r.summary.rudder_saturated_s;
  row.stern_plane_saturated_s = r.summary.stern_plane_saturated_s;
  row.propeller_saturated_s = r.summary.propeller_saturated_s;
  return row;
}

/// Round every number of a row to what the CSV keeps.
KpiRow kept(KpiRow row) {
  RunDraw& d = row.draw;
  for (double* v : {&d.north_offset_m, &d.east_offset_m, &d.depth_offset_m, &d.heading_offset_rad,
                    &d.current_speed_mps, &d.current_direction_rad, &row.time_s, &row.worst_miss_m, &row.cross_track_rms_m,
                    &row.cross_track_max_m, &row.final_position_error_m, &row.rudder_saturated_s,
                    &row.stern_plane_saturated_s, &row.propeller_saturated_s}) {
    *v = keep(*v);
  }
  return row;
}

/// Largest campaign.json read [bytes] (its overrides are the only free-length part).
constexpr std::size_t kMaxManifestBytes = std::size_t{1024} * 1024;
/// Largest kpi.csv read [bytes]: a row is under 400 bytes, kMaxCampaignRuns rows fit.
constexpr std::size_t kMaxKpiCsvBytes = std::size_t{512} * 1024 * 1024;

std::string readFile(const std::string& path, std::size_t max_bytes) {
  try {
    return readInputFile(path, max_bytes, "campaign file");
  } catch (const InputFileError& e) {
    throw CampaignError(e.what());
  }
}

/// The manifest without its shard: what every shard of one campaign shares.
std::string identity(CampaignManifest m) {
  m.shard = Shard{};
  return toJson(m);
}

std::string shardText(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

}  // namespace

// --- seeds and draws --------------------------------------------------------------------------

std::uint64_t splitMix64(std::uint64_t x) noexcept {
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t runSeed(std::uint64_t campaign_seed, std::size_t run_index) noexcept {
  return splitMix64(campaign_seed ^ (static_cast<std::uint64_t>(run_index) * kGolden));
}

Shard parseShard(const std::string& spec) {
  const auto slash = spec.find('/');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const std::string k = slash == std::string::npos ? "" : spec.substr(0, slash);
  const std::string n = slash == std::string::npos ? "" : spec.substr(slash + 1);
  if (!digits(k) || !digits(n)) {
    throw CampaignError("--shard '" + spec + "': expected K/N with whole numbers, e.g. 0/4");
  }
  Shard s{std::stoul(k), std::stoul(n)};
  if (s.count == 0 || s.index >= s.count) {
    throw CampaignError("--shard '" + spec + "': need 0 <= K < N");
  }
  if (s.count > kMaxCampaignRuns) {
    throw CampaignError("--shard '" + spec + "': at most " + std::to_string(kMaxCampaignRuns) + " shards");
  }
  return s;
}

RunRange shardRange(std::size_t runs, const Shard& shard) noexcept {
  if (shard.count == 0 || shard.index >= shard.count) {
    return RunRange{};
  }
  // floor(runs * k / count) without overflow: runs = q count + r.
  const std::size_t q = runs / shard.count;
  const std::size_t r = runs % shard.count;
  const auto at = [&](std::size_t k) { return q * k + r * k / shard.count; };
  return RunRange{at(shard.index), at(shard.index + 1)};
}

RunDraw drawRun(const CampaignConfig& config, const Scenario& base, std::size_t run_index) {
  const CampaignVariation& v = config.variation;
  RunDraw d;
  d.run = run_index;
  d.seed = runSeed(config.seed, run_index);
  SplitMix64 rng(d.seed);
  // Fixed draw order: one value per quantity whether or not its range is zero.
  d.north_offset_m = rng.symmetric(v.position_m);
  d.east_offset_m = rng.symmetric(v.position_m);
  d.depth_offset_m = rng.symmetric(v.depth_m);
  d.heading_offset_rad = rng.symmetric(v.heading_rad);
  const double speed_u = rng.uniform();
  d.current_speed_mps = v.current_speed_max_mps > 0.0
                            ? v.current_speed_min_mps + speed_u * (v.current_speed_max_mps - v.current_speed_min_mps)
                            : base.current.mean_speed_mps;
  d.current_direction_rad = base.current.mean_direction_rad + rng.symmetric(v.current_direction_rad);
  d.sim_seed = static_cast<std::uint32_t>(rng.next() >> 32);
  return d;
}

Scenario applyDraw(const Scenario& base, const RunDraw& draw) {
  Scenario s = base;
  s.initial.pos_ned_m += Vec3<double>(draw.north_offset_m, draw.east_offset_m, draw.depth_offset_m);
  s.initial.pos_ned_m.z() = std::max(0.0, s.initial.pos_ned_m.z());
  s.initial.heading_rad += draw.heading_offset_rad;
  s.current.mean_speed_mps = draw.current_speed_mps;
  s.current.mean_direction_rad = draw.current_direction_rad;
  s.sim.seed = draw.sim_seed;
  s.outputs.csv = false;
  s.outputs.summary_json = false;
  s.outputs.plots = false;
  return s;
}

// --- the pool ----------------------------------------------------------------------------------

unsigned defaultThreads() noexcept {
  unsigned n = std::max(1U, std::thread::hardware_concurrency());
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) {
    n = static_cast<unsigned>(CPU_COUNT(&set));
  }
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    char* end = nullptr;
    const unsigned long v = std::strtoul(slurm, &end, 10);
    if (end != slurm && *end == '\0' && v > 0 && v < n) {
      n = static_cast<unsigned>(v);
    }
  }
  return n;
}

std::vector<KpiRow> runCampaign(const Scenario& base, const CampaignConfig& config, const CampaignRunOptions& options) {
  requireValid(config);
  if (options.shard.count == 0 || options.shard.index >= options.shard.count) {
    throw CampaignError("shard: need 0 <= K < N");
  }
  const RunRange range = shardRange(config.runs, options.shard);
  const std::size_t n = range.end - range.begin;
  // Rows are kept as they finish, never reserved for the whole campaign: `rows` holds the
  // finished prefix in run order, `pending` the runs finished ahead of an unfinished one
  // (and the rows of a resumed shard); `todo` the shard's runs still to fly.
  std::vector<KpiRow> rows;
  std::map<std::size_t, KpiRow> pending;
  for (const KpiRow& r : options.done) {
    if (r.draw.run < range.begin || r.draw.run >= range.end) {
      throw CampaignError("resume: run " + std::to_string(r.draw.run) + " is not in shard " + shardText(options.shard));
    }
    pending.emplace(r.draw.run - range.begin, r);
  }
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < n; ++i) {
    if (pending.count(i) == 0) {
      todo.push_back(i);
    }
  }
  const auto flush = [&] {
    for (auto it = pending.find(rows.size()); it != pending.end(); it = pending.find(rows.size())) {
      rows.push_back(std::move(it->second));
      pending.erase(it);
    }
  };
  flush();
  std::atomic<std::size_t> next{0};
  std::atomic<bool> abort{false};
  std::mutex mutex;  // guards rows, pending, finished, error and the progress callback
  std::size_t finished = n - todo.size();
  std::exception_ptr error;

  const auto worker = [&] {
    for (;;) {
      if (abort.load() || (options.stop != nullptr && *options.stop != 0)) {
        return;
      }
      const std::size_t k = next.fetch_add(1);
      if (k >= todo.size()) {
        return;
      }
      const std::size_t i = todo[k];
      KpiRow row;
      const bool tracked = options.on_track && range.begin + i < kMaxTrackedRuns;
      TrackRecorder track(trackInterval(base));
      try {
        const RunDraw draw = drawRun(config, base, range.begin + i);
        Observer quiet;
        row = kept(kpiOf(draw, runScenario(applyDraw(base, draw), tracked ? track : quiet)));
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) {
          error = std::current_exception();
        }
        abort.store(true);
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      if (tracked) {
        options.on_track(range.begin + i, track.samples());
      }
      if (options.on_row) {
        options.on_row(row);
      }
      pending.emplace(i, std::move(row));
      flush();
      ++finished;
      if (options.progress) {
        options.progress(finished, n);
      }
    }
  };
  unsigned threads = options.threads != 0 ? options.threads : defaultThreads();
  threads = static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(threads, todo.size())));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) {
    pool.emplace_back(worker);
  }
  worker();
  for (auto& t : pool) {
    t.join();
  }
  if (error) {
    std::rethrow_exception(error);
  }
  return rows;  // the runs finished before the first unfinished one
}

// --- KPI CSV -----------------------------------------------------------------------------------

const std::string& kpiCsvHeader() {
  static const std::string header =
      "run,seed,north_offset_m,east_offset_m,depth_offset_m,heading_offset_rad,current_speed_mps,"
      "current_direction_rad,reached,status,waypoints_reached,waypoints_passed,worst_miss_m,time_s,"
      "cross_track_rms_m,cross_track_max_m,final_position_error_m,rudder_saturated_s,stern_plane_saturated_s,"
      "propeller_saturated_s";
  return header;
}

std::string toKpiCsvLine(const KpiRow& r) {
  const RunDraw& d = r.draw;
  return std::to_string(d.run) + "," + std::to_string(d.seed) + "," + number(d.north_offset_m) + "," +
         number(d.east_offset_m) + "," + number(d.depth_offset_m) + "," + number(d.heading_offset_rad) + "," +
         number(d.current_speed_mps) + "," + number(d.current_direction_rad) + "," + (r.reached ? "1" : "0") + "," +
         r.status + "," + std::to_string(r.waypoints_reached) + "," + std::to_string(r.waypoints_passed) + "," +
         number(r.worst_miss_m) + "," + number(r.time_s) + "," + number(r.cross_track_rms_m) + "," +
         number(r.cross_track_max_m) + "," + number(r.final_position_error_m) + "," + number(r.rudder_saturated_s) +
         "," + number(r.stern_plane_saturated_s) + "," + number(r.propeller_saturated_s) + "\n";
}

std::string toKpiCsv(const std::vector<KpiRow>& rows) {
  std::string out = kpiCsvHeader() + "\n";
  for (const KpiRow& r : rows) {
    out += toKpiCsvLine(r);
  }
  return out;
}

std::vector<KpiRow> parseKpiCsv(const std::string& text, const std::string& origin) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kpiCsvHeader()) {
    throw CampaignError(origin + ":1: not a KPI table (unexpected header)");
  }
  std::vector<KpiRow> rows;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) {
      f.push_back(cell);
    }
    const auto bad = [&](const std::string& why) { return CampaignError(origin + ":" + std::to_string(line_no) + ": " + why); };
    if (rows.size() == kMaxCampaignRuns) {
      throw bad("more than " + std::to_string(kMaxCampaignRuns) + " runs");
    }
    if (f.size() != 20) {
      throw bad("expected 20 fields, got " + std::to_string(f.size()));
    }
    const auto num = [&](const std::string& s) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0') {
        throw bad("not a number: '" + s + "'");
      }
      return v;
    };
    const auto whole = [&](const std::string& s) {
      char* end = nullptr;
      const unsigned long long v = std::strtoull(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || s[0] == '-') {
        throw bad("not a whole number: '" + s + "'");
      }
      return v;
    };
    KpiRow r;
    r.draw.run = static_cast<std::size_t>(whole(f[0]));
    r.draw.seed = whole(f[1]);
    r.draw.north_offset_m = num(f[2]);
    r.draw.east_offset_m = num(f[3]);
    r.draw.depth_offset_m = num(f[4]);
    r.draw.heading_offset_rad = num(f[5]);
    r.draw.current_speed_mps = num(f[6]);
    r.draw.current_direction_rad = num(f[7]);
    r.reached = whole(f[8]) != 0;
    r.status = f[9];
    r.waypoints_reached = static_cast<int>(whole(f[10]));
    r.waypoints_passed = static_cast<int>(whole(f[11]));
    r.worst_miss_m = num(f[12]);
    r.time_s = num(f[13]);
    r.cross_track_rms_m = num(f[14]);
    r.cross_track_max_m = num(f[15]);
    r.final_position_error_m = num(f[16]);
    r.rudder_saturated_s = num(f[17]);
    r.stern_plane_saturated_s = num(f[18]);
    r.propeller_saturated_s = num(f[19]);
    rows.push_back(r);
  }
  return rows;
}

// --- summary -----------------------------------------------------------------------------------

double percentile(const std::vector<double>& sorted, double p) noexcept {
  if (sorted.empty()) {
    return kNaN;
  }
  const double h = static_cast<double>(sorted.size() - 1) * std::clamp(p, 0.0, 1.0);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

MetricStats metricStats(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }), values.end());
  std::sort(values.begin(), values.end());
  MetricStats m;
  m.count = values.size();
  double sum = 0.0;
  for (const double v : values) {  // ascending order: the same sum for the same set of values
    sum += v;
  }
  m.mean = values.empty() ? kNaN : sum / static_cast<double>(values.size());
  m.min = values.empty() ? kNaN : values.front();
  m.max = values.empty() ? kNaN : values.back();
  m.p50 = percentile(values, 0.50);
  m.p90 = percentile(values, 0.90);
  m.p95 = percentile(values, 0.95);
  m.p99 = percentile(values, 0.99);
  return m;
}

CampaignSummary summarise(const std::vector<KpiRow>& rows) {
  CampaignSummary s;
  s.runs = rows.size();
  std::array<std::vector<double>, kSummaryMetrics.size()> values;
  for (const KpiRow& r : rows) {
    s.reached += r.reached ? 1 : 0;
    ++s.statuses[r.status];
    s.waypoints_passed += static_cast<std::size_t>(r.waypoints_passed);
    for (std::size_t k = 0; k < kSummaryMetrics.size(); ++k) {
      if (r.reached || !kSummaryMetrics[k].completed_runs_only) {
        values[k].push_back(r.*kSummaryMetrics[k].row);
      }
    }
  }
  s.success_rate = s.runs == 0 ? 0.0 : static_cast<double>(s.reached) / static_cast<double>(s.runs);
  for (std::size_t k = 0; k < kSummaryMetrics.size(); ++k) {
    s.*kSummaryMetrics[k].stats = metricStats(std::move(values[k]));
  }
  return s;
}

std::string toJson(const CampaignSummary& s, const std::string& scenario_name, const CampaignConfig& config) {
  const auto stats = [](const MetricStats& m) {
    nlohmann::ordered_json j;
    j["count"] = m.count;
    j["mean"] = jsonNumber(m.mean);
    j["min"] = jsonNumber(m.min);
    j["p50"] = jsonNumber(m.p50);
    j["p90"] = jsonNumber(m.p90);
    j["p95"] = jsonNumber(m.p95);
    j["p99"] = jsonNumber(m.p99);
    j["max"] = jsonNumber(m.max);
    return j;
  };
  nlohmann::ordered_json statuses = nlohmann::ordered_json::object();
  for (const auto& [name, count] : s.statuses) {
    statuses[name] = count;
  }
  nlohmann::ordered_json j;
  j["scenario"] = scenario_name;
  j["campaign_runs"] = config.runs;
  j["seed"] = config.seed;
  j["runs"] = s.runs;
  j["reached"] = s.reached;
  j["success_rate"] = jsonNumber(s.success_rate);
  j["statuses"] = statuses;
  j["waypoints_passed"] = s.waypoints_passed;
  for (const SummaryMetric& m : kSummaryMetrics) {
    j[m.name] = stats(s.*m.stats);
  }
  return jsonText(j);
}

// --- manifest, files, merge --------------------------------------------------------------------

CampaignManifest manifestOf(const Scenario& scenario, const CampaignConfig& config,
                            const std::vector<std::string>& overrides, const Shard& shard) {
  CampaignManifest m;
  m.scenario = scenario.name;
  m.scenario_hash = scenarioHash(scenario);
  m.auvlos_version = toolVersion();
  m.config = config;
  m.overrides = overrides;
  m.shard = shard;
  return m;
}

std::string toJson(const CampaignManifest& m) {
  const CampaignVariation& v = m.config.variation;
  nlohmann::ordered_json variation;
  variation["position_m"] = jsonNumber(v.position_m);
  variation["depth_m"] = jsonNumber(v.depth_m);
  variation["heading_rad"] = jsonNumber(v.heading_rad);
  variation["current_speed_min_mps"] = jsonNumber(v.current_speed_min_mps);
  variation["current_speed_max_mps"] = jsonNumber(v.current_speed_max_mps);
  variation["current_direction_rad"] = jsonNumber(v.current_direction_rad);
  nlohmann::ordered_json j;
  j["scenario"] = m.scenario;
  j["scenario_hash"] = m.scenario_hash;
  j["auvlos_version"] = m.auvlos_version;
  j["runs"] = m.config.runs;
  j["seed"] = m.config.seed;
  j["shard"] = shardText(m.shard);
  j["overrides"] = m.overrides;
  j["variation"] = variation;
  return jsonText(j);
}

CampaignManifest readManifest(const std::string& path) {
  CampaignManifest m;
  try {
    const nlohmann::json root = nlohmann::json::parse(readFile(path, kMaxManifestBytes));
    m.scenario = root.at("scenario").get<std::string>();
    m.scenario_hash = root.at("scenario_hash").get<std::string>();
    m.auvlos_version = root.at("auvlos_version").get<std::string>();
    m.config.runs = root.at("runs").get<std::size_t>();
    m.config.seed = root.at("seed").get<std::uint64_t>();
    m.shard = parseShard(root.at("shard").get<std::string>());
    for (const auto& o : root.at("overrides")) {
      m.overrides.push_back(o.get<std::string>());
    }
    const nlohmann::json& v = root.at("variation");
    m.config.variation.position_m = v.at("position_m").get<double>();
    m.config.variation.depth_m = v.at("depth_m").get<double>();
    m.config.variation.heading_rad = v.at("heading_rad").get<double>();
    m.config.variation.current_speed_min_mps = v.at("current_speed_min_mps").get<double>();
    m.config.variation.current_speed_max_mps = v.at("current_speed_max_mps").get<double>();
    m.config.variation.current_direction_rad = v.at("current_direction_rad").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw CampaignError(printable(path) + ": not a campaign manifest (" + printable(e.what()) + ")");
  }
  try {
    requireValid(m.config);
  } catch (const CampaignError& e) {
    throw CampaignError(printable(path) + ": not a campaign manifest (" + e.what() + ")");
  }
  return m;
}

void writeCampaign(const std::string& dir, const CampaignManifest& manifest, const std::vector<KpiRow>& rows,
                   bool summary) {
  std::filesystem::create_directories(dir);
  const auto write = [&](const std::string& name, const std::string& text) {
    AtomicFile f(dir + "/" + name);
    f.stream() << text;
    f.commit();
  };
  write("kpi.csv", toKpiCsv(rows));
  if (summary) {
    write("summary.json", toJson(summarise(rows), manifest.scenario, manifest.config));
  }
  write("campaign.json", toJson(manifest));
}

std::vector<KpiRow> parseKeptRows(const std::string& text, const std::string& origin, const CampaignConfig& config,
                                  const Shard& shard) {
  const std::size_t end = text.rfind('\n');
  std::vector<KpiRow> rows = parseKpiCsv(end == std::string::npos ? text : text.substr(0, end + 1), origin);
  const RunRange range = shardRange(config.runs, shard);
  std::set<std::size_t> seen;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RunDraw& d = rows[i].draw;
    if (d.run < range.begin || d.run >= range.end || d.seed != runSeed(config.seed, d.run) ||
        !seen.insert(d.run).second) {
      throw CampaignError(origin + ":" + std::to_string(i + 2) + ": run " + std::to_string(d.run) +
                          " is not a run of shard " + shardText(shard) + " of this campaign, or is there twice");
    }
  }
  return rows;
}

std::pair<CampaignManifest, std::vector<KpiRow>> mergeShards(const std::vector<std::string>& dirs) {
  if (dirs.empty()) {
    throw CampaignError("merge: no shard folders given");
  }
  std::vector<CampaignManifest> manifests;
  manifests.reserve(dirs.size());
  for (const std::string& d : dirs) {
    manifests.push_back(readManifest(d + "/campaign.json"));
  }
  const std::string common = identity(manifests.front());
  const std::size_t count = manifests.front().shard.count;
  std::vector<int> seen(count, -1);
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const CampaignManifest& m = manifests[i];
    const CampaignManifest& first = manifests.front();
    if (m.scenario_hash != first.scenario_hash) {
      throw CampaignError("merge: " + dirs[i] + " was flown from another scenario than " + dirs.front() +
                          " (resolved scenario hash " + m.scenario_hash + ", not " + first.scenario_hash +
                          "): an edited scenario file or other --set overrides");
    }
    if (m.auvlos_version != first.auvlos_version) {
      throw CampaignError("merge: " + dirs[i] + " was flown by auvlos " + m.auvlos_version + ", " + dirs.front() +
                          " by " + first.auvlos_version);
    }
    if (identity(m) != common) {
      throw CampaignError("merge: " + dirs[i] + " is from another campaign (scenario, runs, seed, overrides or "
                          "variation differ from " + dirs.front() + ")");
    }
    if (m.shard.count != count) {
      throw CampaignError("merge: " + dirs[i] + " is shard " + shardText(m.shard) + ", expected one of N = " +
                          std::to_string(count));
    }
    if (seen[m.shard.index] >= 0) {
      throw CampaignError("merge: shard " + shardText(m.shard) + " given twice (" + dirs[static_cast<std::size_t>(seen[m.shard.index])] +
                          " and " + dirs[i] + ")");
    }
    seen[m.shard.index] = static_cast<int>(i);
  }
  for (std::size_t k = 0; k < count; ++k) {
    if (seen[k] < 0) {
      throw CampaignError("merge: shard " + shardText(Shard{k, count}) + " is missing");
    }
  }
  std::vector<KpiRow> all;
  for (std::size_t k = 0; k < count; ++k) {
    const std::string& dir = dirs[static_cast<std::size_t>(seen[k])];
    const std::string path = dir + "/kpi.csv";
    const std::vector<KpiRow> rows = parseKpiCsv(readFile(path, kMaxKpiCsvBytes), path);
    const RunRange range = shardRange(manifests.front().config.runs, Shard{k, count});
    if (rows.size() != range.end - range.begin) {
      throw CampaignError(path + ": " + std::to_string(rows.size()) + " runs, shard " + shardText(Shard{k, count}) +
                          " has " + std::to_string(range.end - range.begin) + " (an interrupted shard?)");
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const KpiRow& r = rows[i];
      if (r.draw.run != range.begin + i || r.draw.seed != runSeed(manifests.front().config.seed, r.draw.run)) {
        throw CampaignError(path + ":" + std::to_string(i + 2) + ": run " + std::to_string(r.draw.run) +
                            " is not run " + std::to_string(range.begin + i) + " of this campaign");
      }
      all.push_back(r);
    }
  }
  CampaignManifest whole = manifests.front();
  whole.shard = Shard{};
  return {whole, all};
}

}  // namespace auvlos::sim
