/// @file
/// A campaign's runs spread over a pool of threads, their KPI rows kept in run order.
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <exception>
#include <map>
#include <mutex>
#include <sched.h>
#include <thread>
#include <utility>

#include "auvlos/sim/scenario/run.hpp"
#include "campaign_parts.hpp"

namespace auvlos::sim {

namespace {

using campaign_detail::kept;
using campaign_detail::requireValid;
using campaign_detail::shardText;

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

}  // namespace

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

}  // namespace auvlos::sim
