// Fuzz target: the whole guidance-and-control tick, Mission<T, N>, for float and double,
// fed arbitrary parameters, waypoint paths, navigation samples and time steps.
//
// Input (decoded with FuzzInput, see fuzz_input.hpp): byte 0 picks the scalar (even: float,
// odd: double); then one parameter set and one path; then operations until the input ends:
//   op % 10 in {0,1,2}: one tick with a decoded navigation sample and dt
//   op % 10 == 3:       n ticks (n = next byte) flying the reduced vehicle, default dt
//   op % 10 == 4:       setParams(decoded)      op % 10 == 5: setPath(decoded)
//   op % 10 == 6:       reset()                 op % 10 == 7: one tick, vehicle state, decoded dt
//   op % 10 == 8:       setLine(decoded)        op % 10 == 9: setOrbit(decoded)
// A parameter set is every field of MissionParams: guidance (all four switching rules and the
// turn radius), controllers, navigation check, line and orbit fields.
// The defaults of a navigation sample are the state of a reduced vehicle
// (tests/autopilot/kinematic_vehicle.hpp) driven by the commands, so that inputs made mostly
// of default selectors fly the path, switch legs and finish.
//
// Invariants (each a trap):
//  - every field of every output is finite, and every status is a named Status value;
//  - a fresh output (kOk, kFinished) keeps |rudder|, |stern plane|, |rpm| and |theta_d| within
//    the limits of the parameters last ACCEPTED, heading in [-pi, pi], V_e >= 0, a valid leg;
//  - bad navigation or dt returns the previous output's command and changes nothing;
//  - a rejected setParams/setPath changes nothing: a shadow follower that receives only the
//    accepted calls must produce bit-identical outputs for the rest of the input. (After an
//    accepted setParams the shadow is made a copy of the follower rather than given the same
//    call: with the LQR heading law, Mission::setParams solves a Riccati equation.)
#include "fuzz_input.hpp"

#include <cmath>
#include <cstring>

#include "auvlos/mission/mission.hpp"
#include "autopilot/kinematic_vehicle.hpp"

namespace {

using auvlos::fuzz::FuzzInput;

constexpr std::size_t kCapacity = 8;    // waypoint capacity of the follower under test
constexpr int kMaxTicks = 2000;         // bound on the work of one input
template <class T>
constexpr T kDefaultDt = T(0.5);        // default tick [s]

template <class T>
void decodeReference(FuzzInput& in, typename auvlos::AngleReferenceModel<T>::Params& r) {
  r.natural_frequency_radps = in.scalar(r.natural_frequency_radps);
  r.damping_ratio = in.scalar(r.damping_ratio);
  r.rate_limit_radps = in.scalar(r.rate_limit_radps);
  r.accel_limit_radps2 = in.scalar(r.accel_limit_radps2);
}

template <class T>
void decodeAxis(FuzzInput& in, auvlos::LosAxisLaw<T>& a) {
  a.law = in.enumValue(a.law, 3);
  a.integral_gain = in.scalar(a.integral_gain);
  a.adaptive_gain = in.scalar(a.adaptive_gain);
  a.crab_bound_rad = in.scalar(a.crab_bound_rad);
}

/// Every field of both parameter structs, starting from the documented defaults.
template <class T>
auvlos::MissionParams<T> decodeParams(FuzzInput& in) {
  auvlos::MissionParams<T> p;
  auvlos::LosParams<T>& g = p.guidance;
  g.lookahead_h_m = in.scalar(g.lookahead_h_m);
  g.lookahead_v_m = in.scalar(g.lookahead_v_m);
  g.vertical_mode = in.enumValue(g.vertical_mode, 2);
  decodeAxis(in, g.horizontal);
  decodeAxis(in, g.vertical);
  g.max_pitch_rad = in.scalar(g.max_pitch_rad);
  g.switch_rule = in.enumValue(g.switch_rule, 4);
  g.switch_radius_m = in.scalar(g.switch_radius_m);
  g.default_speed_mps = in.scalar(g.default_speed_mps);
  g.divergence.max_track_error_m = in.scalar(g.divergence.max_track_error_m);
  g.divergence.track_error_time_s = in.scalar(g.divergence.track_error_time_s);
  g.divergence.min_progress_mps = in.scalar(g.divergence.min_progress_mps);
  g.divergence.progress_time_s = in.scalar(g.divergence.progress_time_s);

  auvlos::AutopilotParams<T>& c = p.control;
  c.heading_law = in.enumValue(c.heading_law, 2);
  auto& smc = c.heading_smc;
  smc.nomoto_gain_1ps = in.scalar(smc.nomoto_gain_1ps);
  smc.nomoto_time_constant_s = in.scalar(smc.nomoto_time_constant_s);
  smc.lambda_radps = in.scalar(smc.lambda_radps);
  smc.damping_gain = in.scalar(smc.damping_gain);
  smc.switching_gain_radps = in.scalar(smc.switching_gain_radps);
  smc.boundary_layer_radps = in.scalar(smc.boundary_layer_radps);
  smc.boundary_layer = in.enumValue(smc.boundary_layer, 2);
  smc.rudder_limit_rad = in.scalar(smc.rudder_limit_rad);
  decodeReference<T>(in, smc.reference);
  auto& lqr = c.heading_lqr;
  lqr.nomoto_gain_1ps = in.scalar(lqr.nomoto_gain_1ps);
  lqr.nomoto_time_constant_s = in.scalar(lqr.nomoto_time_constant_s);
  lqr.sample_time_s = in.scalar(lqr.sample_time_s);
  lqr.q_heading_per_rad2 = in.scalar(lqr.q_heading_per_rad2);
  lqr.q_rate_per_radps2 = in.scalar(lqr.q_rate_per_radps2);
  lqr.q_integral_per_rad2s2 = in.scalar(lqr.q_integral_per_rad2s2);
  lqr.r_rudder_per_rad2 = in.scalar(lqr.r_rudder_per_rad2);
  lqr.rudder_limit_rad = in.scalar(lqr.rudder_limit_rad);
  // The Riccati budget is an int the caller chooses, here within +-16 x 32768, so that one
  // input cannot spend minutes in one (documented, bounded) iteration.
  lqr.max_iterations = in.integer(lqr.max_iterations, 16);
  lqr.tolerance = in.scalar(lqr.tolerance);
  decodeReference<T>(in, lqr.reference);
  c.vertical = in.enumValue(c.vertical, 2);
  c.depth.look_ahead_m = in.scalar(c.depth.look_ahead_m);
  c.depth.max_pitch_rad = in.scalar(c.depth.max_pitch_rad);
  c.depth.integral_gain_1ps = in.scalar(c.depth.integral_gain_1ps);
  auto& q = c.pitch;
  q.pitch_gain_1ps = in.scalar(q.pitch_gain_1ps);
  q.pitch_time_constant_s = in.scalar(q.pitch_time_constant_s);
  q.restoring_1ps2 = in.scalar(q.restoring_1ps2);
  q.lambda_radps = in.scalar(q.lambda_radps);
  q.damping_gain = in.scalar(q.damping_gain);
  q.switching_gain_radps = in.scalar(q.switching_gain_radps);
  q.boundary_layer_radps = in.scalar(q.boundary_layer_radps);
  q.boundary_layer = in.enumValue(q.boundary_layer, 2);
  q.stern_plane_limit_rad = in.scalar(q.stern_plane_limit_rad);
  decodeReference<T>(in, q.reference);
  auto& u = c.speed;
  u.feedforward_slope_rpm_per_mps = in.scalar(u.feedforward_slope_rpm_per_mps);
  u.feedforward_offset_rpm = in.scalar(u.feedforward_offset_rpm);
  u.kp_rpm_per_mps = in.scalar(u.kp_rpm_per_mps);
  u.ki_rpm_per_m = in.scalar(u.ki_rpm_per_m);
  u.rpm_limit = in.scalar(u.rpm_limit);

  g.turn_radius_m = in.scalar(g.turn_radius_m);
  auvlos::NavMonitorParams<T>& n = p.navigation;
  n.max_speed_mps = in.scalar(n.max_speed_mps);
  n.jump_margin_m = in.scalar(n.jump_margin_m);
  n.still_tolerance_m = in.scalar(n.still_tolerance_m);
  n.min_moving_speed_mps = in.scalar(n.min_moving_speed_mps);
  n.stale_time_s = in.scalar(n.stale_time_s);
  n.confirm_samples = static_cast<std::uint16_t>(in.integer(n.confirm_samples, 1));
  p.line.approach_angle_rad = in.scalar(p.line.approach_angle_rad);
  p.line.gain_per_m = in.scalar(p.line.gain_per_m);
  p.line.vertical.lookahead_m = in.scalar(p.line.vertical.lookahead_m);
  p.line.vertical.max_pitch_rad = in.scalar(p.line.vertical.max_pitch_rad);
  p.orbit.gain = in.scalar(p.orbit.gain);
  p.orbit.vertical.lookahead_m = in.scalar(p.orbit.vertical.lookahead_m);
  p.orbit.vertical.max_pitch_rad = in.scalar(p.orbit.vertical.max_pitch_rad);
  return p;
}

/// A path of up to capacity + 2 points (the extra ones must be refused); default points form
/// a zig-zag descending lawnmower with 30 m legs.
template <class T>
auvlos::WaypointPath<T, kCapacity> decodePath(FuzzInput& in) {
  auvlos::WaypointPath<T, kCapacity> path;
  const std::uint8_t flags = in.byte();
  if ((flags & 1U) != 0) {
    (void)path.setMinSegmentLength(in.scalar(T(1)));
  }
  const std::size_t n = in.count(4, kCapacity + 2);
  for (std::size_t i = 0; i < n; ++i) {
    const T north = T(30) * T(i / 2 + i % 2);
    const T east = T(30) * T((i / 2) % 2);
    const T x = in.scalar(north);  // named locals: argument evaluation order is unspecified
    const T y = in.scalar(east);
    const T z = in.scalar(T(5) + T(2) * T(i));
    const auvlos::Vec3<T> pos(x, y, z);
    const std::uint8_t kind = in.byte();
    const auvlos::Status s = (kind & 1U) != 0 ? path.add(pos, in.scalar(T(1.5))) : path.add(pos);
    (void)s;  // refused points leave the path unchanged (its own contract, tested in tests/path)
  }
  return path;
}

bool namedStatus(auvlos::Status s) {
  return std::strcmp(auvlos::toString(s), "unknown") != 0;
}

template <class T>
bool outputFinite(const auvlos::MissionOutput<T>& o) {
  const auvlos::LosOutput<T>& g = o.guidance;
  return auvlos::allFinite(g.heading_rad, g.pitch_rad, g.speed_mps, g.path_azimuth_rad,
                           g.path_elevation_rad, g.along_track_m, g.cross_track_m,
                           g.vertical_track_m, g.along_track_fraction, g.lyapunov,
                           g.lyapunov_rate, g.beta_hat_rad, g.alpha_hat_rad, g.integral_h_s,
                           g.integral_v_s) &&
         auvlos::allFinite(o.reference.heading_rad, o.reference.pitch_rad, o.reference.depth_m,
                           o.reference.speed_mps) &&
         auvlos::allFinite(o.command.rudder_rad, o.command.stern_plane_rad, o.command.rpm,
                           o.command.pitch_cmd_rad);
}

template <class T>
bool sameCommand(const auvlos::ActuatorCommand<T>& a, const auvlos::ActuatorCommand<T>& b) {
  return a.rudder_rad == b.rudder_rad && a.stern_plane_rad == b.stern_plane_rad && a.rpm == b.rpm &&
         a.pitch_cmd_rad == b.pitch_cmd_rad && a.rudder_saturated == b.rudder_saturated &&
         a.stern_plane_saturated == b.stern_plane_saturated && a.rpm_saturated == b.rpm_saturated;
}

template <class T>
bool sameOutput(const auvlos::MissionOutput<T>& a, const auvlos::MissionOutput<T>& b) {
  const auvlos::LosOutput<T>& g = a.guidance;
  const auvlos::LosOutput<T>& h = b.guidance;
  return g.heading_rad == h.heading_rad && g.pitch_rad == h.pitch_rad && g.speed_mps == h.speed_mps &&
         g.segment == h.segment && g.path_azimuth_rad == h.path_azimuth_rad &&
         g.path_elevation_rad == h.path_elevation_rad && g.along_track_m == h.along_track_m &&
         g.cross_track_m == h.cross_track_m && g.vertical_track_m == h.vertical_track_m &&
         g.along_track_fraction == h.along_track_fraction && g.lyapunov == h.lyapunov &&
         g.lyapunov_rate == h.lyapunov_rate && g.beta_hat_rad == h.beta_hat_rad &&
         g.alpha_hat_rad == h.alpha_hat_rad && g.integral_h_s == h.integral_h_s &&
         g.integral_v_s == h.integral_v_s && g.switched == h.switched && g.finished == h.finished &&
         g.track_error_exceeded == h.track_error_exceeded && g.progress_stalled == h.progress_stalled &&
         g.status == h.status && a.reference.heading_rad == b.reference.heading_rad &&
         a.reference.pitch_rad == b.reference.pitch_rad && a.reference.depth_m == b.reference.depth_m &&
         a.reference.speed_mps == b.reference.speed_mps && sameCommand(a.command, b.command) &&
         a.command.status == b.command.status && a.status == b.status;
}

template <class T>
class TickFuzzer {
 public:
  explicit TickFuzzer(FuzzInput& in) : in_(in), follower_(pristine()), shadow_(pristine()) {}

  void run() {
    setParams(decodeParams<T>(in_));
    setPath(decodePath<T>(in_));
    while (!in_.empty() && ticks_ < kMaxTicks) {
      const std::uint8_t op = in_.byte() % 10U;
      switch (op) {
        case 0:
        case 1:
        case 2: {
          // Named locals: the order in which a call's arguments are evaluated is unspecified,
          // and the sample's bytes come before dt's.
          const auvlos::NavState<T> nav = decodeNav();
          const T dt_s = in_.scalar(kDefaultDt<T>);
          tick(nav, dt_s);
          break;
        }
        case 3:
          for (int n = in_.byte(); n > 0 && ticks_ < kMaxTicks; --n) {
            tick(vehicle_.nav, kDefaultDt<T>);
          }
          break;
        case 4: setParams(decodeParams<T>(in_)); break;
        case 5: setPath(decodePath<T>(in_)); break;
        case 6:
          follower_.reset();
          shadow_.reset();
          break;
        case 7: tick(vehicle_.nav, in_.scalar(kDefaultDt<T>)); break;
        case 8: setLine(); break;
        default: setOrbit(); break;
      }
    }
  }

 private:
  using Follower = auvlos::Mission<T, kCapacity>;

  /// A default-constructed follower, made once: construction solves the default LQR's
  /// Riccati equation (milliseconds), a copy costs nothing and starts from the same state.
  static const Follower& pristine() {
    static const Follower follower{};
    return follower;
  }

  auvlos::NavState<T> decodeNav() {
    auvlos::NavState<T> nav = vehicle_.nav;
    if ((in_.byte() & 1U) == 0) {
      return nav;  // one byte: the vehicle's own state
    }
    nav.pos_ned = auvlos::Vec3<T>(in_.scalar(nav.pos_ned.x()), in_.scalar(nav.pos_ned.y()),
                                  in_.scalar(nav.pos_ned.z()));
    nav.roll_rad = in_.scalar(nav.roll_rad);
    nav.pitch_rad = in_.scalar(nav.pitch_rad);
    nav.heading_rad = in_.scalar(nav.heading_rad);
    nav.surge_mps = in_.scalar(nav.surge_mps);
    nav.sway_mps = in_.scalar(nav.sway_mps);
    nav.pitch_rate_radps = in_.scalar(nav.pitch_rate_radps);
    nav.yaw_rate_radps = in_.scalar(nav.yaw_rate_radps);
    return nav;
  }

  void setParams(const auvlos::MissionParams<T>& p) {
    const auvlos::Status s = follower_.setParams(p);
    AUVLOS_FUZZ_CHECK(namedStatus(s));
    if (s == auvlos::Status::kOk) {
      shadow_ = follower_;  // the shadow was equal before, so it would have accepted p too
      accepted_ = p;
      configured_ = true;
    }
  }

  void setPath(const auvlos::WaypointPath<T, kCapacity>& path) {
    const auvlos::Status s = follower_.setPath(path);
    AUVLOS_FUZZ_CHECK(namedStatus(s));
    if (s == auvlos::Status::kOk) {
      AUVLOS_FUZZ_CHECK(shadow_.setPath(path) == auvlos::Status::kOk);  // cheap: replay it
      AUVLOS_FUZZ_CHECK(follower_.guidance().hasPath());
      vehicle_.nav = auvlos::NavState<T>{};
      vehicle_.nav.pos_ned = path.position(0);
      vehicle_.nav.surge_mps = T(1.3);
    }
  }

  /// A straight-line field mission: origin (default 0, 0, 10), course (0.3 rad), length (200 m).
  void setLine() {
    const T x = in_.scalar(T(0));
    const T y = in_.scalar(T(0));
    const T z = in_.scalar(T(10));
    const T course = in_.scalar(T(0.3));
    const T length = in_.scalar(T(200));
    const auvlos::Replan replan = in_.enumValue(auvlos::Replan::kKeepControl, 2);
    const auvlos::Vec3<T> origin(x, y, z);
    const auvlos::Status s = follower_.setLine(origin, course, length, replan);
    AUVLOS_FUZZ_CHECK(namedStatus(s));
    if (s == auvlos::Status::kOk) {
      AUVLOS_FUZZ_CHECK(shadow_.setLine(origin, course, length, replan) == auvlos::Status::kOk);
      AUVLOS_FUZZ_CHECK(follower_.source() == auvlos::PathSourceKind::kLineField);
    }
  }

  /// An orbit field mission: centre (default 50, 0, 10), radius (30 m), direction (a byte:
  /// 0 clockwise, 1..127 by parity, others passed through as an out-of-range value), length.
  void setOrbit() {
    const T x = in_.scalar(T(50));
    const T y = in_.scalar(T(0));
    const T z = in_.scalar(T(10));
    const T radius = in_.scalar(T(30));
    const std::uint8_t d = in_.byte();
    const auto direction = d == 0 || (d < 128 && d % 2 == 1)
                               ? auvlos::OrbitDirection::kClockwise
                               : (d < 128 ? auvlos::OrbitDirection::kCounterClockwise
                                          : static_cast<auvlos::OrbitDirection>(static_cast<std::int8_t>(d)));
    const T length = in_.scalar(T(300));
    const auvlos::Replan replan = in_.enumValue(auvlos::Replan::kKeepControl, 2);
    const auvlos::Vec3<T> centre(x, y, z);
    const auvlos::Status s = follower_.setOrbit(centre, radius, direction, length, replan);
    AUVLOS_FUZZ_CHECK(namedStatus(s));
    if (s == auvlos::Status::kOk) {
      AUVLOS_FUZZ_CHECK(shadow_.setOrbit(centre, radius, direction, length, replan) == auvlos::Status::kOk);
      AUVLOS_FUZZ_CHECK(follower_.source() == auvlos::PathSourceKind::kOrbitField);
    }
  }

  void tick(const auvlos::NavState<T>& nav, T dt_s) {
    ++ticks_;
    const auvlos::MissionOutput<T> before = follower_.lastOutput();
    const auvlos::MissionOutput<T> out = follower_.update(nav, dt_s);
    const auvlos::MissionOutput<T> shadow_out = shadow_.update(nav, dt_s);

    AUVLOS_FUZZ_CHECK(namedStatus(out.status) && namedStatus(out.guidance.status) &&
                      namedStatus(out.command.status));
    AUVLOS_FUZZ_CHECK(outputFinite(out));
    AUVLOS_FUZZ_CHECK(sameOutput(out, shadow_out));

    const bool bad_input = !auvlos::isFinite(nav) || !auvlos::isFinite(dt_s) || !(dt_s > T(0));
    if (bad_input) {
      AUVLOS_FUZZ_CHECK(!auvlos::isValid(out.status));
      AUVLOS_FUZZ_CHECK(sameCommand(out.command, before.command));
      AUVLOS_FUZZ_CHECK(sameOutput(follower_.lastOutput(), before));
    }
    if (auvlos::isValid(out.status)) {
      checkFresh(out);
    }
    fly(out, dt_s);
  }

  /// Limits of the accepted parameters on a fresh output.
  void checkFresh(const auvlos::MissionOutput<T>& out) const {
    AUVLOS_FUZZ_CHECK(configured_);
    const auvlos::AutopilotParams<T>& c = accepted_.control;
    const T rudder_limit = c.heading_law == auvlos::HeadingLaw::kLqr ? c.heading_lqr.rudder_limit_rad
                                                                      : c.heading_smc.rudder_limit_rad;
    using std::abs;
    AUVLOS_FUZZ_CHECK(abs(out.command.rudder_rad) <= rudder_limit);
    AUVLOS_FUZZ_CHECK(abs(out.command.stern_plane_rad) <= c.pitch.stern_plane_limit_rad);
    AUVLOS_FUZZ_CHECK(abs(out.command.rpm) <= c.speed.rpm_limit);
    // The pitch limit of the path source that flew this tick.
    const auvlos::PathSourceKind source = follower_.source();
    const T guidance_pitch_limit = source == auvlos::PathSourceKind::kLineField ? accepted_.line.vertical.max_pitch_rad
                                   : source == auvlos::PathSourceKind::kOrbitField
                                       ? accepted_.orbit.vertical.max_pitch_rad
                                       : accepted_.guidance.max_pitch_rad;
    AUVLOS_FUZZ_CHECK(abs(out.guidance.pitch_rad) <= guidance_pitch_limit);
    const T pitch_cmd_limit =
        c.vertical == auvlos::VerticalControl::kDepth ? c.depth.max_pitch_rad : guidance_pitch_limit;
    AUVLOS_FUZZ_CHECK(abs(out.command.pitch_cmd_rad) <= pitch_cmd_limit);
    AUVLOS_FUZZ_CHECK(abs(out.guidance.heading_rad) <= auvlos::kPi<T>);
    AUVLOS_FUZZ_CHECK(out.guidance.lyapunov >= T(0));
    AUVLOS_FUZZ_CHECK(out.source == source);
    if (source == auvlos::PathSourceKind::kWaypoints) {
      AUVLOS_FUZZ_CHECK(out.guidance.segment + 1 < follower_.guidance().path().size());
    } else {
      AUVLOS_FUZZ_CHECK(out.guidance.segment == 0 && out.guidance.along_track_m >= T(0));
    }
    AUVLOS_FUZZ_CHECK(out.status == (out.guidance.finished ? auvlos::Status::kFinished : auvlos::Status::kOk));
  }

  /// Move the reduced vehicle with the commands; restart it at the path's start if it blew up.
  void fly(const auvlos::MissionOutput<T>& out, T dt_s) {
    const T dt = auvlos::isFinite(dt_s) && dt_s > T(0) && dt_s < T(1) ? dt_s : kDefaultDt<T>;
    vehicle_.step(out.command, dt, 2);
    if (!auvlos::isFinite(vehicle_.nav) || vehicle_.nav.pos_ned.norm() > T(1e6)) {
      vehicle_.nav = auvlos::NavState<T>{};
      if (follower_.guidance().hasPath()) {
        vehicle_.nav.pos_ned = follower_.guidance().path().position(0);
      }
    }
  }

  FuzzInput& in_;
  Follower follower_;                           // receives every call
  Follower shadow_;                             // receives only the calls the follower accepted
  auvlos::MissionParams<T> accepted_{};    // parameters last accepted
  bool configured_{false};                      // setParams has succeeded once
  test_vehicle::Vehicle<T> vehicle_{};          // default navigation source
  int ticks_{0};                                // ticks of this input
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  if ((in.byte() & 1U) == 0) {
    TickFuzzer<float>(in).run();
  } else {
    TickFuzzer<double>(in).run();
  }
  return 0;
}
