/// @file
/// The guidance-and-control tick of the auvlos firmware images, in ONE place: the example
/// image, the semihosting test image and the host table program all run this code, so the
/// host-vs-target comparison and the size, stack and instruction figures are of what flies.
///
/// Pipeline of one tick at the fixed period dt (design.md, "Data flow"): navigation sample
/// -> LosGuidance (waypoint switching, path-frame errors, psi_d, theta_d, u_d, V_e) ->
/// HeadingSmc (rudder), PitchSmc (stern plane), SpeedController (propeller) -> saturated
/// actuator commands. A non-finite sample or a stage that reports bad input holds the last
/// command, with that status.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auvlos/control/heading_smc.hpp"
#include "auvlos/control/pitch_smc.hpp"
#include "auvlos/control/speed_controller.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos::firmware {

/// Waypoint capacity of the firmware mission.
inline constexpr std::size_t kMissionCapacity = 8;

template <class T>
using Mission = WaypointPath<T, kMissionCapacity>;

/// One navigation sample, as the vehicle's navigation filter delivers it.
template <class T>
struct NavSample {
  Vec3<T> pos_ned{Vec3<T>::Zero()};  ///< position in NED [m]
  T roll_rad{T(0)};                  ///< phi [rad]
  T pitch_rad{T(0)};                 ///< theta, > 0 nose up [rad]
  T yaw_rad{T(0)};                   ///< psi, 0 = north, > 0 clockwise [rad]
  T surge_mps{T(0)};                 ///< u, body x velocity [m/s]
  T pitch_rate_radps{T(0)};          ///< q [rad/s]
  T yaw_rate_radps{T(0)};            ///< r [rad/s]
};

/// LOS settings of the firmware loop: 8 m look-ahead on both axes, pitch commands within
/// 0.35 rad (20 deg); the rest are the LosParams defaults.
template <class T>
LosParams<T> firmwareLosParams() noexcept {
  LosParams<T> p;
  p.lookahead_h_m = T(8);
  p.lookahead_v_m = T(8);
  p.max_pitch_rad = T(0.35);
  return p;
}

/// Parameters of the loop: the fixed period and those of each stage.
template <class T>
struct GncParams {
  T period_s{T(0.1)};                                ///< control period dt, > 0 [s] (10 Hz)
  LosParams<T> los{firmwareLosParams<T>()};          ///< guidance
  typename HeadingSmc<T>::Params heading{};          ///< heading autopilot (rudder)
  typename PitchSmc<T>::Params pitch{};              ///< pitch autopilot (stern plane)
  typename SpeedController<T>::Params speed{};       ///< propeller
};

/// What one tick commands, plus the guidance diagnostics a log wants.
template <class T>
struct GncOutput {
  T rudder_rad{T(0)};           ///< rudder command delta_r [rad]
  T stern_plane_rad{T(0)};      ///< stern-plane command delta_s [rad]
  T propeller_rpm{T(0)};        ///< propeller command n [rpm]
  T heading_cmd_rad{T(0)};      ///< psi_d [rad]
  T pitch_cmd_rad{T(0)};        ///< theta_d [rad]
  T cross_track_m{T(0)};        ///< y_e, > 0 starboard of the path [m]
  T vertical_track_m{T(0)};     ///< z_e, > 0 below the path [m]
  T lyapunov{T(0)};             ///< V_e = (y_e^2 + z_e^2) / 2 [m^2]
  std::uint8_t segment{0};      ///< index k of the active segment w_k -> w_{k+1}
  Status status{Status::kNotInitialized};  ///< outcome of this tick
};

/// The fixed-rate guidance-and-control loop: set parameters and mission once, then call
/// tick() every period. No heap, no exceptions, no global state; copyable.
template <class T>
class GncLoop {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  /// Validate and take all parameters, all or nothing.
  /// @return kOk, or the first stage's kInvalidParameter / kNonFiniteInput (nothing changed)
  [[nodiscard]] Status setParams(const GncParams<T>& params) noexcept {
    if (!isFinite(params.period_s) || !(params.period_s > T(0))) {
      return Status::kInvalidParameter;
    }
    // Validate everything before changing anything; the controllers are small enough to
    // try on copies, the guidance (with its path) is checked by its pure validator.
    const T shortest = guidance_.hasPath() ? guidance_.path().shortestSegment() : T(0);
    HeadingSmc<T> heading = heading_;
    PitchSmc<T> pitch = pitch_;
    SpeedController<T> speed = speed_;
    Status s = LosGuidance<T, kMissionCapacity>::validate(params.los, shortest);
    s = (s == Status::kOk) ? heading.setParams(params.heading) : s;
    s = (s == Status::kOk) ? pitch.setParams(params.pitch) : s;
    s = (s == Status::kOk) ? speed.setParams(params.speed) : s;
    s = (s == Status::kOk) ? guidance_.setParams(params.los) : s;  // cannot fail after validate
    if (s != Status::kOk) {
      return s;
    }
    heading_ = heading;
    pitch_ = pitch;
    speed_ = speed;
    period_s_ = params.period_s;
    return Status::kOk;
  }

  /// Take a mission, start on its first leg and restart the controllers.
  /// @return kOk, or LosGuidance::setPath's kPathTooShort / kDegenerateSegment /
  ///         kInvalidParameter (nothing changed)
  [[nodiscard]] Status setMission(const Mission<T>& mission) noexcept {
    const Status s = guidance_.setPath(mission);
    if (s != Status::kOk) {
      return s;
    }
    heading_.reset();
    pitch_.reset();
    speed_.reset();
    last_ = GncOutput<T>{};
    last_.status = Status::kOk;
    return Status::kOk;
  }

  /// One guidance-and-control step; call every period_s.
  GncOutput<T> tick(const NavSample<T>& nav) noexcept {
    if (!guidance_.hasPath()) {
      return held(Status::kNotInitialized);
    }
    if (!isFinite(nav.pos_ned) || !allFinite(nav.roll_rad, nav.pitch_rad, nav.yaw_rad,
                                             nav.surge_mps, nav.pitch_rate_radps,
                                             nav.yaw_rate_radps)) {
      return held(Status::kNonFiniteInput);
    }
    const LosOutput<T> g = guidance_.update(nav.pos_ned, period_s_);
    if (!isValid(g.status)) {
      return held(g.status);
    }
    const auto h = heading_.update(g.heading_rad, nav.yaw_rad, nav.yaw_rate_radps, period_s_);
    const auto p = pitch_.update(g.pitch_rad, nav.pitch_rad, nav.pitch_rate_radps, period_s_);
    const auto u = speed_.update(g.speed_mps, nav.surge_mps, period_s_);

    GncOutput<T> out;
    out.rudder_rad = h.rudder_rad;
    out.stern_plane_rad = p.stern_plane_rad;
    out.propeller_rpm = u.rpm;
    out.heading_cmd_rad = g.heading_rad;
    out.pitch_cmd_rad = g.pitch_rad;
    out.cross_track_m = g.cross_track_m;
    out.vertical_track_m = g.vertical_track_m;
    out.lyapunov = g.lyapunov;
    out.segment = static_cast<std::uint8_t>(g.segment);
    out.status = firstProblem(h.status, p.status, u.status, g.status);
    last_ = out;
    return out;
  }

  [[nodiscard]] const LosGuidance<T, kMissionCapacity>& guidance() const noexcept {
    return guidance_;
  }

 private:
  GncOutput<T> held(Status status) const noexcept {
    GncOutput<T> out = last_;
    out.status = status;
    return out;
  }

  /// The first status that is not kOk, else the guidance's (kOk or kFinished).
  static Status firstProblem(Status a, Status b, Status c, Status guidance) noexcept {
    return a != Status::kOk ? a : (b != Status::kOk ? b : (c != Status::kOk ? c : guidance));
  }

  LosGuidance<T, kMissionCapacity> guidance_{};  ///< LOS guidance over the mission
  HeadingSmc<T> heading_{};                      ///< heading autopilot
  PitchSmc<T> pitch_{};                          ///< pitch autopilot
  SpeedController<T> speed_{};                   ///< speed controller
  T period_s_{T(0.1)};                           ///< control period dt [s]
  GncOutput<T> last_{};                          ///< last valid output, held on bad input
};

}  // namespace auvlos::firmware
