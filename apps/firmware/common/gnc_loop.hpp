/// @file
/// The guidance-and-control tick of the auvlos firmware images, in ONE place: the example
/// image, the semihosting test image and the host table program all run this code, so the
/// host-vs-target comparison and the size, stack and instruction figures are of what flies.
///
/// Pipeline of one tick (design.md, "Data flow"): navigation sample -> waypoint switching ->
/// path-frame errors -> LOS heading and pitch commands -> heading, pitch and speed control
/// -> saturated actuator commands. Bad input (a non-finite sample) holds the last command.
///
/// Provisional: the LOS and controller stages below are small local stand-ins built from
/// the committed core (WaypointPath, rotZyx, ssa, switching). When auvlos's guidance and
/// control headers land, `GncLoop::tick` swaps them in here and nowhere else.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "auvlos/math/angles.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/rotation.hpp"
#include "auvlos/math/saturation.hpp"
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

/// Gains and limits of the loop.
template <class T>
struct GncParams {
  T lookahead_m{T(8)};              ///< LOS look-ahead distance Delta, > 0 [m]
  T max_pitch_cmd_rad{T(0.35)};     ///< |theta_d| limit [rad]
  T speed_mps{T(1.3)};              ///< default surge speed u_d (seed mission) [m/s]
  T heading_lambda{T(0.8)};         ///< sliding-surface slope, heading [1/s]
  T heading_gain{T(0.6)};           ///< switching gain, heading [rad]
  T pitch_lambda{T(0.8)};           ///< sliding-surface slope, pitch [1/s]
  T pitch_gain{T(0.5)};             ///< switching gain, pitch [rad]
  T boundary_layer{T(0.2)};         ///< boundary-layer thickness phi [rad/s]
  T max_fin_rad{T(0.4)};            ///< rudder and stern-plane limit [rad]
  T rpm_per_mps{T(1000)};           ///< propeller steady-state map [rpm/(m/s)]
  T rpm_gain{T(400)};               ///< speed feedback gain [rpm/(m/s)]
  T max_rpm{T(1500)};               ///< propeller limit [rpm]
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

/// The fixed-rate guidance-and-control loop: set the mission once, then call tick() at
/// the control rate. No heap, no exceptions, no global state; copyable.
template <class T>
class GncLoop {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  /// Validate and take the gains. @return kOk or kInvalidParameter (nothing changed)
  [[nodiscard]] Status setParams(const GncParams<T>& params) noexcept {
    const bool ok = params.lookahead_m > T(0) && params.max_pitch_cmd_rad > T(0) &&
                    params.speed_mps > T(0) && params.boundary_layer > T(0) &&
                    params.max_fin_rad > T(0) && params.max_rpm > T(0) &&
                    allFinite(params.heading_lambda, params.heading_gain, params.pitch_lambda,
                              params.pitch_gain, params.rpm_per_mps, params.rpm_gain);
    if (!ok) {
      return Status::kInvalidParameter;
    }
    params_ = params;
    return Status::kOk;
  }

  /// Take a mission and start on its first segment. @return kOk or kPathTooShort
  [[nodiscard]] Status setMission(const Mission<T>& mission) noexcept {
    if (!mission.isFollowable()) {
      return Status::kPathTooShort;
    }
    // Copy the stored waypoints only (the unused capacity is never read).
    mission_.clear();
    Status s = mission_.setMinSegmentLength(mission.minSegmentLength());
    for (std::size_t i = 0; i < mission.size() && s == Status::kOk; ++i) {
      s = mission.hasSpeed(i) ? mission_.add(mission.position(i), mission.speedOr(i, T(0)))
                              : mission_.add(mission.position(i));
    }
    if (s != Status::kOk) {
      mission_.clear();
      return s;
    }
    segment_ = 0;
    last_ = GncOutput<T>{};
    last_.status = Status::kOk;
    return Status::kOk;
  }

  /// One guidance-and-control step.
  GncOutput<T> tick(const NavSample<T>& nav) noexcept {
    if (!mission_.isFollowable()) {
      return held(Status::kNotInitialized);
    }
    if (!isFinite(nav.pos_ned) || !allFinite(nav.roll_rad, nav.pitch_rad, nav.yaw_rad,
                                             nav.surge_mps, nav.pitch_rate_radps,
                                             nav.yaw_rate_radps)) {
      return held(Status::kNonFiniteInput);
    }
    const Status switched = advanceSegment(nav.pos_ned);
    const Vec3<T>& start = mission_.position(segment_);
    const Vec3<T> delta = mission_.position(segment_ + 1) - start;
    const SegmentFrame frame = segmentFrame(delta);
    const Vec3<T> eps = frame.ned_R_path.transpose() * (nav.pos_ned - start);

    GncOutput<T> out;
    out.segment = static_cast<std::uint8_t>(segment_);
    out.cross_track_m = eps.y();
    out.vertical_track_m = eps.z();
    out.lyapunov = T(0.5) * (eps.y() * eps.y() + eps.z() * eps.z());
    out.heading_cmd_rad = losHeading(frame.azimuth_rad, eps.y());
    out.pitch_cmd_rad = losPitch(frame.elevation_rad, eps.z());
    out.rudder_rad = headingControl(out.heading_cmd_rad, nav);
    out.stern_plane_rad = pitchControl(out.pitch_cmd_rad, nav);
    out.propeller_rpm = speedControl(mission_.speedOr(segment_ + 1, params_.speed_mps), nav);
    out.status = switched;
    last_ = out;
    return out;
  }

  [[nodiscard]] std::size_t segment() const noexcept { return segment_; }

 private:
  struct SegmentFrame {
    T azimuth_rad;     // pi_h [rad]
    T elevation_rad;   // pi_v, > 0 climbing [rad]
    Mat3<T> ned_R_path;
  };

  GncOutput<T> held(Status status) const noexcept {
    GncOutput<T> out = last_;
    out.status = status;
    return out;
  }

  /// Seed Algorithm 1, steps 6-8 (corrected): leave segment k once the along-track fraction
  /// reaches 1; at most one switch per tick; kFinished past the last waypoint.
  Status advanceSegment(const Vec3<T>& pos_ned) noexcept {
    const std::size_t last = mission_.size() - 2;
    const Vec3<T>& start = mission_.position(segment_);
    const Vec3<T> delta = mission_.position(segment_ + 1) - start;
    const T fraction = (pos_ned - start).dot(delta) / delta.squaredNorm();
    if (fraction < T(1)) {
      return Status::kOk;
    }
    if (segment_ < last) {
      ++segment_;
      return Status::kOk;
    }
    return Status::kFinished;
  }

  static SegmentFrame segmentFrame(const Vec3<T>& delta) noexcept {
    using std::atan2;
    using std::sqrt;
    const T horizontal = sqrt(delta.x() * delta.x() + delta.y() * delta.y());
    const T azimuth = atan2(delta.y(), delta.x());
    const T elevation = atan2(-delta.z(), horizontal);
    return SegmentFrame{azimuth, elevation, rotZyx(T(0), elevation, azimuth)};
  }

  /// psi_d = pi_h - atan(y_e / Delta) (seed eq. 10a, sign per design.md).
  T losHeading(T azimuth_rad, T cross_track_m) const noexcept {
    using std::atan2;
    return ssa(azimuth_rad - atan2(cross_track_m, params_.lookahead_m));
  }

  /// theta_d = pi_v + atan(z_e / Delta), limited (decoupled vertical LOS, Fossen 2021).
  T losPitch(T elevation_rad, T vertical_track_m) const noexcept {
    using std::atan2;
    return saturate(elevation_rad + atan2(vertical_track_m, params_.lookahead_m),
                    params_.max_pitch_cmd_rad);
  }

  /// Sliding surface s = r + lambda ssa(psi - psi_d); delta_r = -K sw(s / phi).
  T headingControl(T heading_cmd_rad, const NavSample<T>& nav) const noexcept {
    const T s = nav.yaw_rate_radps + params_.heading_lambda * ssa(nav.yaw_rad - heading_cmd_rad);
    const T cmd = -params_.heading_gain * switching(s, params_.boundary_layer, BoundaryLayer::kTanh);
    return saturate(cmd, params_.max_fin_rad);
  }

  /// Sliding surface s = q + lambda (theta - theta_d); delta_s = K sw(s / phi).
  T pitchControl(T pitch_cmd_rad, const NavSample<T>& nav) const noexcept {
    const T s = nav.pitch_rate_radps + params_.pitch_lambda * (nav.pitch_rad - pitch_cmd_rad);
    const T cmd = params_.pitch_gain * switching(s, params_.boundary_layer, BoundaryLayer::kTanh);
    return saturate(cmd, params_.max_fin_rad);
  }

  /// Feed-forward of the steady-state map plus proportional feedback, saturated.
  T speedControl(T speed_cmd_mps, const NavSample<T>& nav) const noexcept {
    const T rpm = params_.rpm_per_mps * speed_cmd_mps +
                  params_.rpm_gain * (speed_cmd_mps - nav.surge_mps);
    return clamp(rpm, T(0), params_.max_rpm);
  }

  GncParams<T> params_{};        ///< validated gains and limits
  Mission<T> mission_{};         ///< waypoints in NED [m]
  std::size_t segment_{0};       ///< active segment index k
  GncOutput<T> last_{};          ///< last valid output, held on bad input
};

}  // namespace auvlos::firmware
