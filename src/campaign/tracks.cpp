/// @file
/// The tracks a campaign keeps: decimation of a run's samples and the tracks.csv lines.
#include "auvlos/sim/campaign/tracks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "auvlos/sim/campaign/campaign.hpp"

namespace auvlos::sim {

double trackInterval(const Scenario& s) noexcept {
  return std::max(kTrackInterval_s, s.sim.t_max_s / static_cast<double>(kMaxTrackSamples));
}

void TrackRecorder::onSample(const TickSample& s) {
  last_ = TrackSample{s.t_s, s.eta[0], s.eta[1], s.eta[2], s.track_error_m[1]};
  have_last_ = true;
  if (s.t_s + 1e-9 >= next_s_) {
    samples_.push_back(last_);
    // The next sample is due a whole interval on from this one's slot (not from its time:
    // the log's rate need not divide the interval).
    while (next_s_ <= s.t_s + 1e-9) {
      next_s_ += interval_s_;
    }
  }
}

void TrackRecorder::onFinish(const RunResult& /*result*/) {
  if (have_last_ && (samples_.empty() || samples_.back().t_s != last_.t_s)) {
    samples_.push_back(last_);
  }
}

const std::string& trackCsvHeader() {
  static const std::string header = "run,t_s,x_m,y_m,z_m,y_e_m";
  return header;
}

namespace {

/// v to the centimetre, a value that rounds to zero written 0.00 (not -0.00).
void appendCentimetres(std::string& out, double v) {
  char buf[48];
  const double r = std::round(v * 100.0) / 100.0;
  const int n = std::snprintf(buf, sizeof buf, "%.2f", r == 0.0 ? 0.0 : r);
  out.append(buf, static_cast<std::size_t>(std::clamp(n, 0, static_cast<int>(sizeof buf) - 1)));
}

}  // namespace

std::string toTrackCsvLines(std::size_t run, const std::vector<TrackSample>& track) {
  std::string out;
  for (const TrackSample& s : track) {
    out += std::to_string(run);
    for (const double v : {s.t_s, s.x_m, s.y_m, s.z_m, s.y_e_m}) {
      out += ',';
      appendCentimetres(out, v);
    }
    out += '\n';
  }
  return out;
}

std::map<std::size_t, std::string> groupTrackLines(const std::string& text, const std::string& origin,
                                                   const std::vector<std::size_t>& runs) {
  const std::set<std::size_t> wanted(runs.begin(), runs.end());
  std::map<std::size_t, std::string> out;
  std::size_t at = 0;
  for (std::size_t line_no = 1; at < text.size(); ++line_no) {
    const std::size_t end = text.find('\n', at);
    if (end == std::string::npos) {
      break;  // cut short by a kill: that run is flown again
    }
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    if (line == trackCsvHeader()) {
      continue;
    }
    std::size_t run = 0;
    std::size_t digits = 0;
    while (digits < line.size() && digits < 8 && line[digits] >= '0' && line[digits] <= '9') {
      run = run * 10 + static_cast<std::size_t>(line[digits] - '0');
      ++digits;
    }
    if (digits == 0 || digits >= line.size() || line[digits] != ',' ||
        std::count(line.begin(), line.end(), ',') != 5) {
      throw CampaignError(origin + ":" + std::to_string(line_no) + ": not a line of tracks (" + trackCsvHeader() + ")");
    }
    if (wanted.count(run) != 0) {
      out[run] += line + "\n";
    }
  }
  return out;
}

}  // namespace auvlos::sim
