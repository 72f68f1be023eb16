/// @file
/// The tracks a campaign keeps (tracks.csv, docs/campaigns.md): each run's position decimated
/// in time, so that a campaign's page (apps/view/) can draw every run without its log.
///
/// Decimation: one sample every trackInterval() of simulated time -- 5 s, longer for a
/// scenario whose time limit exceeds 200 of them, so that no run has more than 201 samples --
/// and the run's last logged sample. Tracks are kept for the runs with an index below
/// kMaxTrackedRuns, so the file stays small (about 3 kB a run for three_wp) however many runs a
/// campaign has.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "auvlos/sim/scenario/run.hpp"
#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim {

/// One sample of a kept track.
struct TrackSample {
  double t_s{0.0};    ///< simulated time [s]
  double x_m{0.0};    ///< north [m]
  double y_m{0.0};    ///< east [m]
  double z_m{0.0};    ///< depth [m]
  double y_e_m{0.0};  ///< cross-track error of the active leg [m]
};

inline constexpr double kTrackInterval_s = 5.0;       ///< shortest time between kept samples [s]
inline constexpr std::size_t kMaxTrackSamples = 200;  ///< samples a run's time limit is divided into at most
inline constexpr std::size_t kMaxTrackedRuns = 2000;  ///< runs 0 .. kMaxTrackedRuns - 1 keep their tracks

/// max(kTrackInterval_s, sim.t_max_s / kMaxTrackSamples) [s].
double trackInterval(const Scenario& s) noexcept;

/// Keeps a run's track from its log samples (an Observer of runScenario).
class TrackRecorder : public Observer {
 public:
  explicit TrackRecorder(double interval_s) : interval_s_(interval_s) {}
  void onSample(const TickSample& s) override;
  void onFinish(const RunResult& result) override;
  /// The samples kept: every interval and the last one logged.
  const std::vector<TrackSample>& samples() const { return samples_; }

 private:
  double interval_s_;
  double next_s_{0.0};
  bool have_last_{false};
  TrackSample last_{};
  std::vector<TrackSample> samples_;
};

/// Header line of tracks.csv (without the newline): run,t_s,x_m,y_m,z_m,y_e_m.
const std::string& trackCsvHeader();
/// The lines of one run's track (each with its newline); positions to the centimetre.
std::string toTrackCsvLines(std::size_t run, const std::vector<TrackSample>& track);

/// The lines of a tracks file (kept or written, without its header) grouped by run, each run's
/// lines in their order, keeping only runs in `runs`. A last line without its newline (cut by
/// a kill) is dropped. @throws CampaignError naming origin and line for a line of another form
std::map<std::size_t, std::string> groupTrackLines(const std::string& text, const std::string& origin,
                                                   const std::vector<std::size_t>& runs);

}  // namespace auvlos::sim
