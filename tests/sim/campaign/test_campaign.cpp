// Monte-Carlo campaigns: seed derivation, shard slices, percentiles and the summary on
// hand-computed tables, and determinism across thread counts and shard-and-merge.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "auvlos/sim/campaign/campaign.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace sim = auvlos::sim;
using Catch::Matchers::WithinAbs;

namespace {

/// three_wp cut to 40 s: short runs whose KPIs still depend on the drawn start and current.
sim::Scenario shortThreeWp() {
  const char* dir = std::getenv("AUVLOS_SOURCE_DIR");
  REQUIRE(dir != nullptr);
  return sim::loadScenario(std::string(dir) + "/scenarios/three_wp.yaml", {"sim.t_max_s=40"});
}

sim::CampaignConfig smallCampaign() {
  sim::CampaignConfig c;
  c.runs = 12;
  c.seed = 2024;
  c.variation.position_m = 20.0;
  c.variation.heading_rad = 0.6;
  c.variation.current_speed_min_mps = 0.0;
  c.variation.current_speed_max_mps = 0.4;
  return c;
}

std::string readAll(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path freshDir(const std::string& stem) {
  const auto dir = std::filesystem::temp_directory_path() / ("auvlos_campaign_" + stem + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

sim::KpiRow row(bool reached, const char* status, double time_s, double rms_m, double final_m) {
  sim::KpiRow r;
  r.reached = reached;
  r.status = status;
  r.time_s = time_s;
  r.cross_track_rms_m = rms_m;
  r.cross_track_max_m = 2.0 * rms_m;
  r.final_position_error_m = final_m;
  return r;
}

}  // namespace

TEST_CASE("run seeds follow the SplitMix64 reference sequence", "[campaign]") {
  // SplitMix64 seeded with 0 starts 0xE220A8397B1DCDAF, 0x6E789E6AA1B965F4 (Steele et al. 2014,
  // the reference implementation's first outputs). With campaign seed 0, run i's seed is the
  // finaliser of i * golden, i.e. the i-th output of that stream.
  CHECK(sim::runSeed(0, 1) == 0xE220A8397B1DCDAFULL);
  CHECK(sim::runSeed(0, 2) == 0x6E789E6AA1B965F4ULL);
  CHECK(sim::runSeed(0, 0) == 0);
  CHECK(sim::runSeed(1, 1) != sim::runSeed(0, 1));
}

TEST_CASE("a run draw depends only on the campaign seed and the run index", "[campaign]") {
  const sim::Scenario base;
  const sim::CampaignConfig c = smallCampaign();
  std::vector<sim::RunDraw> forward;
  for (std::size_t i = 0; i < 50; ++i) {
    forward.push_back(sim::drawRun(c, base, i));
  }
  std::set<std::uint64_t> seeds;
  for (std::size_t i = 50; i-- > 0;) {  // in reverse order: the same draws
    const sim::RunDraw d = sim::drawRun(c, base, i);
    CHECK(d.seed == forward[i].seed);
    CHECK(d.north_offset_m == forward[i].north_offset_m);
    CHECK(d.heading_offset_rad == forward[i].heading_offset_rad);
    CHECK(d.current_speed_mps == forward[i].current_speed_mps);
    CHECK(d.sim_seed == forward[i].sim_seed);
    seeds.insert(d.seed);
    CHECK(std::fabs(d.north_offset_m) <= 20.0);
    CHECK(std::fabs(d.east_offset_m) <= 20.0);
    CHECK(d.depth_offset_m == 0.0);
    CHECK(std::fabs(d.heading_offset_rad) <= 0.6);
    CHECK(d.current_speed_mps >= 0.0);
    CHECK(d.current_speed_mps <= 0.4);
  }
  CHECK(seeds.size() == 50);
  sim::CampaignConfig other = c;
  other.seed = c.seed + 1;
  CHECK(sim::drawRun(other, base, 3).north_offset_m != forward[3].north_offset_m);
}

TEST_CASE("a draw moves the start and sets the current of its run", "[campaign]") {
  sim::Scenario base;
  base.initial.pos_ned_m = auvlos::Vec3<double>(1, 2, 0.5);
  sim::RunDraw d;
  d.north_offset_m = 3.0;
  d.east_offset_m = -4.0;
  d.depth_offset_m = -2.0;  // would be above the surface: clipped to 0
  d.heading_offset_rad = 0.25;
  d.current_speed_mps = 0.3;
  d.current_direction_rad = 1.5;
  d.sim_seed = 99;
  const sim::Scenario s = sim::applyDraw(base, d);
  CHECK_THAT(s.initial.pos_ned_m.x(), WithinAbs(4.0, 1e-12));
  CHECK_THAT(s.initial.pos_ned_m.y(), WithinAbs(-2.0, 1e-12));
  CHECK(s.initial.pos_ned_m.z() == 0.0);
  CHECK_THAT(s.initial.heading_rad, WithinAbs(0.25, 1e-12));
  CHECK(s.current.mean_speed_mps == 0.3);
  CHECK(s.current.mean_direction_rad == 1.5);
  CHECK(s.sim.seed == 99U);
  CHECK_FALSE(s.outputs.csv);
}

TEST_CASE("shard specs outside 0 <= K < N are refused", "[campaign]") {
  CHECK_THROWS_AS(sim::parseShard("3/2"), sim::CampaignError);
  CHECK_THROWS_AS(sim::parseShard("2/2"), sim::CampaignError);
  CHECK_THROWS_AS(sim::parseShard("0/0"), sim::CampaignError);
  CHECK_THROWS_AS(sim::parseShard("1"), sim::CampaignError);
  CHECK_THROWS_AS(sim::parseShard("-1/3"), sim::CampaignError);
  const sim::Shard s = sim::parseShard("1/3");
  CHECK(s.index == 1);
  CHECK(s.count == 3);
}

TEST_CASE("the shards of a campaign cover every run exactly once", "[campaign]") {
  for (const std::size_t runs : {1U, 7U, 10U, 1000U}) {
    for (const std::size_t n : {1U, 2U, 3U, 7U}) {
      std::size_t expected_begin = 0;
      for (std::size_t k = 0; k < n; ++k) {
        const sim::RunRange r = sim::shardRange(runs, sim::Shard{k, n});
        CHECK(r.begin == expected_begin);
        CHECK(r.end >= r.begin);
        CHECK(r.end - r.begin <= runs / n + 1);
        expected_begin = r.end;
      }
      CHECK(expected_begin == runs);
    }
  }
  // 10 runs in 3 shards: floor(10 k / 3) = 0, 3, 6, 10.
  CHECK(sim::shardRange(10, sim::Shard{1, 3}).begin == 3);
  CHECK(sim::shardRange(10, sim::Shard{2, 3}).begin == 6);
}

TEST_CASE("percentiles interpolate between closest ranks", "[campaign]") {
  // 1..10: h = 9 p, so p50 = 5.5, p90 = 9.1, p95 = 9.55, p99 = 9.91 (numpy's default method).
  const std::vector<double> v{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  CHECK_THAT(sim::percentile(v, 0.50), WithinAbs(5.5, 1e-12));
  CHECK_THAT(sim::percentile(v, 0.90), WithinAbs(9.1, 1e-12));
  CHECK_THAT(sim::percentile(v, 0.95), WithinAbs(9.55, 1e-12));
  CHECK_THAT(sim::percentile(v, 0.99), WithinAbs(9.91, 1e-12));
  CHECK(sim::percentile(v, 0.0) == 1.0);
  CHECK(sim::percentile(v, 1.0) == 10.0);
  CHECK(sim::percentile({4.0}, 0.9) == 4.0);
  CHECK(std::isnan(sim::percentile({}, 0.5)));
}

TEST_CASE("the summary of a small KPI table matches hand-computed figures", "[campaign]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<sim::KpiRow> rows{
      row(true, "completed", 100.0, 1.0, 0.5), row(true, "completed", 120.0, 2.0, 0.7),
      row(false, "time_limit", 900.0, nan, 40.0), row(true, "completed", 110.0, 4.0, 0.6),
      row(false, "divergence", 50.0, 3.0, 80.0)};
  const sim::CampaignSummary s = sim::summarise(rows);
  CHECK(s.runs == 5);
  CHECK(s.reached == 3);
  CHECK_THAT(s.success_rate, WithinAbs(0.6, 1e-12));
  CHECK(s.statuses.at("completed") == 3);
  CHECK(s.statuses.at("time_limit") == 1);
  CHECK(s.statuses.at("divergence") == 1);
  // time over the completed runs only: {100, 110, 120}
  CHECK(s.time_s.count == 3);
  CHECK_THAT(s.time_s.mean, WithinAbs(110.0, 1e-9));
  CHECK_THAT(s.time_s.p50, WithinAbs(110.0, 1e-9));
  CHECK_THAT(s.time_s.p90, WithinAbs(118.0, 1e-9));  // h = 1.8: 110 + 0.8 * 10
  // cross-track RMS over the captured runs: {1, 2, 3, 4}, h = 3 p
  CHECK(s.cross_track_rms_m.count == 4);
  CHECK_THAT(s.cross_track_rms_m.p50, WithinAbs(2.5, 1e-12));
  CHECK_THAT(s.cross_track_rms_m.p95, WithinAbs(3.85, 1e-12));
  CHECK_THAT(s.cross_track_max_m.max, WithinAbs(8.0, 1e-12));
  // final error over all runs: {0.5, 0.6, 0.7, 40, 80}
  CHECK(s.final_position_error_m.count == 5);
  CHECK_THAT(s.final_position_error_m.p50, WithinAbs(0.7, 1e-12));
  CHECK_THAT(s.final_position_error_m.mean, WithinAbs(121.8 / 5.0, 1e-12));
  // The saturation times are over all runs, completed or not.
  CHECK(s.rudder_saturated_s.count == 5);
  CHECK(s.propeller_saturated_s.count == 5);
  // summary.json holds every statistic of the list under its name, with its count.
  const std::string json = sim::toJson(s, "small", sim::CampaignConfig{});
  for (const sim::SummaryMetric& m : sim::kSummaryMetrics) {
    INFO(m.name);
    CHECK(json.find(std::string("\"") + m.name + "\": {\n    \"count\": " + std::to_string((s.*m.stats).count)) !=
          std::string::npos);
  }
}

TEST_CASE("the KPI CSV reads back to the same table", "[campaign]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<sim::KpiRow> rows{row(true, "completed", 477.44, 2.6440638, 0.0186394948),
                                row(false, "time_limit", 900.0, nan, 123.456789)};
  rows[1].draw.run = 1;
  rows[1].draw.seed = 18446744073709551615ULL;
  rows[1].draw.heading_offset_rad = -0.123456789;
  const std::string csv = sim::toKpiCsv(rows);
  const std::vector<sim::KpiRow> back = sim::parseKpiCsv(csv, "table");
  REQUIRE(back.size() == 2);
  CHECK(back[1].draw.seed == 18446744073709551615ULL);
  CHECK(std::isnan(back[1].cross_track_rms_m));
  CHECK(back[1].status == "time_limit");
  CHECK(sim::toKpiCsv(back) == csv);
  CHECK_THROWS_AS(sim::parseKpiCsv("run,seed\n1,2\n", "bad.csv"), sim::CampaignError);
  CHECK_THROWS_AS(sim::parseKpiCsv(sim::kpiCsvHeader() + "\n1,2,3\n", "short.csv"), sim::CampaignError);
}

TEST_CASE("a campaign gives the same KPI table for one and two threads and for merged shards", "[campaign]") {
  const sim::Scenario base = shortThreeWp();
  const sim::CampaignConfig config = smallCampaign();
  sim::CampaignRunOptions one;
  one.threads = 1;
  sim::CampaignRunOptions two;
  two.threads = 2;
  std::size_t progress_calls = 0;
  two.progress = [&](std::size_t done, std::size_t total) {
    ++progress_calls;
    CHECK(done <= total);
  };
  const std::vector<sim::KpiRow> single = sim::runCampaign(base, config, one);
  REQUIRE(single.size() == config.runs);
  CHECK(sim::toKpiCsv(sim::runCampaign(base, config, two)) == sim::toKpiCsv(single));
  CHECK(progress_calls == config.runs);

  // The variation reaches the runs: they end at different distances from the goal.
  std::set<double> final_errors;
  for (const sim::KpiRow& r : single) {
    CHECK(r.draw.run == static_cast<std::size_t>(&r - single.data()));
    final_errors.insert(r.final_position_error_m);
  }
  CHECK(final_errors.size() == config.runs);

  // Whole campaign on disk, then the same campaign as three shards merged.
  const auto whole_dir = freshDir("whole");
  const sim::CampaignManifest manifest = sim::manifestOf(base, config, {"sim.t_max_s=40"}, sim::Shard{});
  sim::writeCampaign(whole_dir.string(), manifest, single, true);

  std::vector<std::string> shard_dirs;
  for (std::size_t k = 0; k < 3; ++k) {
    sim::CampaignRunOptions o;
    o.threads = 2;
    o.shard = sim::Shard{k, 3};
    sim::CampaignManifest m = manifest;
    m.shard = o.shard;
    const auto dir = freshDir("shard" + std::to_string(k));
    sim::writeCampaign(dir.string(), m, sim::runCampaign(base, config, o), false);
    shard_dirs.push_back(dir.string());
  }
  std::swap(shard_dirs[0], shard_dirs[2]);  // the order of the folders does not matter
  const auto merged = sim::mergeShards(shard_dirs);
  const auto merged_dir = freshDir("merged");
  sim::writeCampaign(merged_dir.string(), merged.first, merged.second, true);
  CHECK(readAll(merged_dir / "kpi.csv") == readAll(whole_dir / "kpi.csv"));
  CHECK(readAll(merged_dir / "summary.json") == readAll(whole_dir / "summary.json"));
  CHECK(readAll(merged_dir / "campaign.json") == readAll(whole_dir / "campaign.json"));

  // Incomplete or mixed shard sets are refused.
  CHECK_THROWS_AS(sim::mergeShards({shard_dirs[0], shard_dirs[1]}), sim::CampaignError);
  CHECK_THROWS_AS(sim::mergeShards({shard_dirs[0], shard_dirs[0], shard_dirs[1]}), sim::CampaignError);
  CHECK_THROWS_AS(sim::mergeShards({shard_dirs[0], shard_dirs[1], shard_dirs[2], whole_dir.string()}),
                  sim::CampaignError);
  // A shard flown from another resolved scenario of the same name is refused, naming it.
  sim::Scenario edited = base;
  edited.mission.guidance.lookahead_h_m += 1.0;
  sim::CampaignManifest other = sim::manifestOf(edited, config, {"sim.t_max_s=40"}, sim::Shard{1, 3});
  CHECK(other.scenario == manifest.scenario);
  CHECK(other.scenario_hash != manifest.scenario_hash);
  const auto edited_dir = freshDir("edited");
  sim::writeCampaign(edited_dir.string(), other, sim::runCampaign(edited, config, [] {
                       sim::CampaignRunOptions o;
                       o.shard = sim::Shard{1, 3};
                       return o;
                     }()),
                     false);
  CHECK_THROWS_WITH(sim::mergeShards({shard_dirs[0], edited_dir.string(), shard_dirs[2]}),
                    Catch::Matchers::Contains("was flown from another scenario"));
  std::filesystem::remove_all(edited_dir);
  for (const auto& d : {whole_dir.string(), merged_dir.string(), shard_dirs[0], shard_dirs[1], shard_dirs[2]}) {
    std::filesystem::remove_all(d);
  }
}

TEST_CASE("a resumed shard flies only the runs it lacks and gives the same table", "[campaign]") {
  const sim::Scenario base = shortThreeWp();
  const sim::CampaignConfig config = smallCampaign();
  const std::vector<sim::KpiRow> all = sim::runCampaign(base, config);
  sim::CampaignRunOptions resumed;
  for (std::size_t i = 0; i < all.size(); i += 2) {
    resumed.done.push_back(all[i]);  // every other run kept, out of order
  }
  std::swap(resumed.done.front(), resumed.done.back());
  std::vector<std::size_t> flown;
  resumed.on_row = [&](const sim::KpiRow& r) { flown.push_back(r.draw.run); };
  CHECK(sim::toKpiCsv(sim::runCampaign(base, config, resumed)) == sim::toKpiCsv(all));
  std::sort(flown.begin(), flown.end());
  std::vector<std::size_t> odd;
  for (std::size_t i = 1; i < all.size(); i += 2) {
    odd.push_back(i);
  }
  CHECK(flown == odd);
  // Kept rows read back from the lines written as runs finished, a cut last line dropped.
  std::string text = sim::kpiCsvHeader() + "\n";
  for (const auto& r : resumed.done) {
    text += sim::toKpiCsvLine(r);
  }
  CHECK(sim::parseKeptRows(text + "3,99", "kept", config, sim::Shard{}).size() == resumed.done.size());
  CHECK_THROWS_AS(sim::parseKeptRows(text + sim::toKpiCsvLine(all[0]), "kept", config, sim::Shard{}),
                  sim::CampaignError);  // a run twice
}

TEST_CASE("a campaign without runs is refused", "[campaign]") {
  sim::CampaignConfig c = smallCampaign();
  c.runs = 0;
  CHECK_THROWS_AS(sim::runCampaign(sim::Scenario{}, c), sim::CampaignError);
  c.runs = 3;
  c.variation.current_speed_min_mps = 0.5;
  c.variation.current_speed_max_mps = 0.1;
  CHECK_THROWS_AS(sim::runCampaign(sim::Scenario{}, c), sim::CampaignError);
}

TEST_CASE("campaign JSON files are valid JSON and read back whatever the strings hold", "[campaign]") {
  sim::CampaignManifest m;
  m.scenario = "q\"uote \\ \xc3\xa9";
  m.overrides = {"description=\xff\xfe", "name=a\"b"};
  m.config.runs = 3;
  const std::string text = sim::toJson(m);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(text));
  CHECK(j.at("scenario") == m.scenario);
  CHECK(j.at("overrides").at(1) == "name=a\"b");
  sim::CampaignSummary s = sim::summarise({});
  s.statuses["we\"ird\n"] = 1;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(sim::toJson(s, m.scenario, m.config)));
  CHECK(j.at("statuses").at("we\"ird\n") == 1);
  CHECK(j.at("time_s").at("p50").is_null());
  // Bounds: shard counts and run counts beyond the campaign limit are refused.
  CHECK_THROWS_AS(sim::parseShard("0/2000000"), sim::CampaignError);
  sim::CampaignConfig huge;
  huge.runs = sim::kMaxCampaignRuns + 1;
  CHECK_THROWS_AS(sim::runCampaign(sim::Scenario{}, huge), sim::CampaignError);
}
