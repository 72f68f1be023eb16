// The auvlos C API (include/auvlos/auvlos.h) over the C++ core's Mission. Built as the
// static library auvlos::c for the host and both firmware targets, with -fno-exceptions
// -fno-rtti: no heap, no global mutable state, no C++ runtime symbols.
#include "auvlos/auvlos.h"

#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "auvlos/mission/mission.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/status.hpp"

namespace {

using Real = auvlos_real_t;
constexpr std::size_t kCapacity = AUVLOS_MAX_WAYPOINTS;
using Mission = auvlos::Mission<Real, kCapacity>;
using Params = auvlos::MissionParams<Real>;
using Path = auvlos::WaypointPath<Real, kCapacity>;

constexpr std::uint32_t kMagic = 0x61764331u;  // marks a state prepared by auvlos_init

/// What lives inside an auvlos_state_t.
struct CState {
  std::uint32_t magic{kMagic};  ///< kMagic once initialised
  Mission mission{};            ///< the guidance-and-control tick
  Path pending{};               ///< waypoints added since the last clear [m], [m/s]
};

static_assert(sizeof(CState) <= sizeof(auvlos_state_t), "auvlos: raise AUVLOS_STATE_SIZE");
static_assert(alignof(CState) <= alignof(auvlos_state_t), "auvlos: auvlos_state_t under-aligned");
static_assert(std::is_same<Real, float>::value || std::is_same<Real, double>::value,
              "auvlos: auvlos_real_t must be float or double");

// The C status codes are the C++ Status values, one to one.
#define AUVLOS_SAME_STATUS(c, cpp) \
  static_assert(static_cast<int>(c) == static_cast<int>(auvlos::Status::cpp), "auvlos: " #c)
AUVLOS_SAME_STATUS(AUVLOS_OK, kOk);
AUVLOS_SAME_STATUS(AUVLOS_NON_FINITE_INPUT, kNonFiniteInput);
AUVLOS_SAME_STATUS(AUVLOS_INVALID_PARAMETER, kInvalidParameter);
AUVLOS_SAME_STATUS(AUVLOS_DEGENERATE_SEGMENT, kDegenerateSegment);
AUVLOS_SAME_STATUS(AUVLOS_CAPACITY_EXCEEDED, kCapacityExceeded);
AUVLOS_SAME_STATUS(AUVLOS_PATH_TOO_SHORT, kPathTooShort);
AUVLOS_SAME_STATUS(AUVLOS_FINISHED, kFinished);
AUVLOS_SAME_STATUS(AUVLOS_LOCAL_MINIMUM, kLocalMinimum);
AUVLOS_SAME_STATUS(AUVLOS_NO_PROGRESS, kNoProgress);
AUVLOS_SAME_STATUS(AUVLOS_NOT_CONVERGED, kNotConverged);
AUVLOS_SAME_STATUS(AUVLOS_NOT_INITIALIZED, kNotInitialized);
AUVLOS_SAME_STATUS(AUVLOS_INDEX_OUT_OF_RANGE, kIndexOutOfRange);
AUVLOS_SAME_STATUS(AUVLOS_FEATURE_NOT_BUILT, kFeatureNotBuilt);
#undef AUVLOS_SAME_STATUS

// The C enums are the C++ enumerators, one to one.
static_assert(AUVLOS_LOS_ADAPTIVE == static_cast<int>(auvlos::LosLaw::kAdaptive), "auvlos: LosLaw");
static_assert(AUVLOS_VERTICAL_DECOUPLED == static_cast<int>(auvlos::VerticalMode::kDecoupled), "auvlos");
static_assert(AUVLOS_SWITCH_ACCEPTANCE_SPHERE == static_cast<int>(auvlos::SwitchRule::kAcceptanceSphere),
              "auvlos: SwitchRule");
static_assert(AUVLOS_SWITCH_WHEEL_OVER == static_cast<int>(auvlos::SwitchRule::kWheelOver), "auvlos: SwitchRule");
static_assert(AUVLOS_HEADING_LQR == static_cast<int>(auvlos::HeadingLaw::kLqr), "auvlos: HeadingLaw");
static_assert(AUVLOS_VERTICAL_CONTROL_DEPTH == static_cast<int>(auvlos::VerticalControl::kDepth),
              "auvlos: VerticalControl");
static_assert(AUVLOS_NAV_JUMP_ACCEPTED == static_cast<int>(auvlos::NavHealth::kJumpAccepted), "auvlos: NavHealth");
static_assert(AUVLOS_NAV_HOLD == static_cast<int>(auvlos::NavAction::kHold), "auvlos: NavAction");

auvlos_status_t toC(auvlos::Status s) noexcept { return static_cast<auvlos_status_t>(s); }

/// The state behind `state`, or nullptr when it is NULL or was not initialised.
CState* stateOf(auvlos_state_t* state) noexcept {
  if (state == nullptr) {
    return nullptr;
  }
  std::uint32_t magic = 0;
  std::memcpy(&magic, state->bytes, sizeof magic);
  return magic == kMagic ? std::launder(reinterpret_cast<CState*>(state->bytes)) : nullptr;
}

/// Calls f(c_field, cpp_field) for every real-valued parameter the C API exposes: the one
/// list that both directions (defaults out, parameters in) use.
template <class C, class F>
void forEachReal(C& c, Params& p, F&& f) noexcept {
  auto& g = p.guidance;
  auto& a = p.control;
  f(c.lookahead_h_m, g.lookahead_h_m);
  f(c.lookahead_v_m, g.lookahead_v_m);
  f(c.integral_gain_h_mps, g.horizontal.integral_gain);
  f(c.integral_gain_v_mps, g.vertical.integral_gain);
  f(c.adaptive_gain_h, g.horizontal.adaptive_gain);
  f(c.adaptive_gain_v, g.vertical.adaptive_gain);
  f(c.crab_bound_h_rad, g.horizontal.crab_bound_rad);
  f(c.crab_bound_v_rad, g.vertical.crab_bound_rad);
  f(c.max_pitch_rad, g.max_pitch_rad);
  f(c.switch_radius_m, g.switch_radius_m);
  f(c.turn_radius_m, g.turn_radius_m);
  f(c.default_speed_mps, g.default_speed_mps);
  f(c.max_track_error_m, g.divergence.max_track_error_m);
  f(c.track_error_time_s, g.divergence.track_error_time_s);
  f(c.min_progress_mps, g.divergence.min_progress_mps);
  f(c.progress_time_s, g.divergence.progress_time_s);
  f(c.approach_time_s, g.divergence.approach_time_s);
  f(c.transient_time_s, g.divergence.transient_time_s);
  f(c.heading_nomoto_gain_1ps, a.heading_smc.nomoto_gain_1ps);
  f(c.heading_nomoto_time_constant_s, a.heading_smc.nomoto_time_constant_s);
  f(c.heading_lambda_radps, a.heading_smc.lambda_radps);
  f(c.heading_damping_gain, a.heading_smc.damping_gain);
  f(c.heading_switching_gain_radps, a.heading_smc.switching_gain_radps);
  f(c.heading_boundary_layer_radps, a.heading_smc.boundary_layer_radps);
  f(c.heading_ref_frequency_radps, a.heading_smc.reference.natural_frequency_radps);
  f(c.heading_ref_rate_limit_radps, a.heading_smc.reference.rate_limit_radps);
  f(c.rudder_limit_rad, a.heading_smc.rudder_limit_rad);
  f(c.lqr_sample_time_s, a.heading_lqr.sample_time_s);
  f(c.lqr_q_heading, a.heading_lqr.q_heading_per_rad2);
  f(c.lqr_q_rate, a.heading_lqr.q_rate_per_radps2);
  f(c.lqr_q_integral, a.heading_lqr.q_integral_per_rad2s2);
  f(c.lqr_r_rudder, a.heading_lqr.r_rudder_per_rad2);
  f(c.pitch_gain_1ps, a.pitch.pitch_gain_1ps);
  f(c.pitch_time_constant_s, a.pitch.pitch_time_constant_s);
  f(c.pitch_restoring_1ps2, a.pitch.restoring_1ps2);
  f(c.pitch_lambda_radps, a.pitch.lambda_radps);
  f(c.pitch_damping_gain, a.pitch.damping_gain);
  f(c.pitch_switching_gain_radps, a.pitch.switching_gain_radps);
  f(c.pitch_boundary_layer_radps, a.pitch.boundary_layer_radps);
  f(c.stern_plane_limit_rad, a.pitch.stern_plane_limit_rad);
  f(c.depth_look_ahead_m, a.depth.look_ahead_m);
  f(c.depth_max_pitch_rad, a.depth.max_pitch_rad);
  f(c.depth_integral_gain_1ps, a.depth.integral_gain_1ps);
  f(c.speed_ff_slope_rpm_per_mps, a.speed.feedforward_slope_rpm_per_mps);
  f(c.speed_ff_offset_rpm, a.speed.feedforward_offset_rpm);
  f(c.speed_kp_rpm_per_mps, a.speed.kp_rpm_per_mps);
  f(c.speed_ki_rpm_per_m, a.speed.ki_rpm_per_m);
  f(c.rpm_limit, a.speed.rpm_limit);
  auto& n = p.navigation;
  f(c.nav_max_speed_mps, n.max_speed_mps);
  f(c.nav_jump_margin_m, n.jump_margin_m);
  f(c.nav_still_tolerance_m, n.still_tolerance_m);
  f(c.nav_min_moving_speed_mps, n.min_moving_speed_mps);
  f(c.nav_stale_time_s, n.stale_time_s);
  f(c.line_approach_angle_rad, p.line.approach_angle_rad);
  f(c.line_gain_per_m, p.line.gain_per_m);
  f(c.orbit_gain, p.orbit.gain);
  f(c.field_lookahead_v_m, p.line.vertical.lookahead_m);
  f(c.field_max_pitch_rad, p.line.vertical.max_pitch_rad);
}

/// The integer a C caller stored in an enum object. C lets that be any int; reading an
/// out-of-range value through the C++ enum type is undefined, so the object's bytes are read
/// as its underlying integer instead.
template <class CEnum>
long long rawEnumValue(const CEnum& object) noexcept {
  std::underlying_type_t<CEnum> raw{};
  static_assert(sizeof raw == sizeof object, "C enum and its underlying integer differ in size");
  std::memcpy(&raw, &object, sizeof raw);
  return static_cast<long long>(raw);
}

/// A C enum value as the C++ enum, or false when it names no enumerator up to `last`.
template <class E, class CEnum>
bool toEnum(const CEnum& field, E last, E& out) noexcept {
  const long long v = rawEnumValue(field);
  if (v < 0 || v > static_cast<long long>(last)) {
    return false;
  }
  out = static_cast<E>(v);
  return true;
}

/// The C++ parameters of a C parameter set; false when an enum or flag is out of range.
bool toCpp(const auvlos_params_t& c, Params& p) noexcept {
  forEachReal(c, p, [](const Real& from, Real& to) noexcept { to = from; });
  auto& g = p.guidance;
  auto& a = p.control;
  const bool enums_ok = toEnum(c.horizontal_law, auvlos::LosLaw::kAdaptive, g.horizontal.law) &&
                        toEnum(c.vertical_law, auvlos::LosLaw::kAdaptive, g.vertical.law) &&
                        toEnum(c.vertical_mode, auvlos::VerticalMode::kDecoupled, g.vertical_mode) &&
                        toEnum(c.switch_rule, auvlos::SwitchRule::kAcceptanceSphere, g.switch_rule) &&
                        toEnum(c.heading_law, auvlos::HeadingLaw::kLqr, a.heading_law) &&
                        toEnum(c.vertical_control, auvlos::VerticalControl::kDepth, a.vertical);
  if (!enums_ok || (c.smc_tanh_boundary_layer != 0 && c.smc_tanh_boundary_layer != 1)) {
    return false;
  }
  if (c.nav_confirm_samples < 1 || c.nav_confirm_samples > 65535) {
    return false;
  }
  p.navigation.confirm_samples = static_cast<std::uint16_t>(c.nav_confirm_samples);
  p.orbit.vertical = p.line.vertical;  // one depth LOS for both fields
  const auvlos::BoundaryLayer layer =
      c.smc_tanh_boundary_layer == 1 ? auvlos::BoundaryLayer::kTanh : auvlos::BoundaryLayer::kSat;
  a.heading_smc.boundary_layer = layer;
  a.pitch.boundary_layer = layer;
  // Shared fields: the Nomoto model and the rudder limit serve both heading laws.
  a.heading_lqr.nomoto_gain_1ps = a.heading_smc.nomoto_gain_1ps;
  a.heading_lqr.nomoto_time_constant_s = a.heading_smc.nomoto_time_constant_s;
  a.heading_lqr.rudder_limit_rad = a.heading_smc.rudder_limit_rad;
  a.heading_lqr.reference = a.heading_smc.reference;
  return true;
}

void toC(const auvlos::MissionOutput<Real>& o, auvlos_output_t& out) noexcept {
  const auvlos::LosOutput<Real>& g = o.guidance;
  const auvlos::ActuatorCommand<Real>& c = o.command;
  out.heading_cmd_rad = g.heading_rad;
  out.los_pitch_cmd_rad = g.pitch_rad;
  out.pitch_cmd_rad = c.pitch_cmd_rad;
  out.depth_cmd_m = o.reference.depth_m;
  out.speed_cmd_mps = g.speed_mps;
  out.rudder_rad = c.rudder_rad;
  out.stern_plane_rad = c.stern_plane_rad;
  out.propeller_rpm = c.rpm;
  out.along_track_m = g.along_track_m;
  out.cross_track_m = g.cross_track_m;
  out.vertical_track_m = g.vertical_track_m;
  out.lyapunov_m2 = g.lyapunov;
  out.lyapunov_rate_m2ps = g.lyapunov_rate;
  out.segment = static_cast<std::uint32_t>(g.segment);
  out.switched = g.switched ? 1u : 0u;
  out.finished = g.finished ? 1u : 0u;
  out.diverged = (g.track_error_exceeded || g.progress_stalled) ? 1u : 0u;
  out.saturated = static_cast<std::uint8_t>((c.rudder_saturated ? 1u : 0u) |
                                            (c.stern_plane_saturated ? 2u : 0u) |
                                            (c.rpm_saturated ? 4u : 0u));
  out.status = toC(o.status);
  out.nav_health = static_cast<auvlos_nav_health_t>(o.navigation.health);
  out.nav_action = static_cast<auvlos_nav_action_t>(o.navigation.action);
  out.nav_fix_age_s = o.navigation.fix_age_s;
}

}  // namespace

extern "C" {

auvlos_status_t auvlos_init_checked(auvlos_state_t* state, size_t state_size, size_t real_size) {
  if (state == nullptr || state_size != sizeof(auvlos_state_t) || real_size != sizeof(Real)) {
    return AUVLOS_INVALID_PARAMETER;
  }
  void* const storage = state->bytes;
  CState* self = new (storage) CState();
  return toC(self->mission.setParams(Params{}));
}

void auvlos_default_params(auvlos_params_t* params) {
  if (params == nullptr) {
    return;
  }
  Params p{};
  forEachReal(*params, p, [](Real& to, const Real& from) noexcept { to = from; });
  params->horizontal_law = static_cast<auvlos_los_law_t>(p.guidance.horizontal.law);
  params->vertical_law = static_cast<auvlos_los_law_t>(p.guidance.vertical.law);
  params->vertical_mode = static_cast<auvlos_vertical_mode_t>(p.guidance.vertical_mode);
  params->switch_rule = static_cast<auvlos_switch_rule_t>(p.guidance.switch_rule);
  params->heading_law = static_cast<auvlos_heading_law_t>(p.control.heading_law);
  params->vertical_control = static_cast<auvlos_vertical_control_t>(p.control.vertical);
  params->smc_tanh_boundary_layer = p.control.heading_smc.boundary_layer == auvlos::BoundaryLayer::kTanh ? 1 : 0;
  params->nav_confirm_samples = p.navigation.confirm_samples;
}

auvlos_status_t auvlos_set_params(auvlos_state_t* state, const auvlos_params_t* params) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    return state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
  }
  Params p{};
  if (params == nullptr || !toCpp(*params, p)) {
    return AUVLOS_INVALID_PARAMETER;
  }
  return toC(self->mission.setParams(p));
}

auvlos_status_t auvlos_clear_waypoints(auvlos_state_t* state) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    return state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
  }
  self->pending.clear();
  return AUVLOS_OK;
}

auvlos_status_t auvlos_add_waypoint(auvlos_state_t* state, auvlos_real_t north_m,
                                    auvlos_real_t east_m, auvlos_real_t down_m,
                                    auvlos_real_t speed_mps) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    return state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
  }
  const auvlos::Vec3<Real> pos_ned(north_m, east_m, down_m);
  return toC(speed_mps == Real(0) ? self->pending.add(pos_ned) : self->pending.add(pos_ned, speed_mps));
}

auvlos_status_t auvlos_start(auvlos_state_t* state) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    return state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
  }
  return toC(self->mission.setPath(self->pending));
}

auvlos_status_t auvlos_start_line(auvlos_state_t* state, auvlos_real_t north_m, auvlos_real_t east_m,
                                  auvlos_real_t down_m, auvlos_real_t course_rad, auvlos_real_t length_m) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    return state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
  }
  return toC(self->mission.setLine(auvlos::Vec3<Real>(north_m, east_m, down_m), course_rad, length_m));
}

auvlos_status_t auvlos_start_orbit(auvlos_state_t* state, auvlos_real_t north_m, auvlos_real_t east_m,
                                   auvlos_real_t down_m, auvlos_real_t radius_m, int32_t clockwise,
                                   auvlos_real_t length_m) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    return state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
  }
  if (clockwise != 0 && clockwise != 1) {
    return AUVLOS_INVALID_PARAMETER;
  }
  const auvlos::OrbitDirection direction =
      clockwise == 1 ? auvlos::OrbitDirection::kClockwise : auvlos::OrbitDirection::kCounterClockwise;
  return toC(self->mission.setOrbit(auvlos::Vec3<Real>(north_m, east_m, down_m), radius_m, direction, length_m));
}

auvlos_status_t auvlos_step(auvlos_state_t* state, const auvlos_nav_t* nav, auvlos_real_t dt_s,
                            auvlos_output_t* out) {
  CState* self = stateOf(state);
  if (self == nullptr) {
    const auvlos_status_t s = state == nullptr ? AUVLOS_INVALID_PARAMETER : AUVLOS_NOT_INITIALIZED;
    if (out != nullptr) {
      std::memset(out, 0, sizeof *out);
      out->status = s;
    }
    return s;
  }
  auvlos::MissionOutput<Real> result;
  if (nav == nullptr) {
    result = self->mission.lastOutput();
    result.status = auvlos::Status::kInvalidParameter;
    result.guidance.switched = false;
  } else {
    auvlos::NavState<Real> n;
    n.pos_ned = auvlos::Vec3<Real>(nav->north_m, nav->east_m, nav->down_m);
    n.roll_rad = nav->roll_rad;
    n.pitch_rad = nav->pitch_rad;
    n.heading_rad = nav->heading_rad;
    n.surge_mps = nav->surge_mps;
    n.pitch_rate_radps = nav->pitch_rate_radps;
    n.yaw_rate_radps = nav->yaw_rate_radps;
    n.sway_mps = nav->sway_mps;
    result = self->mission.update(n, dt_s);
  }
  if (out != nullptr) {
    toC(result, *out);
  }
  return toC(result.status);
}

const char* auvlos_status_string(auvlos_status_t status) {
  auvlos::Status s{};
  return toEnum(status, auvlos::Status::kFeatureNotBuilt, s) ? auvlos::toString(s) : "unknown";
}

}  // extern "C"
