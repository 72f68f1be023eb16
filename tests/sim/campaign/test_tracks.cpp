/// The tracks a campaign keeps (auvlos/sim/campaign/tracks.hpp, tracks.csv).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "auvlos/sim/campaign/campaign.hpp"
#include "auvlos/sim/campaign/tracks.hpp"
#include "auvlos/sim/scenario/loader.hpp"

namespace sim = auvlos::sim;
using Catch::Matchers::WithinAbs;

namespace {

sim::Scenario threeWpFor(double t_max_s) {
  const char* dir = std::getenv("AUVLOS_SOURCE_DIR");
  REQUIRE(dir != nullptr);
  return sim::loadScenario(std::string(dir) + "/scenarios/three_wp.yaml",
                           {"sim.t_max_s=" + std::to_string(t_max_s)});
}

/// Fly a campaign and collect its tracks by run.
std::map<std::size_t, std::vector<sim::TrackSample>> tracksOf(const sim::Scenario& base, const sim::CampaignConfig& c,
                                                             sim::CampaignRunOptions o, std::vector<sim::KpiRow>* rows) {
  std::map<std::size_t, std::vector<sim::TrackSample>> tracks;
  o.on_track = [&](std::size_t run, const std::vector<sim::TrackSample>& t) { tracks[run] = t; };
  std::vector<sim::KpiRow> r = sim::runCampaign(base, c, o);
  if (rows != nullptr) {
    *rows = r;
  }
  return tracks;
}

}  // namespace

TEST_CASE("a track's sample interval is 5 s, or the time limit over 200 samples", "[campaign][tracks]") {
  sim::Scenario s;
  s.sim.t_max_s = 900.0;
  CHECK(sim::trackInterval(s) == 5.0);
  s.sim.t_max_s = 4000.0;  // 4000 s / 200 samples
  CHECK(sim::trackInterval(s) == 20.0);
}

TEST_CASE("a campaign keeps each run's track every 5 s from its start to its end", "[campaign][tracks]") {
  const sim::Scenario base = threeWpFor(40.0);
  sim::CampaignConfig c;
  c.runs = 3;
  c.seed = 7;
  sim::CampaignRunOptions o;
  o.threads = 2;
  std::vector<sim::KpiRow> rows;
  const auto tracks = tracksOf(base, c, o, &rows);
  REQUIRE(tracks.size() == 3);
  for (const sim::KpiRow& r : rows) {
    const std::vector<sim::TrackSample>& t = tracks.at(r.draw.run);
    // 40 s flown (the time limit): t = 0, 5, ..., 40, the last being the run's end.
    REQUIRE(t.size() == 9);
    for (std::size_t k = 0; k < t.size(); ++k) {
      CHECK_THAT(t[k].t_s, WithinAbs(5.0 * static_cast<double>(k), 1e-6));
    }
    CHECK_THAT(t.back().t_s, WithinAbs(r.time_s, 1e-6));
    // The first sample is the start: the scenario's plus the run's drawn offsets.
    CHECK_THAT(t[0].x_m, WithinAbs(base.initial.pos_ned_m.x() + r.draw.north_offset_m, 1e-6));
    CHECK_THAT(t[0].y_m, WithinAbs(base.initial.pos_ned_m.y() + r.draw.east_offset_m, 1e-6));
    // At 1.3 m/s a sample is at most 5 s * 1.3 m/s (and a margin for the current) from the last.
    for (std::size_t k = 1; k < t.size(); ++k) {
      CHECK(std::hypot(t[k].x_m - t[k - 1].x_m, t[k].y_m - t[k - 1].y_m) < 5.0 * 1.6);
    }
  }
  // The same tracks, to the byte, on one thread.
  o.threads = 1;
  const auto again = tracksOf(base, c, o, nullptr);
  for (const auto& run : tracks) {
    CHECK(sim::toTrackCsvLines(run.first, again.at(run.first)) == sim::toTrackCsvLines(run.first, run.second));
  }
}

TEST_CASE("runs from index 2000 on keep no track", "[campaign][tracks]") {
  const sim::Scenario base = threeWpFor(5.0);
  sim::CampaignConfig c;
  c.runs = 2002;
  sim::CampaignRunOptions o;
  o.shard = sim::Shard{999, 1001};  // runs 1998 and 1999
  CHECK(tracksOf(base, c, o, nullptr).size() == 2);
  o.shard = sim::Shard{1000, 1001};  // runs 2000 and 2001
  CHECK(tracksOf(base, c, o, nullptr).empty());
}

TEST_CASE("track lines are written to the centimetre and grouped back by run", "[campaign][tracks]") {
  const std::vector<sim::TrackSample> t{{0.0, 1.004, -2.0, 5.0, -0.001}, {5.0, 7.25, 3.125, 5.5, 1.0}};
  const std::string lines = sim::toTrackCsvLines(4, t);
  CHECK(lines == "4,0.00,1.00,-2.00,5.00,0.00\n4,5.00,7.25,3.13,5.50,1.00\n");
  const std::string file = sim::trackCsvHeader() + "\n" + sim::toTrackCsvLines(1, t) + lines + "9,0.00,1.0";
  const auto grouped = sim::groupTrackLines(file, "tracks.csv", {1, 4, 9});
  REQUIRE(grouped.size() == 2);  // run 9's only line was cut short
  CHECK(grouped.at(4) == lines);
  CHECK(sim::groupTrackLines(file, "tracks.csv", {4}).size() == 1);
  CHECK_THROWS_WITH(sim::groupTrackLines("run,t_s,x_m,y_m,z_m,y_e_m\n4,0,0\n", "t.csv", {4}),
                    Catch::Matchers::Contains("t.csv:2: not a line of tracks"));
  CHECK_THROWS_AS(sim::groupTrackLines("x4,0,0,0,0,0\n", "t.csv", {4}), sim::CampaignError);
}
