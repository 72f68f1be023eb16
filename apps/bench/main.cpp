/// @file
/// auvbench: Google Benchmark figures of auvlos (docs/benchmarks.md has the table).
///
/// Core updates (LOS, ILOS, ALOS, fields, SMC, the whole guidance-and-control tick) run on
/// recorded inputs: one closed-loop flight of the REMUS 100 plant along the `three_wp` path is
/// recorded once at start-up, and each benchmark replays its navigation states in order
/// (restarting the mission at the end of the recording), so guidance switching and the
/// controller states evolve as in a real flight while only the measured update is timed.
/// The plant benchmarks time one derivative evaluation and one RK4 step; the closed-loop
/// benchmark times tick + RK4 step together; the mission benchmark flies the scenario file.
///
/// Every timed loop reports `allocs_per_tick`: global operator new calls inside the loop
/// divided by its iterations (alloc_counter.cpp counts them).
///
/// Floors: `Floor/LOS/*` times the libm work a LOS update cannot avoid (two atan2 and one
/// sqrt), `Floor/Tick/*` that of the full tick (those, and the sine of pitch in the pitch
/// SMC's restoring term; the navigation check's dead reckoning takes the sine and cosine of
/// heading and pitch only on the ticks that dead-reckon), as a dependent loop (each call
/// waits for the last one's result), so it is a lower bound. `LOS/*` and `FullTick/*` measure
/// their floor in the same process (CPU time, best of three loops) and report `x_floor`:
/// their own CPU time per update divided by it.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "alloc_counter.hpp"
#include "auvlos/mission/mission.hpp"
#include "auvlos/control/heading_smc.hpp"
#include "auvlos/control/pitch_smc.hpp"
#include "auvlos/field/landmark_field.hpp"
#include "auvlos/field/potential_field.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/scenario/loader.hpp"
#include "auvlos/sim/scenario/run.hpp"

namespace {

using auvlos::Vec3;
namespace sim = auvlos::sim;

constexpr std::size_t kMaxWaypoints = 16;  // path capacity of the benchmarked objects
constexpr double kDt_s = 0.02;             // control and plant step, 50 Hz [s]
constexpr int kMaxRecordedTicks = 40000;   // recording limit (800 s) [ticks]

/// The waypoints of scenarios/three_wp.yaml, NED [m].
const std::array<Vec3<double>, 4> kThreeWp{Vec3<double>(0, 0, 5), Vec3<double>(200, 0, 5),
                                           Vec3<double>(350, 150, 15), Vec3<double>(550, 150, 15)};

/// Counts the allocations of one timed loop and reports them per iteration.
class AllocWindow {
 public:
  AllocWindow() noexcept : start_(auvbench::allocationCount()) {}
  void report(benchmark::State& state) const {
    const auto n = static_cast<double>(auvbench::allocationCount() - start_);
    state.counters["allocs_per_tick"] =
        benchmark::Counter(n / static_cast<double>(state.iterations() > 0 ? state.iterations() : 1));
  }

 private:
  std::uint64_t start_;  // allocation count when the window opened [-]
};

// --- floors: the libm work an update cannot avoid ----------------------------------------------

enum class Floor : std::uint8_t { kLos, kTick };

/// One floor evaluation: the libm calls of `kind`, its argument taken from the last result so
/// consecutive calls cannot overlap. Arguments stay in the range a flight gives (errors of a
/// few metres over a 15 m look-ahead, angles below a radian).
template <class T, Floor kind>
T floorStep(T a) noexcept {
  using std::atan2;
  using std::sin;
  using std::sqrt;
  const T heading = atan2(a, T(15));            // horizontal LOS angle
  const T pitch = atan2(heading + a, T(15));    // vertical LOS angle
  T next = sqrt(T(4) + heading * heading + pitch * pitch);  // the track error
  if constexpr (kind == Floor::kTick) {
    next += T(1e-3) * sin(pitch + T(1e-3) * next);  // the pitch SMC's restoring term
  }
  return next;
}

double threadCpuSeconds() noexcept {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// CPU time of one floor evaluation [ns]: best of three dependent loops of 20,000 calls.
template <class T, Floor kind>
double floorNs() {
  constexpr int kCalls = 20000;
  double best = 1e30;
  for (int round = 0; round < 3; ++round) {
    T a = T(2);
    const double start = threadCpuSeconds();
    for (int i = 0; i < kCalls; ++i) {
      a = floorStep<T, kind>(a);
    }
    benchmark::DoNotOptimize(a);
    best = std::min(best, (threadCpuSeconds() - start) * 1e9 / static_cast<double>(kCalls));
  }
  return best;
}

/// Reports `floor_ns` and `x_floor` (the loop's CPU time per iteration over the floor's).
template <class T, Floor kind>
void reportFloorRatio(benchmark::State& state, double loop_cpu_s) {
  const double floor_ns = floorNs<T, kind>();
  const double per_iteration_ns =
      loop_cpu_s * 1e9 / static_cast<double>(state.iterations() > 0 ? state.iterations() : 1);
  state.counters["floor_ns"] = benchmark::Counter(floor_ns);
  state.counters["x_floor"] = benchmark::Counter(per_iteration_ns / floor_ns);
}

template <class T, Floor kind>
void BM_Floor(benchmark::State& state) {
  T a = T(2);
  for (auto _ : state) {
    a = floorStep<T, kind>(a);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK_TEMPLATE(BM_Floor, float, Floor::kLos)->Name("Floor/LOS/float");
BENCHMARK_TEMPLATE(BM_Floor, double, Floor::kLos)->Name("Floor/LOS/double");
BENCHMARK_TEMPLATE(BM_Floor, float, Floor::kTick)->Name("Floor/Tick/float");
BENCHMARK_TEMPLATE(BM_Floor, double, Floor::kTick)->Name("Floor/Tick/double");

template <class T>
auvlos::WaypointPath<T, kMaxWaypoints> threeWpPath() {
  auvlos::WaypointPath<T, kMaxWaypoints> path;
  for (const auto& wp : kThreeWp) {
    static_cast<void>(path.add(wp.cast<T>()));
  }
  return path;
}

template <class T>
auvlos::MissionParams<T> followerParams() {
  auvlos::MissionParams<T> p;
  p.guidance.lookahead_h_m = T(15);
  p.guidance.lookahead_v_m = T(15);
  return p;
}

template <class T>
auvlos::NavState<T> navOf(const sim::PlantState& x) {
  auvlos::NavState<T> nav;
  nav.pos_ned = x.eta.head<3>().cast<T>();
  nav.roll_rad = static_cast<T>(x.eta[3]);
  nav.pitch_rad = static_cast<T>(x.eta[4]);
  nav.heading_rad = static_cast<T>(x.eta[5]);
  nav.surge_mps = static_cast<T>(x.nu[0]);
  nav.pitch_rate_radps = static_cast<T>(x.nu[4]);
  nav.yaw_rate_radps = static_cast<T>(x.nu[5]);
  return nav;
}

sim::ActuatorCommand plantCommand(const auvlos::ActuatorCommand<double>& c) {
  return sim::ActuatorCommand{c.rudder_rad, c.stern_plane_rad, c.rpm};
}

sim::PlantState startState() {
  sim::PlantState x;
  x.eta.head<3>() = kThreeWp[0];
  x.nu[0] = 1.3;
  return x;
}

/// The closed loop: guidance-and-control tick on the plant's state, then one RK4 step.
struct ClosedLoop {
  auvlos::Mission<double, kMaxWaypoints> follower{};
  sim::Plant plant{sim::makeRemus100()};
  auvlos::MissionOutput<double> out{};  // last tick's output
  bool failed{false};                        // a setup or plant call was refused

  ClosedLoop() {
    failed = follower.setParams(followerParams<double>()) != auvlos::Status::kOk ||
             follower.setPath(threeWpPath<double>()) != auvlos::Status::kOk;
    restart();
  }
  void restart() {
    follower.reset();
    failed = failed || plant.setState(startState()) != sim::PlantStatus::kOk;
  }
  /// One tick and one plant step; restarts the mission when it ends.
  void step() {
    out = follower.update(navOf<double>(plant.state()), kDt_s);
    const bool ok = plant.step(plantCommand(out.command), sim::Current{}, kDt_s) == sim::PlantStatus::kOk;
    if (out.guidance.finished || !ok) {
      restart();
    }
  }
};

/// One recorded tick: the plant state, what the tick commanded, and the guidance commands.
struct Record {
  sim::PlantState state{};
  sim::ActuatorCommand command{};
  double heading_cmd_rad{0.0};  // psi_d [rad]
  double pitch_cmd_rad{0.0};    // theta_d [rad]
};

/// One flight of the closed loop from the start to the last waypoint (recorded once).
const std::vector<Record>& flight() {
  static const std::vector<Record> records = [] {
    std::vector<Record> r;
    ClosedLoop loop;
    for (int k = 0; k < kMaxRecordedTicks && !loop.failed; ++k) {
      Record rec;
      rec.state = loop.plant.state();
      loop.out = loop.follower.update(navOf<double>(rec.state), kDt_s);
      rec.command = plantCommand(loop.out.command);
      rec.heading_cmd_rad = loop.out.guidance.heading_rad;
      rec.pitch_cmd_rad = loop.out.guidance.pitch_rad;
      r.push_back(rec);
      if (loop.out.guidance.finished || loop.plant.step(rec.command, sim::Current{}, kDt_s) != sim::PlantStatus::kOk) {
        break;
      }
    }
    if (loop.failed || !loop.out.guidance.finished) {
      std::fprintf(stderr, "auvbench: the recorded flight did not finish the path (%zu ticks)\n", r.size());
    }
    return r;
  }();
  return records;
}

/// The recording's navigation states in scalar T.
template <class T>
const std::vector<auvlos::NavState<T>>& flightNav() {
  static const std::vector<auvlos::NavState<T>> navs = [] {
    std::vector<auvlos::NavState<T>> n;
    for (const Record& r : flight()) {
      n.push_back(navOf<T>(r.state));
    }
    return n;
  }();
  return navs;
}

// --- guidance ---------------------------------------------------------------------------------

template <class T, auvlos::LosLaw Law>
void BM_LosUpdate(benchmark::State& state) {
  auvlos::LosParams<T> p = followerParams<T>().guidance;
  p.horizontal.law = Law;
  p.vertical.law = Law;
  auvlos::LosGuidance<T, kMaxWaypoints> los;
  if (los.setParams(p) != auvlos::Status::kOk || los.setPath(threeWpPath<T>()) != auvlos::Status::kOk) {
    state.SkipWithError("LOS setup refused");
    return;
  }
  const auto& navs = flightNav<T>();
  std::size_t i = 0;
  const AllocWindow window;
  const double cpu_start = threadCpuSeconds();
  for (auto _ : state) {
    benchmark::DoNotOptimize(los.update(navs[i].pos_ned, T(kDt_s)));
    if (++i == navs.size()) {
      i = 0;
      los.reset();
    }
  }
  const double cpu_s = threadCpuSeconds() - cpu_start;
  window.report(state);
  reportFloorRatio<T, Floor::kLos>(state, cpu_s);
}
BENCHMARK_TEMPLATE(BM_LosUpdate, float, auvlos::LosLaw::kPlain)->Name("LOS/float");
BENCHMARK_TEMPLATE(BM_LosUpdate, double, auvlos::LosLaw::kPlain)->Name("LOS/double");
BENCHMARK_TEMPLATE(BM_LosUpdate, float, auvlos::LosLaw::kIntegral)->Name("ILOS/float");
BENCHMARK_TEMPLATE(BM_LosUpdate, double, auvlos::LosLaw::kIntegral)->Name("ILOS/double");
BENCHMARK_TEMPLATE(BM_LosUpdate, float, auvlos::LosLaw::kAdaptive)->Name("ALOS/float");
BENCHMARK_TEMPLATE(BM_LosUpdate, double, auvlos::LosLaw::kAdaptive)->Name("ALOS/double");

// --- fields (16 landmarks / 16 obstacles) ----------------------------------------------------

constexpr std::size_t kFieldPoints = 16;

/// Query points: the recorded track, offset so none sits on a landmark or in an obstacle.
template <class T>
Vec3<T> fieldQuery(std::size_t i) {
  const auto& navs = flightNav<T>();
  return navs[i % navs.size()].pos_ned + Vec3<T>(T(0), T(3), T(0));
}

template <class T>
void BM_LandmarkField(benchmark::State& state) {
  auvlos::LandmarkField<T, kFieldPoints> field;
  for (std::size_t k = 0; k < kFieldPoints; ++k) {  // landmarks sampled along the first two legs
    const T s = T(k) / T(kFieldPoints - 1);
    const Vec3<double> p = s < T(0.5) ? kThreeWp[0] + 2.0 * double(s) * (kThreeWp[1] - kThreeWp[0])
                                      : kThreeWp[1] + (2.0 * double(s) - 1.0) * (kThreeWp[2] - kThreeWp[1]);
    static_cast<void>(field.add(p.cast<T>()));
  }
  std::size_t i = 0;
  const AllocWindow window;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.evaluate(fieldQuery<T>(i++)));
  }
  window.report(state);
}
BENCHMARK_TEMPLATE(BM_LandmarkField, float)->Name("LandmarkField16/float");
BENCHMARK_TEMPLATE(BM_LandmarkField, double)->Name("LandmarkField16/double");

template <class T>
void BM_PotentialField(benchmark::State& state) {
  auvlos::PotentialField<T, kFieldPoints> field;
  bool ok = field.setParams(auvlos::PotentialFieldParams<T>{}) == auvlos::Status::kOk &&
            field.setGoal(kThreeWp[3].cast<T>()) == auvlos::Status::kOk;
  for (std::size_t k = 0; k < kFieldPoints; ++k) {  // a 4 x 4 grid of 5 m spheres beside the path
    const std::size_t column = k % 4;
    const std::size_t row = k / 4;
    const Vec3<T> c(T(60) + T(120) * T(column), T(-40) + T(80) * T(row), T(10));
    ok = ok && field.addObstacle(c, T(5)) == auvlos::Status::kOk;
  }
  if (!ok) {
    state.SkipWithError("potential field setup refused");
    return;
  }
  std::size_t i = 0;
  const AllocWindow window;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.evaluate(fieldQuery<T>(i++)));
  }
  window.report(state);
}
BENCHMARK_TEMPLATE(BM_PotentialField, float)->Name("PotentialField16/float");
BENCHMARK_TEMPLATE(BM_PotentialField, double)->Name("PotentialField16/double");

// --- controllers -----------------------------------------------------------------------------

/// One controller update per recorded tick; `Axis` picks the controller and its inputs.
template <class T, class Axis>
void BM_Smc(benchmark::State& state) {
  typename Axis::template Controller<T> smc;
  const auto& rec = flight();
  std::size_t i = 0;
  const AllocWindow window;
  for (auto _ : state) {
    benchmark::DoNotOptimize(Axis::update(smc, rec[i]));
    i = i + 1 == rec.size() ? 0 : i + 1;
  }
  window.report(state);
}

struct HeadingAxis {
  template <class T>
  using Controller = auvlos::HeadingSmc<T>;
  template <class T>
  static auto update(Controller<T>& c, const Record& r) {
    return c.update(T(r.heading_cmd_rad), T(r.state.eta[5]), T(r.state.nu[5]), T(kDt_s));
  }
};

struct PitchAxis {
  template <class T>
  using Controller = auvlos::PitchSmc<T>;
  template <class T>
  static auto update(Controller<T>& c, const Record& r) {
    return c.update(T(r.pitch_cmd_rad), T(r.state.eta[4]), T(r.state.nu[4]), T(kDt_s));
  }
};

BENCHMARK_TEMPLATE(BM_Smc, float, HeadingAxis)->Name("HeadingSmc/float");
BENCHMARK_TEMPLATE(BM_Smc, double, HeadingAxis)->Name("HeadingSmc/double");
BENCHMARK_TEMPLATE(BM_Smc, float, PitchAxis)->Name("PitchSmc/float");
BENCHMARK_TEMPLATE(BM_Smc, double, PitchAxis)->Name("PitchSmc/double");

// --- the whole guidance-and-control tick -----------------------------------------------------

template <class T>
void BM_FullTick(benchmark::State& state) {
  auvlos::Mission<T, kMaxWaypoints> follower;
  if (follower.setParams(followerParams<T>()) != auvlos::Status::kOk ||
      follower.setPath(threeWpPath<T>()) != auvlos::Status::kOk) {
    state.SkipWithError("Mission setup refused");
    return;
  }
  const auto& navs = flightNav<T>();
  std::size_t i = 0;
  const AllocWindow window;
  const double cpu_start = threadCpuSeconds();
  for (auto _ : state) {
    benchmark::DoNotOptimize(follower.update(navs[i], T(kDt_s)));
    if (++i == navs.size()) {
      i = 0;
      follower.reset();
    }
  }
  const double cpu_s = threadCpuSeconds() - cpu_start;
  window.report(state);
  reportFloorRatio<T, Floor::kTick>(state, cpu_s);
}
BENCHMARK_TEMPLATE(BM_FullTick, float)->Name("FullTick/float");
BENCHMARK_TEMPLATE(BM_FullTick, double)->Name("FullTick/double");

// --- plant -----------------------------------------------------------------------------------

void BM_PlantDerivative(benchmark::State& state) {
  const sim::Remus100Model model = sim::makeRemus100();
  const auto& rec = flight();
  const sim::Current current{0.2, 1.0};
  std::size_t i = 0;
  const AllocWindow window;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim::stateDerivative(model, rec[i].state, rec[i].command, current));
    i = i + 1 == rec.size() ? 0 : i + 1;
  }
  window.report(state);
}
BENCHMARK(BM_PlantDerivative)->Name("PlantDerivative");

void BM_PlantRk4Step(benchmark::State& state) {
  sim::Plant plant(sim::makeRemus100());
  const auto& rec = flight();
  std::size_t i = 0;
  const AllocWindow window;
  for (auto _ : state) {
    const bool ok = plant.setState(rec[i].state) == sim::PlantStatus::kOk &&
                    plant.step(rec[i].command, sim::Current{}, kDt_s) == sim::PlantStatus::kOk;
    benchmark::DoNotOptimize(ok);
    i = i + 1 == rec.size() ? 0 : i + 1;
  }
  window.report(state);
}
BENCHMARK(BM_PlantRk4Step)->Name("PlantRk4Step");

void BM_ClosedLoopStep(benchmark::State& state) {
  ClosedLoop loop;
  if (loop.failed) {
    state.SkipWithError("closed-loop setup refused");
    return;
  }
  const AllocWindow window;
  for (auto _ : state) {
    loop.step();
    benchmark::DoNotOptimize(loop.out);
  }
  window.report(state);
  // simulated seconds per wall second = real-time factor
  state.counters["real_time_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kDt_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ClosedLoopStep)->Name("ClosedLoopRk4Step");

// --- a whole mission -------------------------------------------------------------------------

void BM_ThreeWpMission(benchmark::State& state) {
  sim::Scenario scenario;
  try {
    scenario = sim::loadScenario(std::string(AUVBENCH_SCENARIO_DIR) + "/three_wp.yaml");
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  sim::Observer quiet;
  double sim_s = 0.0;
  bool reached = true;
  for (auto _ : state) {
    try {
      const sim::RunResult r = sim::runScenario(scenario, quiet);
      sim_s += r.summary.sim_time_s;
      reached = reached && r.summary.reached;
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      break;
    }
  }
  if (!reached) {
    state.SkipWithError("three_wp did not reach its last waypoint");
    return;
  }
  state.counters["real_time_factor"] = benchmark::Counter(sim_s, benchmark::Counter::kIsRate);
  state.counters["steps_per_s"] = benchmark::Counter(sim_s / scenario.sim.dt_s, benchmark::Counter::kIsRate);
  state.counters["sim_time_s"] = benchmark::Counter(sim_s / static_cast<double>(state.iterations()));
}
BENCHMARK(BM_ThreeWpMission)->Name("ThreeWpMission")->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
