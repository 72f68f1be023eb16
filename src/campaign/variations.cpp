/// @file
/// A campaign's variations: the seeded draw of each run (SplitMix64 streams), their ranges,
/// and the runs of each shard.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "campaign_parts.hpp"

namespace auvlos::sim {

namespace {

constexpr std::uint64_t kGolden = 0x9E3779B97F4A7C15ULL;  // 2^64 / golden ratio, SplitMix64's increment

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

}  // namespace

namespace campaign_detail {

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

std::string shardText(const Shard& s) { return std::to_string(s.index) + "/" + std::to_string(s.count); }

}  // namespace campaign_detail

using campaign_detail::shardText;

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

}  // namespace auvlos::sim
