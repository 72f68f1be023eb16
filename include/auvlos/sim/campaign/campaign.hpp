/// @file
/// Monte-Carlo campaigns: one scenario flown many times with seeded variation of the start
/// (position, heading) and of the current (speed, direction), spread over a thread pool,
/// with a per-run KPI table, an aggregate summary, and deterministic sharding.
///
/// Determinism: run i of a campaign with seed S draws its variation from its own generator,
/// seeded with `runSeed(S, i)`; nothing depends on the thread count, the order in which runs
/// finish, or the shard a run falls in. Rows are kept in run order, numbers are written with
/// 9 significant digits, and the summary is computed from the values as written, so a
/// campaign run on one machine and the merge of its shards give byte-identical files.
///
/// Seed derivation (documented in docs/campaigns.md):
///   runSeed(S, i) = splitMix64(S xor (i * 0x9E3779B97F4A7C15))
/// where splitMix64 is the finaliser of Steele, Lea & Flood's SplitMix64 generator
/// ("Fast splittable pseudorandom number generators", OOPSLA 2014). Each run's draws come
/// from a SplitMix64 stream started at its run seed (uniform doubles from the top 53 bits).
#pragma once

#include <array>
#include <csignal>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "auvlos/sim/campaign/tracks.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

/// Raised for bad campaign input (options, shard specs, shard outputs that do not merge);
/// `what()` is the complete, user-facing message.
class CampaignError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Per-run variation ranges. Each quantity is drawn uniformly; zero disables it.
struct CampaignVariation {
  double position_m{10.0};            ///< start north and east offsets in [-r, r] [m]
  double depth_m{0.0};                ///< start depth offset in [-r, r] (clipped at the surface) [m]
  double heading_rad{0.5235987755982988};  ///< start heading offset in [-r, r] [rad] (30 deg)
  double current_speed_min_mps{0.0};  ///< current speed drawn in [min, max] [m/s]
  double current_speed_max_mps{0.0};  ///< upper end of the current speed range [m/s]
  double current_direction_rad{3.141592653589793};  ///< direction offset from the scenario's mean in [-r, r] [rad]
};

/// Most runs in one campaign (docs/input-limits.md); also the most shards.
inline constexpr std::size_t kMaxCampaignRuns = 1000000;

/// What one campaign is: how many runs, the campaign seed, the variation.
struct CampaignConfig {
  std::size_t runs{100};           ///< number of runs, in [1, kMaxCampaignRuns]
  std::uint64_t seed{1};           ///< campaign seed
  CampaignVariation variation{};   ///< per-run variation ranges
};

/// A deterministic slice of a campaign: shard `index` of `count` runs the run indices
/// [index * runs / count, (index + 1) * runs / count).
struct Shard {
  std::size_t index{0};  ///< K, 0 <= K < N
  std::size_t count{1};  ///< N, >= 1
};

/// Parse "K/N" (digits only). @throws CampaignError unless 0 <= K < N <= kMaxCampaignRuns.
Shard parseShard(const std::string& spec);

/// First and one-past-last run index of a shard.
struct RunRange {
  std::size_t begin{0};
  std::size_t end{0};
};
RunRange shardRange(std::size_t runs, const Shard& shard) noexcept;

/// The SplitMix64 finaliser (a bijection on 64-bit words).
std::uint64_t splitMix64(std::uint64_t x) noexcept;
/// Seed of run `run_index` in a campaign seeded with `campaign_seed` (see the file comment).
std::uint64_t runSeed(std::uint64_t campaign_seed, std::size_t run_index) noexcept;

/// The variation drawn for one run.
struct RunDraw {
  std::size_t run{0};              ///< run index
  std::uint64_t seed{0};           ///< run seed
  double north_offset_m{0.0};      ///< start offset north [m]
  double east_offset_m{0.0};       ///< start offset east [m]
  double depth_offset_m{0.0};      ///< start offset down [m]
  double heading_offset_rad{0.0};  ///< start heading offset [rad]
  double current_speed_mps{0.0};   ///< mean current speed of the run [m/s]
  double current_direction_rad{0.0};  ///< mean current direction of the run, NED [rad]
  std::uint32_t sim_seed{1};       ///< sim.seed of the run (Gauss-Markov current variation)
};

/// Draw run `run_index` of a campaign. Pure: the same arguments give the same draw.
RunDraw drawRun(const CampaignConfig& config, const Scenario& base, std::size_t run_index);
/// The base scenario with a draw applied (outputs switched off).
Scenario applyDraw(const Scenario& base, const RunDraw& draw);

/// KPIs of one run: its draw and how it went.
struct KpiRow {
  RunDraw draw{};
  bool reached{false};                   ///< mission completed
  std::string status;                    ///< MissionStatus name
  int waypoints_reached{0};              ///< leg end points come within the acceptance radius of
  int waypoints_passed{0};               ///< leg end points switched past outside it
  double worst_miss_m{0.0};              ///< largest closest approach to a waypoint left behind [m] (NaN: none)
  double time_s{0.0};                    ///< simulated time at the end [s]
  double cross_track_rms_m{0.0};         ///< RMS of y_e after capture [m] (NaN: never captured)
  double cross_track_max_m{0.0};         ///< max |y_e| after capture [m] (NaN: never captured)
  double final_position_error_m{0.0};    ///< distance from the end point at the end [m]
  double rudder_saturated_s{0.0};        ///< time the rudder command was at its limit [s]
  double stern_plane_saturated_s{0.0};   ///< time the stern-plane command was at its limit [s]
  double propeller_saturated_s{0.0};     ///< time the speed loop's propeller command was at the rpm limit [s]
};

/// Worker threads when none are asked for: the CPUs of this process's affinity mask (what a
/// batch system such as Slurm, or `taskset`, allots), at most SLURM_CPUS_PER_TASK where
/// that is set to a positive number; at least 1.
unsigned defaultThreads() noexcept;

/// How runCampaign runs.
struct CampaignRunOptions {
  unsigned threads{0};   ///< worker threads; 0 = defaultThreads()
  Shard shard{};         ///< which slice of the campaign to run
  /// Rows of this shard already flown (a resumed shard): their runs are not flown again and
  /// the rows are returned in their places, as if flown now.
  std::vector<KpiRow> done;
  /// Called with each row as its run finishes (in finish order, one call at a time), so a
  /// caller can keep it at once: a shard stopped or killed later keeps its finished runs.
  std::function<void(const KpiRow&)> on_row;
  /// Called with the track (tracks.hpp) of each run with an index below kMaxTrackedRuns as it
  /// finishes, just before on_row, one call at a time; unset, no track is kept.
  std::function<void(std::size_t run, const std::vector<TrackSample>&)> on_track;
  /// Called after each finished run with (runs done, runs in this shard); from worker
  /// threads, one call at a time.
  std::function<void(std::size_t, std::size_t)> progress;
  const volatile std::sig_atomic_t* stop{nullptr};  ///< non-zero: no further runs start
};

/// Fly the shard's runs of a campaign, in parallel. Rows in run order; numbers already
/// rounded to the digits the KPI CSV keeps. When stopped early, only the runs that finished
/// before the first unfinished one are returned.
/// @throws CampaignError for a bad config; what runScenario throws for a run it refuses
std::vector<KpiRow> runCampaign(const Scenario& base, const CampaignConfig& config,
                                const CampaignRunOptions& options = {});

/// Header line of the KPI CSV (without the newline).
const std::string& kpiCsvHeader();

/// One line of the KPI CSV (with its newline).
std::string toKpiCsvLine(const KpiRow& row);
/// The KPI CSV: header and one line per row.
std::string toKpiCsv(const std::vector<KpiRow>& rows);
/// Parse a KPI CSV written by toKpiCsv. @throws CampaignError naming origin and line.
std::vector<KpiRow> parseKpiCsv(const std::string& text, const std::string& origin);

/// Statistics of one KPI over the runs where it is finite.
struct MetricStats {
  std::size_t count{0};  ///< runs with a finite value
  double mean{0.0};
  double min{0.0};
  double p50{0.0};
  double p90{0.0};
  double p95{0.0};
  double p99{0.0};
  double max{0.0};
};

/// Percentile p in [0, 1] of sorted values by linear interpolation between closest ranks:
/// h = (n - 1) p, x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]) (Hyndman & Fan
/// 1996, definition 7). NaN for no values.
double percentile(const std::vector<double>& sorted, double p) noexcept;
/// Statistics of the finite values (count 0 and NaNs when there are none).
MetricStats metricStats(std::vector<double> values);

struct CampaignSummary {
  std::size_t runs{0};                           ///< rows summarised
  std::size_t reached{0};                        ///< runs that completed
  double success_rate{0.0};                      ///< reached / runs
  std::map<std::string, std::size_t> statuses;   ///< runs per status name
  MetricStats time_s{};                          ///< mission time of the completed runs [s]
  MetricStats cross_track_rms_m{};               ///< over the captured runs [m]
  MetricStats cross_track_max_m{};               ///< over the captured runs [m]
  MetricStats final_position_error_m{};          ///< over all runs [m]
  std::size_t waypoints_passed{0};               ///< waypoints passed outside the acceptance radius, all runs
  MetricStats worst_miss_m{};                    ///< each run's worst miss distance [m]
  MetricStats rudder_saturated_s{};              ///< each run's rudder saturation time [s]
  MetricStats stern_plane_saturated_s{};         ///< each run's stern-plane saturation time [s]
  MetricStats propeller_saturated_s{};           ///< each run's propeller (speed loop) saturation time [s]
};

/// One statistic of the campaign summary: its name (as in kpi.csv and summary.json), the KPI
/// row's figure it summarises, and where the summary keeps it. summarise(), the summary's
/// JSON and the Python module all walk this one list, in this order.
struct SummaryMetric {
  const char* name;
  double KpiRow::*row;
  MetricStats CampaignSummary::*stats;
  bool completed_runs_only;  ///< over the runs that reached only (the mission time)
};
inline constexpr std::array<SummaryMetric, 8> kSummaryMetrics{{
    {"time_s", &KpiRow::time_s, &CampaignSummary::time_s, true},
    {"cross_track_rms_m", &KpiRow::cross_track_rms_m, &CampaignSummary::cross_track_rms_m, false},
    {"cross_track_max_m", &KpiRow::cross_track_max_m, &CampaignSummary::cross_track_max_m, false},
    {"final_position_error_m", &KpiRow::final_position_error_m, &CampaignSummary::final_position_error_m, false},
    {"worst_miss_m", &KpiRow::worst_miss_m, &CampaignSummary::worst_miss_m, false},
    {"rudder_saturated_s", &KpiRow::rudder_saturated_s, &CampaignSummary::rudder_saturated_s, false},
    {"stern_plane_saturated_s", &KpiRow::stern_plane_saturated_s, &CampaignSummary::stern_plane_saturated_s, false},
    {"propeller_saturated_s", &KpiRow::propeller_saturated_s, &CampaignSummary::propeller_saturated_s, false},
}};

CampaignSummary summarise(const std::vector<KpiRow>& rows);
/// The summary as JSON (fixed key order, 9 significant digits, null for no value).
std::string toJson(const CampaignSummary& s, const std::string& scenario_name, const CampaignConfig& config);

/// What a campaign output folder says about itself (campaign.json).
struct CampaignManifest {
  std::string scenario;            ///< scenario name
  std::string scenario_hash;       ///< scenarioHash() of the resolved scenario (loader.hpp)
  std::string auvlos_version;      ///< toolVersion() of the tool that flew it
  CampaignConfig config{};         ///< runs, seed, variation
  std::vector<std::string> overrides;  ///< --set overrides applied to the scenario
  Shard shard{};                   ///< slice held by this folder (0/1 for a whole campaign)
};

/// The manifest of a campaign of `scenario` (as loaded, after the overrides): its name, the
/// hash of its resolved form and this tool's version, and the rest as given.
CampaignManifest manifestOf(const Scenario& scenario, const CampaignConfig& config,
                            const std::vector<std::string>& overrides, const Shard& shard);
std::string toJson(const CampaignManifest& m);
/// @throws CampaignError naming the file when it is missing or malformed
CampaignManifest readManifest(const std::string& path);

/// Write DIR/campaign.json and DIR/kpi.csv, and DIR/summary.json when `summary` is set
/// (each file atomically). Creates DIR.
void writeCampaign(const std::string& dir, const CampaignManifest& manifest, const std::vector<KpiRow>& rows,
                   bool summary);

/// The rows of a shard that a stopped or killed run of it kept (the KPI CSV lines written as
/// each run finished, any order; a last line cut short by the kill is dropped), checked
/// against the campaign: every row a run of `shard` with its seed, each run once.
/// @throws CampaignError naming origin and line
std::vector<KpiRow> parseKeptRows(const std::string& text, const std::string& origin, const CampaignConfig& config,
                                  const Shard& shard);

/// Read shard folders and combine them into the whole campaign: every shard 0..N-1 exactly
/// once, the same resolved scenario (hash), tool version, config and overrides, every run
/// index present once.
/// @return the whole campaign's manifest (shard 0/1) and rows in run order
/// @throws CampaignError saying what does not fit
std::pair<CampaignManifest, std::vector<KpiRow>> mergeShards(const std::vector<std::string>& dirs);

}  // namespace auvlos::sim
