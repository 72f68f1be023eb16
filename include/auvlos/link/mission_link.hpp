/// @file
/// The link frames (link.h) in terms of the core's types: mission parameters by id, the
/// navigation sample, the tick's result. Used by both sides of auvsim's firmware-in-the-loop
/// link (the host and the C++ firmware images), so a parameter, a sample or a command means
/// the same on each. Allocation-free, noexcept, float and double.
///
/// Reals travel as binary64: a float image receives T(value), the exact conversion the host's
/// float model of it makes too, and its results widen to binary64 without loss.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "auvlos/link/link.h"
#include "auvlos/mission/mission.hpp"
#include "auvlos/nav/nav_state.hpp"
#include "auvlos/status.hpp"

namespace auvlos::link {

/// What a receiver did with one parameter (PARAM_ACK).
enum class ParamResult : std::uint8_t {
  kTaken = AUVLOS_LINK_PARAM_TAKEN,       ///< stored
  kUnknown = AUVLOS_LINK_PARAM_UNKNOWN,   ///< no such id here
  kBadValue = AUVLOS_LINK_PARAM_BAD_VALUE,  ///< not representable (an enum out of range, a fraction)
};

/// Number of parameter ids (every field of MissionParams).
inline constexpr std::uint16_t kParamCount = AUVLOS_LINK_PARAM_COUNT;

namespace detail {

/// A whole number in [0, max], or false.
inline bool wholeIn(double value, double max) noexcept {
  return value >= 0.0 && value <= max && value == std::floor(value);
}

template <class T>
ParamResult setReal(T& field, double value) noexcept {
  static_assert(std::is_floating_point<T>::value, "auvlos: a REAL parameter must be float or double");
  field = static_cast<T>(value);
  return ParamResult::kTaken;
}

template <class E>
ParamResult setEnum(E& field, double value, E last) noexcept {
  using U = std::underlying_type_t<E>;
  if (!wholeIn(value, static_cast<double>(static_cast<U>(last)))) {
    return ParamResult::kBadValue;
  }
  field = static_cast<E>(static_cast<U>(value));
  return ParamResult::kTaken;
}

template <class I>
ParamResult setCount(I& field, double value) noexcept {
  static_assert(std::is_integral<I>::value, "auvlos: a COUNT parameter must be an integer");
  if (!wholeIn(value, static_cast<double>(std::numeric_limits<I>::max()))) {
    return ParamResult::kBadValue;
  }
  field = static_cast<I>(value);
  return ParamResult::kTaken;
}

template <class V>
double wire(const V& v) noexcept {
  if constexpr (std::is_enum<V>::value) {
    return static_cast<double>(static_cast<std::underlying_type_t<V>>(v));
  } else {
    return static_cast<double>(v);
  }
}

}  // namespace detail

// The kinds of link.h's parameter list, as setters of a MissionParams `p` from `value`.
#define AUVLOS_LINK_SET_REAL(member, last) detail::setReal(p.member, value)
#define AUVLOS_LINK_SET_ENUM(member, last) detail::setEnum(p.member, value, last)
#define AUVLOS_LINK_SET_COUNT(member, last) detail::setCount(p.member, value)
#define AUVLOS_LINK_SET_CASE(id, name, member, kind, last) \
  case id:                                                 \
    return AUVLOS_LINK_SET_##kind(member, last);
#define AUVLOS_LINK_GET_CASE(id, name, member, kind, last) \
  case id:                                                 \
    value = detail::wire(p.member);                        \
    return true;
#define AUVLOS_LINK_NAME_CASE(id, name, member, kind, last) \
  case id:                                                  \
    return #member;

/// Set parameter `id` of `p` from its wire value (enums and counts as whole numbers; reals as
/// T(value), range-checked later by the core's setParams).
template <class T>
ParamResult setParam(MissionParams<T>& p, std::uint16_t id, double value) noexcept {
  switch (id) {
    AUVLOS_LINK_PARAMS(AUVLOS_LINK_SET_CASE)
    default: return ParamResult::kUnknown;
  }
}

/// The wire value of parameter `id` of `p`. @return false for an unknown id
template <class T>
bool getParam(const MissionParams<T>& p, std::uint16_t id, double& value) noexcept {
  switch (id) {
    AUVLOS_LINK_PARAMS(AUVLOS_LINK_GET_CASE)
    default: return false;
  }
}

/// The parameter's path in MissionParams, e.g. "guidance.lookahead_h_m"; "unknown" otherwise.
inline const char* paramName(std::uint16_t id) noexcept {
  switch (id) {
    AUVLOS_LINK_PARAMS(AUVLOS_LINK_NAME_CASE)
    default: return "unknown";
  }
}

#undef AUVLOS_LINK_SET_REAL
#undef AUVLOS_LINK_SET_ENUM
#undef AUVLOS_LINK_SET_COUNT
#undef AUVLOS_LINK_SET_CASE
#undef AUVLOS_LINK_GET_CASE
#undef AUVLOS_LINK_NAME_CASE

/// A navigation sample for the wire.
template <class T>
auvlos_link_nav_t navFrame(const NavState<T>& n, std::uint32_t stamp) noexcept {
  auvlos_link_nav_t m{};
  m.stamp = stamp;
  m.north_m = static_cast<double>(n.pos_ned.x());
  m.east_m = static_cast<double>(n.pos_ned.y());
  m.down_m = static_cast<double>(n.pos_ned.z());
  m.roll_rad = static_cast<double>(n.roll_rad);
  m.pitch_rad = static_cast<double>(n.pitch_rad);
  m.heading_rad = static_cast<double>(n.heading_rad);
  m.surge_mps = static_cast<double>(n.surge_mps);
  m.sway_mps = static_cast<double>(n.sway_mps);
  m.pitch_rate_radps = static_cast<double>(n.pitch_rate_radps);
  m.yaw_rate_radps = static_cast<double>(n.yaw_rate_radps);
  return m;
}

/// The navigation sample of a NAV frame in the receiver's scalar.
template <class T>
NavState<T> navState(const auvlos_link_nav_t& m) noexcept {
  NavState<T> n;
  n.pos_ned = Vec3<T>(static_cast<T>(m.north_m), static_cast<T>(m.east_m), static_cast<T>(m.down_m));
  n.roll_rad = static_cast<T>(m.roll_rad);
  n.pitch_rad = static_cast<T>(m.pitch_rad);
  n.heading_rad = static_cast<T>(m.heading_rad);
  n.surge_mps = static_cast<T>(m.surge_mps);
  n.sway_mps = static_cast<T>(m.sway_mps);
  n.pitch_rate_radps = static_cast<T>(m.pitch_rate_radps);
  n.yaw_rate_radps = static_cast<T>(m.yaw_rate_radps);
  return n;
}

/// The COMMAND of one tick (the link counters are the caller's to fill).
template <class T>
auvlos_link_command_t commandFrame(const MissionOutput<T>& o, std::uint32_t tick, std::uint32_t nav_stamp,
                                   std::uint32_t cost_instructions) noexcept {
  const LosOutput<T>& g = o.guidance;
  const ActuatorCommand<T>& c = o.command;
  auvlos_link_command_t m{};
  m.tick = tick;
  m.nav_stamp = nav_stamp;
  m.cost_instructions = cost_instructions;
  m.status = static_cast<std::uint8_t>(o.status);
  m.nav_health = static_cast<std::uint8_t>(o.navigation.health);
  m.nav_action = static_cast<std::uint8_t>(o.navigation.action);
  m.flags = static_cast<std::uint8_t>((g.finished ? AUVLOS_LINK_CMD_FINISHED : 0u) |
                                      (g.switched ? AUVLOS_LINK_CMD_SWITCHED : 0u) |
                                      (g.track_error_exceeded ? AUVLOS_LINK_CMD_TRACK_ERROR_EXCEEDED : 0u) |
                                      (g.progress_stalled ? AUVLOS_LINK_CMD_PROGRESS_STALLED : 0u) |
                                      (c.rudder_saturated ? AUVLOS_LINK_CMD_RUDDER_SATURATED : 0u) |
                                      (c.stern_plane_saturated ? AUVLOS_LINK_CMD_STERN_PLANE_SATURATED : 0u) |
                                      (c.rpm_saturated ? AUVLOS_LINK_CMD_RPM_SATURATED : 0u));
  m.segment = static_cast<std::uint16_t>(g.segment);
  m.rudder_rad = static_cast<double>(c.rudder_rad);
  m.stern_plane_rad = static_cast<double>(c.stern_plane_rad);
  m.rpm = static_cast<double>(c.rpm);
  m.heading_ref_rad = static_cast<double>(o.reference.heading_rad);
  m.pitch_cmd_rad = static_cast<double>(c.pitch_cmd_rad);
  m.speed_ref_mps = static_cast<double>(o.reference.speed_mps);
  m.along_track_m = static_cast<double>(g.along_track_m);
  m.cross_track_m = static_cast<double>(g.cross_track_m);
  m.vertical_track_m = static_cast<double>(g.vertical_track_m);
  m.lyapunov_m2 = static_cast<double>(g.lyapunov);
  m.nav_fix_age_s = static_cast<double>(o.navigation.fix_age_s);
  return m;
}

/// A COMMAND as the Mission output it reports: commands, references, guidance errors, flags,
/// statuses. Fields a COMMAND does not carry (LOS internals, the sample the check fed) stay
/// at their defaults; an enum value beyond its type's range reads as the type's default.
inline MissionOutput<double> missionOutput(const auvlos_link_command_t& m) noexcept {
  MissionOutput<double> o;
  o.status = m.status <= static_cast<std::uint8_t>(Status::kFeatureNotBuilt) ? static_cast<Status>(m.status)
                                                                            : Status::kInvalidParameter;
  o.navigation.health = m.nav_health <= static_cast<std::uint8_t>(NavHealth::kJumpAccepted)
                            ? static_cast<NavHealth>(m.nav_health)
                            : NavHealth::kOk;
  o.navigation.action = m.nav_action <= static_cast<std::uint8_t>(NavAction::kHold)
                            ? static_cast<NavAction>(m.nav_action)
                            : NavAction::kUse;
  o.navigation.fix_age_s = m.nav_fix_age_s;
  o.navigation.status = o.status;
  o.source = PathSourceKind::kWaypoints;
  LosOutput<double>& g = o.guidance;
  g.segment = m.segment;
  g.heading_rad = m.heading_ref_rad;
  g.pitch_rad = m.pitch_cmd_rad;
  g.speed_mps = m.speed_ref_mps;
  g.along_track_m = m.along_track_m;
  g.cross_track_m = m.cross_track_m;
  g.vertical_track_m = m.vertical_track_m;
  g.lyapunov = m.lyapunov_m2;
  g.finished = (m.flags & AUVLOS_LINK_CMD_FINISHED) != 0u;
  g.switched = (m.flags & AUVLOS_LINK_CMD_SWITCHED) != 0u;
  g.track_error_exceeded = (m.flags & AUVLOS_LINK_CMD_TRACK_ERROR_EXCEEDED) != 0u;
  g.progress_stalled = (m.flags & AUVLOS_LINK_CMD_PROGRESS_STALLED) != 0u;
  g.status = o.status;
  o.reference.heading_rad = m.heading_ref_rad;
  o.reference.pitch_rad = m.pitch_cmd_rad;
  o.reference.speed_mps = m.speed_ref_mps;
  ActuatorCommand<double>& c = o.command;
  c.rudder_rad = m.rudder_rad;
  c.stern_plane_rad = m.stern_plane_rad;
  c.rpm = m.rpm;
  c.pitch_cmd_rad = m.pitch_cmd_rad;
  c.rudder_saturated = (m.flags & AUVLOS_LINK_CMD_RUDDER_SATURATED) != 0u;
  c.stern_plane_saturated = (m.flags & AUVLOS_LINK_CMD_STERN_PLANE_SATURATED) != 0u;
  c.rpm_saturated = (m.flags & AUVLOS_LINK_CMD_RPM_SATURATED) != 0u;
  c.status = o.status;
  return o;
}

}  // namespace auvlos::link
