/// @file
/// FirmwareTickSource: QEMU, the link's set-up and ticks, the injected faults, the host's model
/// of the image; see include/auvlos/sim/fil/firmware_source.hpp.
#include "auvlos/sim/fil/firmware_source.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>

#include "auvlos/link/link.h"
#include "auvlos/link/mission_link.hpp"
#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/fil/elf_target.hpp"
#include "link_channel.hpp"
#include "auvlos/sim/fil/qemu_process.hpp"

namespace auvlos::sim::fil {

const char* toString(LinkFault::Kind k) noexcept {
  switch (k) {
    case LinkFault::Kind::kDrop: return "drop";
    case LinkFault::Kind::kLate: return "late";
    case LinkFault::Kind::kCorrupt: return "corrupt";
    case LinkFault::Kind::kStuck: return "stuck";
    case LinkFault::Kind::kReset: return "reset";
  }
  return "unknown";
}

const char* toString(LinkPort p) noexcept { return p == LinkPort::kUart ? "uart" : "ethernet"; }

namespace {

/// A finite number that is the whole of `text`, or false.
bool parseNumber(const std::string& text, double& out) {
  if (text.empty() || text.size() > 64 || std::isspace(static_cast<unsigned char>(text.front())) != 0) {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

}  // namespace

LinkFault parseLinkFault(const std::string& text) {
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--firmware-fault '" + text + "': " + why +
                                 " (KIND@T_S, stuck@T_S+D_S; KIND one of drop, late, corrupt, stuck, reset)");
  };
  const std::size_t at = text.find('@');
  if (at == std::string::npos) {
    throw bad("no '@'");
  }
  const std::string kind = text.substr(0, at);
  std::string when = text.substr(at + 1);
  LinkFault f;
  if (kind == "drop") {
    f.kind = LinkFault::Kind::kDrop;
  } else if (kind == "late") {
    f.kind = LinkFault::Kind::kLate;
  } else if (kind == "corrupt") {
    f.kind = LinkFault::Kind::kCorrupt;
  } else if (kind == "stuck") {
    f.kind = LinkFault::Kind::kStuck;
  } else if (kind == "reset") {
    f.kind = LinkFault::Kind::kReset;
  } else {
    throw bad("unknown kind");
  }
  const std::size_t plus = when.find('+', 1);  // not a leading sign
  if (f.kind == LinkFault::Kind::kStuck) {
    if (plus == std::string::npos || !parseNumber(when.substr(plus + 1), f.duration_s) || !(f.duration_s > 0.0) ||
        f.duration_s > 1e6) {
      throw bad("a stuck link needs its duration D_S > 0 (at most 1e6)");
    }
    when.resize(plus);
  } else if (plus != std::string::npos) {
    throw bad("only a stuck link has a duration");
  }
  if (!parseNumber(when, f.t_s) || f.t_s < 0.0 || f.t_s > 1e9) {
    throw bad("T_S must be a number of seconds in [0, 1e9]");
  }
  return f;
}

namespace {

using Clock = std::chrono::steady_clock;

/// Distance of two values of T in units in the last place (0: equal bits or both zeros; a NaN
/// against anything: the largest distance).
template <class T>
std::int64_t ulpDistance(T a, T b) {
  if (std::isnan(a) || std::isnan(b)) {
    return std::numeric_limits<std::int64_t>::max();
  }
  using Bits = std::conditional_t<sizeof(T) == 4, std::int32_t, std::int64_t>;
  const auto key = [](T v) {
    Bits bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    // Map the sign-magnitude bit patterns onto one ordered line (-0 and +0 meet at 0).
    return bits < 0 ? static_cast<long double>(std::numeric_limits<Bits>::min()) - static_cast<long double>(bits)
                    : static_cast<long double>(bits);
  };
  const long double d = std::fabs(key(a) - key(b));
  return d >= 9.2e18L ? std::numeric_limits<std::int64_t>::max() : static_cast<std::int64_t>(d);
}

/// How far the image's commands are from the host model's.
struct CommandDistance {
  std::int64_t ulps{0};         ///< largest of the three, in ULPs of the image's scalar
  std::int64_t rpm_ulps{0};     ///< the propeller's alone
  double rudder_rad{0.0};       ///< |difference| [rad]
  double stern_plane_rad{0.0};  ///< [rad]
  double rpm{0.0};              ///< [rpm]
};

/// The host's model of the image: the core's Mission in the image's scalar, fed what the
/// image was fed, set up as the image sets itself up (link::setParam from the same values).
class Shadow {
 public:
  virtual ~Shadow() = default;
  virtual void resetParams() = 0;
  virtual void setParam(std::uint16_t id, double value) = 0;
  virtual Status start(const SimPath& path, std::size_t from, double period_s) = 0;
  virtual void tick(const NavState<double>& nav, std::uint32_t gap_ticks) = 0;
  [[nodiscard]] virtual CommandDistance distance(const auvlos_link_command_t& c) const = 0;
};

template <class T>
class ShadowOf final : public Shadow {
 public:
  void resetParams() override { params_ = MissionParams<T>{}; }
  void setParam(std::uint16_t id, double value) override { (void)link::setParam(params_, id, value); }
  Status start(const SimPath& path, std::size_t from, double period_s) override {
    mission_ = std::make_unique<Mission<T, kSimMaxWaypoints>>();
    period_s_ = static_cast<T>(period_s);
    WaypointPath<T, kSimMaxWaypoints> p;
    for (std::size_t i = from; i < path.size(); ++i) {
      const Vec3<double>& w = path.position(i);
      const Vec3<T> pos(static_cast<T>(w.x()), static_cast<T>(w.y()), static_cast<T>(w.z()));
      const double speed = path.speedOr(i, 0.0);
      const Status s = speed > 0.0 ? p.add(pos, static_cast<T>(speed)) : p.add(pos);
      if (s != Status::kOk) {
        return s;
      }
    }
    const Status s = mission_->setParams(params_);
    return s != Status::kOk ? s : mission_->setPath(p);
  }
  void tick(const NavState<double>& nav, std::uint32_t gap_ticks) override {
    last_ = mission_->update(link::navState<T>(link::navFrame(nav, 0)), static_cast<T>(gap_ticks) * period_s_);
  }
  [[nodiscard]] CommandDistance distance(const auvlos_link_command_t& c) const override {
    const auvlos::ActuatorCommand<T>& h = last_.command;
    CommandDistance d;
    d.rpm_ulps = ulpDistance(static_cast<T>(c.rpm), h.rpm);
    d.ulps = std::max({ulpDistance(static_cast<T>(c.rudder_rad), h.rudder_rad),
                       ulpDistance(static_cast<T>(c.stern_plane_rad), h.stern_plane_rad), d.rpm_ulps});
    d.rudder_rad = std::fabs(c.rudder_rad - static_cast<double>(h.rudder_rad));
    d.stern_plane_rad = std::fabs(c.stern_plane_rad - static_cast<double>(h.stern_plane_rad));
    d.rpm = std::fabs(c.rpm - static_cast<double>(h.rpm));
    return d;
  }

 private:
  std::unique_ptr<Mission<T, kSimMaxWaypoints>> mission_{std::make_unique<Mission<T, kSimMaxWaypoints>>()};
  MissionParams<T> params_{};
  T period_s_{T(0.1)};
  MissionOutput<T> last_{};
};

/// One injected fault, in ticks: [k0, k1) (k1 = k0 + 1 but for a stuck link).
struct Scheduled {
  LinkFault::Kind kind{LinkFault::Kind::kDrop};
  long k0{0};
  long k1{0};
};

long clampLong(std::int64_t v) { return static_cast<long>(std::min<std::int64_t>(v, std::numeric_limits<long>::max())); }

std::vector<std::uint8_t> readFile(const std::string& path) {
  constexpr std::streamoff kMaxImage = 64 << 20;  // a Cortex-M image is far smaller [bytes]
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::invalid_argument("cannot read the image file");
  }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0 || size > kMaxImage) {
    throw std::invalid_argument("the image file is larger than 64 MiB");
  }
  in.seekg(0);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!in) {
    throw std::invalid_argument("cannot read the image file");
  }
  return bytes;
}

std::string helloName(const auvlos_link_hello_t& h) {
  std::string s;
  for (const char c : h.name) {
    if (c == '\0') {
      break;
    }
    s += (c >= 0x20 && c < 0x7F) ? c : '?';
  }
  return s;
}

}  // namespace

struct FirmwareTickSource::Impl {
  FirmwareOptions opt;
  QemuCommand command;
  std::unique_ptr<QemuProcess> qemu;
  std::unique_ptr<LinkChannel> link;
  auvlos_link_hello_t hello{};
  std::unique_ptr<Shadow> shadow;
  MissionParams<double> params{};
  SimPath path;
  double dt_s{0.0};
  std::size_t segment_offset{0};  ///< waypoint the image's path starts at (after a reset)
  struct Delivered {
    std::uint32_t stamp;
    NavState<double> nav;
  };
  std::deque<Delivered> delivered;  ///< the last NAV samples the image received whole
  long tick{0};                     ///< index of the next tick
  bool have_image_tick{false};
  long last_image_tick{0};
  std::optional<MissionOutput<double>> held;  ///< the last output the plant flew
  std::vector<Scheduled> faults;
  FirmwareTickRecord record;
  bool log_tick{false};
  FirmwareSummary sum;
  double instructions_sum{0.0};
  long instruction_ticks{0};
  auvlos_link_command_t counters_base{};  ///< the image's counters of its earlier boots
  auvlos_link_command_t counters_last{};  ///< ... of this boot
  bool lost{false};
  std::string lost_reason;

  [[noreturn]] void refuse(const std::string& what) {
    std::string diag = qemu ? qemu->diagnostics() : std::string();
    if (qemu) {
      qemu->terminate();
    }
    throw std::invalid_argument("firmware " + opt.image + ": " + what + (diag.empty() ? "" : " (QEMU: " + diag + ")"));
  }

  [[nodiscard]] Clock::time_point deadline() const {
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt.timeout_s));
  }

  [[nodiscard]] std::string gone() {
    std::string why = "the link closed";
    // A closed link is mostly QEMU ending: give the kernel a moment to report how.
    const Clock::time_point until = Clock::now() + std::chrono::milliseconds(500);
    while (qemu && !qemu->exited() && Clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (qemu && qemu->exited()) {
      why = "QEMU ended (" + qemu->exitDescription() + ")";
    }
    const std::string diag = qemu ? qemu->diagnostics() : std::string();
    return diag.empty() ? why : why + ": " + diag;
  }

  /// Wait for a frame of `type`, skipping others; false (with the reason) on anything else.
  bool waitFor(std::uint8_t type, LinkFrame& f, std::string& why) {
    const Clock::time_point until = deadline();
    for (;;) {
      const LinkWait w = link->receive(f, until, opt.stop);
      if (w == LinkWait::kFrame) {
        if (f.type == type) {
          return true;
        }
        continue;
      }
      why = w == LinkWait::kTimeout ? "no answer within " + std::to_string(opt.timeout_s) + " s"
            : w == LinkWait::kStopped ? "interrupted"
                                      : gone();
      return false;
    }
  }

  void send(std::uint8_t type, const std::uint8_t* payload, std::size_t n) { link->add(type, payload, n); }

  bool flush(std::string& why) {
    if (!link->flush()) {
      why = gone();
      return false;
    }
    return true;
  }

  /// The image's HELLO (at boot or after a reset). false with the reason on none.
  bool awaitHello(std::string& why) {
    LinkFrame f;
    if (!waitFor(AUVLOS_LINK_HELLO, f, why)) {
      return false;
    }
    auvlos_link_unpack_hello(f.payload.data(), &hello);
    sum.boot_count = hello.boot_count;
    return true;
  }

  /// Parameters, waypoints from `from` on, START; the host's model set up alike.
  /// @return "" when the image flies, else what it refused
  std::string setUp(std::size_t from) {
    shadow->resetParams();
    constexpr std::uint16_t kBatch = 8;  // PARAM frames in flight
    const MissionParams<double> defaults{};
    for (std::uint16_t first = 0; first < link::kParamCount; first = static_cast<std::uint16_t>(first + kBatch)) {
      const auto last = static_cast<std::uint16_t>(std::min<int>(first + kBatch, link::kParamCount));
      for (std::uint16_t id = first; id < last; ++id) {
        auvlos_link_param_t m{id, 0.0};
        (void)link::getParam(params, id, m.value);
        std::uint8_t p[AUVLOS_LINK_PARAM_BYTES];
        auvlos_link_pack_param(&m, p);
        send(AUVLOS_LINK_PARAM, p, sizeof p);
      }
      std::string why;
      if (!flush(why)) {
        return why;
      }
      for (std::uint16_t n = first; n < last; ++n) {
        LinkFrame f;
        if (!waitFor(AUVLOS_LINK_PARAM_ACK, f, why)) {
          return "setting the parameters: " + why;
        }
        auvlos_link_param_ack_t ack{};
        auvlos_link_unpack_param_ack(f.payload.data(), &ack);
        double value = 0.0;
        double fallback = 0.0;
        if (!link::getParam(params, ack.id, value) || !link::getParam(defaults, ack.id, fallback)) {
          return "it acknowledged the unknown parameter id " + std::to_string(ack.id);
        }
        const std::string name = link::paramName(ack.id);
        if (ack.result == AUVLOS_LINK_PARAM_TAKEN) {
          shadow->setParam(ack.id, value);
        } else if (ack.result == AUVLOS_LINK_PARAM_UNKNOWN) {
          // The image keeps its default: fine when that is the scenario's value (to 1e-9).
          if (!(std::fabs(value - fallback) <= 1e-9 * std::max(1.0, std::fabs(fallback)))) {
            return "it cannot set " + name + " (the scenario's " + std::to_string(value) + ", its default " +
                   std::to_string(fallback) + ")";
          }
        } else {
          return "it refused " + name + " = " + std::to_string(value);
        }
      }
    }
    const std::size_t count = path.size() - from;
    if (count > hello.max_waypoints) {
      return "it holds at most " + std::to_string(hello.max_waypoints) + " waypoints (the path has " +
             std::to_string(count) + ")";
    }
    for (std::size_t i = from; i < path.size(); ++i) {
      const Vec3<double>& w = path.position(i);
      const auvlos_link_waypoint_t m{static_cast<std::uint16_t>(i - from), static_cast<std::uint16_t>(count),
                                     w.x(), w.y(), w.z(), path.speedOr(i, 0.0)};
      std::uint8_t p[AUVLOS_LINK_WAYPOINT_BYTES];
      auvlos_link_pack_waypoint(&m, p);
      send(AUVLOS_LINK_WAYPOINT, p, sizeof p);
    }
    const auvlos_link_start_t st{dt_s};
    std::uint8_t p[AUVLOS_LINK_START_BYTES];
    auvlos_link_pack_start(&st, p);
    send(AUVLOS_LINK_START, p, sizeof p);
    std::string why;
    LinkFrame f;
    if (!flush(why) || !waitFor(AUVLOS_LINK_START_ACK, f, why)) {
      return "starting the mission: " + why;
    }
    auvlos_link_start_ack_t ack{};
    auvlos_link_unpack_start_ack(f.payload.data(), &ack);
    if (ack.stage != AUVLOS_LINK_START_FLYING) {
      const Status s = ack.status <= static_cast<std::uint8_t>(Status::kFeatureNotBuilt) ? static_cast<Status>(ack.status)
                                                                                       : Status::kInvalidParameter;
      return std::string("it refused the mission's ") + (ack.stage == AUVLOS_LINK_START_PARAMETERS ? "parameters" : "path") +
             " (" + toString(s) + ")";
    }
    const Status s = shadow->start(path, from, dt_s);
    if (s != Status::kOk) {
      return std::string("the host's model of it refused the mission (") + toString(s) + ")";
    }
    segment_offset = from;
    have_image_tick = false;
    delivered.clear();
    return {};
  }

  void event(double t_s, const std::string& what) {
    record.event += record.event.empty() ? what : "+" + what;
    log_tick = true;
    ++sum.events_total;
    if (sum.events.size() < kMaxFirmwareEvents) {
      sum.events.push_back(FirmwareEvent{t_s, tick - 1, what});
    }
  }

  void loseLink(double t_s, const std::string& why) {
    lost = true;
    lost_reason = why;
    event(t_s, "link_lost");
  }

  MissionOutput<double> heldOutput() {
    ++sum.held_ticks;
    return held ? *held : MissionOutput<double>{};
  }

  /// After the image restarted (a watchdog or an unexpected reset): the rest of the mission,
  /// from the leg it was on. @return false when that failed (the link is then lost)
  bool resume(double t_s, std::string& why) {
    counters_base.crc_errors += counters_last.crc_errors;
    counters_base.header_errors += counters_last.header_errors;
    counters_base.late_samples += counters_last.late_samples;
    counters_base.skipped_bytes += counters_last.skipped_bytes;
    counters_last = auvlos_link_command_t{};
    const std::size_t from = held ? std::min(held->guidance.segment, path.size() - 2) : 0;
    const std::string refused = setUp(from);
    if (!refused.empty()) {
      why = "after the reset at " + std::to_string(t_s) + " s: " + refused;
      return false;
    }
    return true;
  }
};

FirmwareTickSource::FirmwareTickSource(FirmwareOptions options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.opt = std::move(options);
  const FirmwareOptions& o = m.opt;
  if (!(o.timeout_s > 0.0) || o.timeout_s > 3600.0) {
    throw std::invalid_argument("--firmware-timeout must be in (0, 3600] s");
  }
  if (!(o.clock_hz > 0.0) || o.clock_hz > 1e10 || !(o.budget_instructions >= 0.0) || o.budget_instructions > 1e12) {
    throw std::invalid_argument("--firmware-clock-hz must be in (0, 1e10] and --firmware-budget in [0, 1e12]");
  }
  std::vector<std::uint8_t> bytes;
  ImageAttributes attributes;
  try {
    bytes = readFile(o.image);
    attributes = readImageAttributes(bytes);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("firmware " + o.image + ": " + e.what());
  }
  QemuTarget target;
  const bool known = qemuTargetOf(attributes, target);
  m.command.machine = o.machine.empty() ? target.machine : o.machine;
  m.command.cpu = o.cpu.empty() ? target.cpu : o.cpu;
  if (m.command.machine.empty() || m.command.cpu.empty()) {
    throw std::invalid_argument("firmware " + o.image + ": its build attributes name no core auvsim knows " +
                                (known ? std::string() : "(Cortex-M4F: mps2-an386, Cortex-M7: mps2-an500)") +
                                "; give --firmware-machine and --firmware-cpu");
  }
  for (const std::string* s : {&m.command.machine, &m.command.cpu}) {
    if (s->size() > 64 || s->find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789-_.") != std::string::npos) {
      throw std::invalid_argument("--firmware-machine / --firmware-cpu '" + *s +
                                  "': a QEMU name of lower-case letters, digits, '-', '_', '.'");
    }
  }
  m.command.qemu = findProgram(o.qemu.empty() ? std::string("qemu-system-arm") : o.qemu);
  if (m.command.qemu.empty()) {
    throw std::invalid_argument("firmware: QEMU '" + (o.qemu.empty() ? std::string("qemu-system-arm") : o.qemu) +
                                "' not found (Debian package qemu-system-arm, cmake/deps.sh firmware; or give --qemu)");
  }
  m.command.image = o.image;
  m.command.link = o.port == LinkPort::kUart ? QemuLink::kUart : QemuLink::kEthernet;
  m.sum.image = o.image;
  m.sum.machine = m.command.machine;
  m.sum.cpu = m.command.cpu;
  m.sum.link = toString(o.port);
}

FirmwareTickSource::~FirmwareTickSource() { stop(); }

void FirmwareTickSource::stop() noexcept {
  if (impl_ && impl_->qemu) {
    impl_->qemu->terminate();
  }
}

void FirmwareTickSource::start(const Scenario& scenario, const SimPath& path) {
  Impl& m = *impl_;
  if (scenario.path_source == PathSource::kPathField) {
    throw std::invalid_argument("firmware: a path_field scenario cannot be flown over the link (waypoints and planned paths can)");
  }
  if (path.size() < 2) {
    throw std::invalid_argument("firmware: the path has fewer than two waypoints");
  }
  m.params = scenario.mission;
  m.path = path;
  m.dt_s = scenario.sim.dt_s;
  m.sum.budget_instructions = m.opt.budget_instructions > 0.0 ? m.opt.budget_instructions : m.dt_s * m.opt.clock_hz;
  for (const LinkFault& f : m.opt.faults) {
    Scheduled s;
    s.kind = f.kind;
    s.k0 = std::lround(f.t_s / m.dt_s);
    s.k1 = s.k0 + (f.kind == LinkFault::Kind::kStuck ? std::max(1L, std::lround(f.duration_s / m.dt_s)) : 1L);
    if (s.k0 < 1) {
      throw std::invalid_argument(std::string("--firmware-fault ") + toString(f.kind) +
                                  ": the first tick carries the first sample; inject at T_S >= one control period");
    }
    m.faults.push_back(s);
  }
  try {
    m.qemu = std::make_unique<QemuProcess>(m.command);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("firmware: cannot start QEMU: ") + e.what());
  }
  m.link = std::make_unique<LinkChannel>(m.qemu->linkFd(), m.command.link);
  std::string why;
  if (!m.awaitHello(why)) {
    m.refuse("no HELLO from the image: " + why);
  }
  if (m.hello.version != AUVLOS_LINK_VERSION) {
    m.refuse("it speaks link version " + std::to_string(m.hello.version) + ", auvsim " +
             std::to_string(AUVLOS_LINK_VERSION));
  }
  if (m.hello.scalar_bytes == 4) {
    m.shadow = std::make_unique<ShadowOf<float>>();
  } else if (m.hello.scalar_bytes == 8) {
    m.shadow = std::make_unique<ShadowOf<double>>();
  } else {
    m.refuse("its HELLO names a scalar of " + std::to_string(m.hello.scalar_bytes) + " bytes (4 or 8)");
  }
  m.sum.name = helloName(m.hello);
  m.sum.scalar = m.hello.scalar_bytes == 4 ? "float" : "double";
  m.sum.instruction_resolution = m.hello.cost_resolution;
  const std::string refused = m.setUp(0);
  if (!refused.empty()) {
    m.refuse(refused);
  }
}

MissionOutput<double> FirmwareTickSource::update(const NavState<double>& nav, double t_s, double /*dt_s*/) {
  Impl& m = *impl_;
  m.record = FirmwareTickRecord{};
  m.log_tick = false;
  const long k = m.tick++;
  if (m.lost) {
    return m.heldOutput();
  }
  bool drop = false;
  bool late = false;
  bool corrupt = false;
  bool reset = false;
  bool stuck = false;
  bool stuck_end = false;
  for (const Scheduled& f : m.faults) {
    if (f.kind == LinkFault::Kind::kStuck) {
      stuck = stuck || (k >= f.k0 && k < f.k1);
      stuck_end = stuck_end || k == f.k1;
    } else if (k == f.k0) {
      drop = drop || f.kind == LinkFault::Kind::kDrop;
      late = late || f.kind == LinkFault::Kind::kLate;
      corrupt = corrupt || f.kind == LinkFault::Kind::kCorrupt;
      reset = reset || f.kind == LinkFault::Kind::kReset;
    }
  }
  const auto stamp = static_cast<std::uint32_t>(k);
  const auvlos_link_nav_t nav_frame = link::navFrame(nav, stamp);
  std::uint8_t nav_payload[AUVLOS_LINK_NAV_BYTES];
  auvlos_link_pack_nav(&nav_frame, nav_payload);
  if (stuck_end) {
    // The bus comes back: the first thing on it is a NAV frame cut in half.
    std::uint8_t cut[AUVLOS_LINK_MAX_FRAME];
    const std::size_t n = auvlos_link_encode(cut, sizeof cut, AUVLOS_LINK_NAV, 0xFFFF, nav_payload, sizeof nav_payload);
    m.link->addRaw(std::vector<std::uint8_t>(cut, cut + n / 2));
  }
  const bool send_nav = !drop && !stuck;
  if (send_nav && !late) {
    const std::size_t at = m.link->batch().size();
    m.link->add(AUVLOS_LINK_NAV, nav_payload, sizeof nav_payload);
    if (corrupt) {
      // One byte of the sample's east position, on the way: the CRC must refuse the frame.
      std::vector<std::uint8_t>& b = m.link->batch();
      b[at + AUVLOS_LINK_HEADER_BYTES + 16] = static_cast<std::uint8_t>(b[at + AUVLOS_LINK_HEADER_BYTES + 16] ^ 0x5Au);
    }
  }
  if (reset) {
    const auvlos_link_fault_t fault{AUVLOS_LINK_FAULT_HANG};
    std::uint8_t p[AUVLOS_LINK_FAULT_BYTES];
    auvlos_link_pack_fault(&fault, p);
    m.link->add(AUVLOS_LINK_FAULT, p, sizeof p);
  } else {
    const auvlos_link_tick_t tk{stamp};
    std::uint8_t p[AUVLOS_LINK_TICK_BYTES];
    auvlos_link_pack_tick(&tk, p);
    m.link->add(AUVLOS_LINK_TICK, p, sizeof p);
  }
  if (send_nav && late) {
    m.link->add(AUVLOS_LINK_NAV, nav_payload, sizeof nav_payload);
  }
  if (send_nav && !corrupt) {
    m.delivered.push_back(Impl::Delivered{stamp, nav});
  }
  if (drop) {
    ++m.sum.dropped;
    m.event(t_s, "dropped");
  }
  if (late) {
    ++m.sum.late;
    m.event(t_s, "late");
  }
  if (corrupt) {
    ++m.sum.corrupted;
    m.event(t_s, "corrupted");
  }
  if (stuck) {
    ++m.sum.stuck_ticks;
    m.event(t_s, "stuck");
  }
  std::string why;
  if (!m.flush(why)) {
    m.loseLink(t_s, why);
    return m.heldOutput();
  }
  if (reset) {
    ++m.sum.resets;
    m.event(t_s, "reset");
    const long boots = m.sum.boot_count;
    if (!m.awaitHello(why)) {
      m.loseLink(t_s, "the image did not come back after the watchdog reset: " + why);
      return m.heldOutput();
    }
    if (m.sum.boot_count <= boots) {
      m.loseLink(t_s, "the image answered the reset request without rebooting");
      return m.heldOutput();
    }
    if (!m.resume(t_s, why)) {
      m.loseLink(t_s, why);
    }
    return m.heldOutput();
  }
  LinkFrame f;
  const Clock::time_point until = m.deadline();
  for (;;) {
    const LinkWait w = m.link->receive(f, until, m.opt.stop);
    if (w == LinkWait::kStopped) {
      return m.heldOutput();  // the run loop sees the stop and ends the run
    }
    if (w != LinkWait::kFrame) {
      m.loseLink(t_s, w == LinkWait::kTimeout ? "no COMMAND within " + std::to_string(m.opt.timeout_s) + " s" : m.gone());
      return m.heldOutput();
    }
    if (f.type == AUVLOS_LINK_HELLO) {
      // The image restarted by itself (a fault, its watchdog): set it up again.
      auvlos_link_unpack_hello(f.payload.data(), &m.hello);
      m.sum.boot_count = m.hello.boot_count;
      ++m.sum.resets;
      m.event(t_s, "unexpected_reset");
      if (!m.resume(t_s, why)) {
        m.loseLink(t_s, why);
      }
      return m.heldOutput();
    }
    if (f.type != AUVLOS_LINK_COMMAND) {
      continue;
    }
    auvlos_link_unpack_command(f.payload.data(), &m.counters_last);
    if (m.counters_last.tick == stamp) {
      break;  // this tick's (an older one's would be a stale answer)
    }
  }
  const auvlos_link_command_t c = m.counters_last;
  ++m.sum.ticks;
  const bool ran = c.nav_stamp != AUVLOS_LINK_NO_STAMP && c.status != static_cast<std::uint8_t>(Status::kNotInitialized);
  m.record.ran = ran;
  if (ran) {
    const auto used = std::find_if(m.delivered.begin(), m.delivered.end(),
                                   [&](const Impl::Delivered& d) { return d.stamp == c.nav_stamp; });
    if (used != m.delivered.end()) {
      const auto gap = static_cast<std::uint32_t>(m.have_image_tick ? k - m.last_image_tick : 1);
      m.shadow->tick(used->nav, gap);
      const CommandDistance d = m.shadow->distance(c);
      m.record.command_ulps = d.ulps;
      m.sum.command_max_diff_rudder_rad = std::max(m.sum.command_max_diff_rudder_rad, d.rudder_rad);
      m.sum.command_max_diff_stern_plane_rad = std::max(m.sum.command_max_diff_stern_plane_rad, d.stern_plane_rad);
      m.sum.command_max_diff_rpm = std::max(m.sum.command_max_diff_rpm, d.rpm);
      m.sum.command_rpm_ulps_max = std::max<long>(m.sum.command_rpm_ulps_max, clampLong(d.rpm_ulps));
      // The image never goes back to an older sample: keep this one and the newer ones.
      m.delivered.erase(m.delivered.begin(), used);
    } else {
      m.record.command_ulps = std::numeric_limits<std::int64_t>::max();  // it used a sample never sent whole
    }
    m.have_image_tick = true;
    m.last_image_tick = k;
    m.record.instructions = c.cost_instructions;
    m.record.over_budget = static_cast<double>(c.cost_instructions) > m.sum.budget_instructions;
    m.record.nav_age_ticks = k - static_cast<long>(c.nav_stamp);
    m.instructions_sum += c.cost_instructions;
    m.sum.instructions_max = std::max<long>(m.sum.instructions_max, c.cost_instructions);
    m.sum.instructions_min = m.instruction_ticks == 0 ? static_cast<long>(c.cost_instructions)
                                                      : std::min<long>(m.sum.instructions_min, c.cost_instructions);
    ++m.instruction_ticks;
    m.sum.over_budget_ticks += m.record.over_budget ? 1 : 0;
    m.sum.command_ulps_max = std::max<long>(m.sum.command_ulps_max, clampLong(m.record.command_ulps));
    if (m.record.over_budget) {
      m.log_tick = true;
    }
  }
  while (m.delivered.size() > 64) {
    m.delivered.pop_front();
  }
  if (!ran) {
    // The image answered without running its mission (not started, or the tick refused):
    // nothing to fly, the actuators keep their command.
    m.event(t_s, "not_running");
    return m.heldOutput();
  }
  if (!std::isfinite(c.rudder_rad) || !std::isfinite(c.stern_plane_rad) || !std::isfinite(c.rpm)) {
    // The core's outputs are finite by contract: an image that breaks it is refused tick by
    // tick, as an actuator node refuses a non-finite setpoint.
    m.event(t_s, "non_finite_command");
    return m.heldOutput();
  }
  MissionOutput<double> out = link::missionOutput(c);
  out.guidance.segment += m.segment_offset;
  if (stuck) {
    // The COMMAND is lost on the silent bus: the actuators hold the last command they got. The
    // rest is the image's own view of the tick (its navigation check, guidance, references),
    // which the host records although a vehicle's navigation side would not see it.
    ++m.sum.held_ticks;
    out.command = m.held ? m.held->command : auvlos::ActuatorCommand<double>{};
    return out;
  }
  ++m.sum.commands_applied;
  m.held = out;
  return out;
}

bool FirmwareTickSource::logTick() const { return impl_->log_tick; }
bool FirmwareTickSource::lost() const { return impl_->lost; }
const FirmwareTickRecord& FirmwareTickSource::lastRecord() const { return impl_->record; }
const std::string& FirmwareTickSource::lostReason() const { return impl_->lost_reason; }

FirmwareSummary FirmwareTickSource::summary() const {
  const Impl& m = *impl_;
  FirmwareSummary s = m.sum;
  s.instructions_mean = m.instruction_ticks > 0 ? m.instructions_sum / static_cast<double>(m.instruction_ticks) : std::nan("");
  s.crc_errors = static_cast<long>(m.counters_base.crc_errors) + m.counters_last.crc_errors;
  s.header_errors = static_cast<long>(m.counters_base.header_errors) + m.counters_last.header_errors;
  s.late_samples = static_cast<long>(m.counters_base.late_samples) + m.counters_last.late_samples;
  s.skipped_bytes = static_cast<long>(m.counters_base.skipped_bytes) + m.counters_last.skipped_bytes;
  return s;
}

std::vector<std::string> FirmwareTickSource::columns() {
  return {"fw_instructions", "fw_over_budget", "fw_command_ulps", "fw_nav_age_ticks", "link_event"};
}

std::string FirmwareTickSource::columnValues(const FirmwareTickRecord& r) {
  std::string s;
  s += r.ran ? std::to_string(r.instructions) : std::string();
  s += r.over_budget ? ",1" : ",0";
  s += ",";
  s += r.ran ? std::to_string(r.command_ulps) : std::string();
  s += ",";
  s += r.ran ? std::to_string(r.nav_age_ticks) : std::string();
  s += ",";
  s += r.event;
  return s;
}

}  // namespace auvlos::sim::fil
