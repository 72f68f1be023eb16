/// @file
/// A campaign's outputs: the summary over its KPI rows (summary.json), the manifest
/// (campaign.json), writing a campaign folder, resuming a shard and merging shards.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "../log/json_out.hpp"
#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/input_file.hpp"
#include "auvlos/sim/log/safe_name.hpp"
#include "auvlos/sim/log/version.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "campaign_parts.hpp"

namespace auvlos::sim {

namespace {

using campaign_detail::kNaN;
using campaign_detail::requireValid;
using campaign_detail::shardText;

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

}  // namespace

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
