// auvlos firmware-in-the-loop image: the images' tick (common/gnc_config.hpp: the core's
// Mission with the demo's feature set, float on Cortex-M4F, double on Cortex-M7) behind the
// auvlos link (include/auvlos/link/link.h), served on the board's UART and Ethernet
// (fil/board.h). auvsim --firmware flies it under QEMU: each TICK frame runs one
// Mission::update on the newest NAV sample, measured in instructions, and the COMMAND frame
// carries the result back. No heap, no stdio: the symbol check of the linked image proves it.
#include <cstdint>

#include "auvlos/link/mission_link.hpp"
#include "common/gnc_config.hpp"
#include "fil/board.h"
#include "fil/link_server.h"

namespace {

using Scalar = AUVLOS_FW_SCALAR;
using Mission = auvlos::firmware::GncMission<Scalar>;

// Static storage: the Mission is large and lives for the whole run.
Mission g_mission;
auvlos::MissionParams<Scalar> g_params;     // what the PARAM frames set, taken at START
auvlos::firmware::MissionPath<Scalar> g_path;
Scalar g_period_s = auvlos::firmware::kControlPeriodS<Scalar>;
std::uint32_t g_empty_cost = 0;             // counts of an empty measured call

std::uint8_t setParam(std::uint16_t id, double value) {
  return static_cast<std::uint8_t>(auvlos::link::setParam(g_params, id, value));
}

void resetParams() { g_params = auvlos::MissionParams<Scalar>{}; }

void start(const auvlos_link_waypoint_t* waypoints, std::uint16_t count, double period_s,
           auvlos_link_start_ack_t* ack) {
  g_path.clear();
  ack->stage = AUVLOS_LINK_START_PATH;
  for (std::uint16_t i = 0; i < count; ++i) {
    const auvlos_link_waypoint_t& w = waypoints[i];
    const auvlos::Vec3<Scalar> p(static_cast<Scalar>(w.north_m), static_cast<Scalar>(w.east_m),
                                 static_cast<Scalar>(w.down_m));
    const auvlos::Status s = w.speed_mps > 0.0 ? g_path.add(p, static_cast<Scalar>(w.speed_mps)) : g_path.add(p);
    if (s != auvlos::Status::kOk) {
      ack->status = static_cast<std::uint8_t>(s);
      return;
    }
  }
  const Scalar period = static_cast<Scalar>(period_s);
  if (!(period > Scalar(0))) {
    ack->status = static_cast<std::uint8_t>(auvlos::Status::kInvalidParameter);
    ack->stage = AUVLOS_LINK_START_PARAMETERS;
    return;
  }
  g_period_s = period;
  const auvlos::Status p = g_mission.setParams(g_params);
  if (p != auvlos::Status::kOk) {
    ack->status = static_cast<std::uint8_t>(p);
    ack->stage = AUVLOS_LINK_START_PARAMETERS;
    return;
  }
  const auvlos::Status s = g_mission.setPath(g_path);
  ack->status = static_cast<std::uint8_t>(s);
  ack->stage = s == auvlos::Status::kOk ? AUVLOS_LINK_START_FLYING : AUVLOS_LINK_START_PATH;
}

__attribute__((noinline)) auvlos::MissionOutput<Scalar> runUpdate(const auvlos::NavState<Scalar>& nav,
                                                                  Scalar dt_s) {
  return g_mission.update(nav, dt_s);
}

__attribute__((noinline)) auvlos::MissionOutput<Scalar> runEmpty(const auvlos::NavState<Scalar>& nav, Scalar dt_s) {
  __asm__ volatile("" : : "r"(&nav), "r"(&dt_s) : "memory");
  return auvlos::MissionOutput<Scalar>{};
}

/// Counts of the cost counter spent in `f` (started on a count edge).
template <class F>
std::uint32_t measure(F&& f) {
  const std::uint32_t t0 = fil_board_cost_align();
  f();
  return fil_board_cost_elapsed(t0, fil_board_cost_now());
}

void tick(const auvlos_link_nav_t* nav, std::uint32_t gap_ticks, auvlos_link_command_t* out) {
  if (nav == nullptr) {
    out->status = static_cast<std::uint8_t>(auvlos::Status::kNotInitialized);
    return;
  }
  const auvlos::NavState<Scalar> sample = auvlos::link::navState<Scalar>(*nav);
  const Scalar dt_s = static_cast<Scalar>(gap_ticks) * g_period_s;
  auvlos::MissionOutput<Scalar> o;
  const std::uint32_t counts = measure([&] { o = runUpdate(sample, dt_s); });
  const std::uint32_t net = counts > g_empty_cost ? counts - g_empty_cost : 0u;
  const std::uint32_t tick_no = out->tick;
  *out = auvlos::link::commandFrame(o, tick_no, nav->stamp, net * fil_board_cost_resolution());
}

constexpr fil_mission_ops_t kOps{
    sizeof(Scalar) == 4 ? "fil M4F float" : "fil M7 double",
    static_cast<std::uint8_t>(sizeof(Scalar)),
    static_cast<std::uint16_t>(auvlos::firmware::kMissionCapacity),
    setParam,
    resetParams,
    start,
    tick,
};

}  // namespace

int main() {
  fil_board_init();
  // The empty call's counts, subtracted from every measurement: the measuring code itself.
  const auvlos::NavState<Scalar> nav{};
  std::uint32_t empty = ~0u;
  for (int i = 0; i < 8; ++i) {
    const std::uint32_t c = measure([&] { (void)runEmpty(nav, g_period_s); });
    empty = c < empty ? c : empty;
  }
  g_empty_cost = empty;
  fil_serve(&kOps);
  return 0;
}
