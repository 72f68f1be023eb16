/// @file
/// The whole guidance-and-control tick: 3-D LOS guidance along a waypoint path feeding the
/// autopilot's heading, pitch/depth and speed controllers. This is the object firmware runs
/// at its control rate, the simulator flies, and the C API wraps. Allocation-free.
///
/// One tick: navigation state -> LosGuidance (errors, switching, psi_d, theta_d, u_d, V_e)
/// -> AttitudeReference (depth reference = the leg's depth at the vehicle's along-track
/// position, for depth hold) -> Autopilot -> actuator commands.
#pragma once

#include <cstddef>

#include "auvlos/autopilot/autopilot.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/math/saturation.hpp"

namespace auvlos {

/// Parameters of guidance and control.
template <class T>
struct PathFollowerParams {
  LosParams<T> guidance{};        ///< LOS law, look-ahead, switching, monitors
  AutopilotParams<T> control{};   ///< heading, pitch/depth and speed controllers
};

/// One tick's result: the guidance diagnostics and the commands.
template <class T>
struct PathFollowerOutput {
  LosOutput<T> guidance{};              ///< psi_d, theta_d, errors, segment, V_e, flags
  AttitudeReference<T> reference{};     ///< what the controllers tracked
  ActuatorCommand<T> command{};         ///< saturated rudder, stern plane, rpm
  Status status{Status::kNotInitialized};  ///< kOk, kFinished, or why the output is held
};

/// LOS guidance plus autopilot over a waypoint path of capacity N.
template <class T, std::size_t N>
class PathFollower {
 public:
  /// Validate and take guidance and control parameters; on error nothing changes.
  [[nodiscard]] Status setParams(const PathFollowerParams<T>& p) noexcept {
    const Status g = LosGuidance<T, N>::validate(p.guidance, los_.hasPath() ? los_.path().shortestSegment() : T(0));
    if (g != Status::kOk) {
      return g;
    }
    Autopilot<T> control;
    const Status c = control.setParams(p.control);
    if (c != Status::kOk) {
      return c;
    }
    const Status s = los_.setParams(p.guidance);  // validated above: cannot fail
    control_ = control;
    return s;
  }

  /// Take a path and restart at its first leg (guidance and controller states reset).
  [[nodiscard]] Status setPath(const WaypointPath<T, N>& path) noexcept {
    const Status s = los_.setPath(path);
    if (s == Status::kOk) {
      control_.reset();
      last_ = PathFollowerOutput<T>{};
      last_.guidance = los_.lastOutput();
    }
    return s;
  }

  /// Restart at the first leg with zero guidance and controller states.
  void reset() noexcept {
    los_.reset();
    control_.reset();
    last_ = PathFollowerOutput<T>{};
    last_.guidance = los_.lastOutput();
  }

  /// One guidance-and-control tick.
  /// @param nav navigation state (position NED [m], attitude [rad], surge [m/s], rates [rad/s])
  /// @param dt_s time since the previous tick, > 0 [s]
  /// @return commands and diagnostics; on bad input (non-finite navigation, dt <= 0) or before
  ///         setParams/setPath, the previous output with the failing status, nothing advanced
  PathFollowerOutput<T> update(const NavState<T>& nav, T dt_s) noexcept {
    const Status s = advance(nav, dt_s);
    return s == Status::kOk ? last_ : held(s);
  }

  [[nodiscard]] const LosGuidance<T, N>& guidance() const noexcept { return los_; }
  [[nodiscard]] const Autopilot<T>& control() const noexcept { return control_; }
  [[nodiscard]] const PathFollowerOutput<T>& lastOutput() const noexcept { return last_; }

 private:
  /// Depth of leg k at along-track fraction p*, clamped to the leg [m].
  T legDepth(std::size_t k, T fraction) const noexcept {
    const WaypointPath<T, N>& path = los_.path();
    const T z0 = path.position(k).z();
    const T z1 = path.position(k + 1).z();
    return z0 + clamp(fraction, T(0), T(1)) * (z1 - z0);
  }

  /// One tick written into last_ (the output is built in place: no zero-filled temporary and
  /// no second copy per tick).
  /// @return kOk when last_ holds this tick's output, else why nothing advanced
  Status advance(const NavState<T>& nav, T dt_s) noexcept {
    if (!isFinite(nav) || !isFinite(dt_s)) {
      return Status::kNonFiniteInput;
    }
    if (!(dt_s > T(0))) {
      return Status::kInvalidParameter;
    }
    if (!los_.hasPath()) {
      return Status::kNotInitialized;
    }
    const LosOutput<T> guidance = los_.update(nav.pos_ned, dt_s);
    if (!isValid(guidance.status)) {
      return guidance.status;
    }
    AttitudeReference<T> reference;
    reference.heading_rad = guidance.heading_rad;
    reference.pitch_rad = guidance.pitch_rad;
    reference.speed_mps = guidance.speed_mps;
    reference.depth_m = legDepth(guidance.segment, guidance.along_track_fraction);
    const ActuatorCommand<T> command = control_.update(reference, nav, dt_s);
    last_.guidance = guidance;
    last_.reference = reference;
    last_.command = command;
    last_.status = isValid(command.status) ? guidance.status : command.status;
    return Status::kOk;
  }

  PathFollowerOutput<T> held(Status status) const noexcept {
    PathFollowerOutput<T> out = last_;
    out.status = status;
    out.guidance.status = status;
    out.command.status = status;
    out.guidance.switched = false;
    return out;
  }

  LosGuidance<T, N> los_{};           ///< guidance stage
  Autopilot<T> control_{};            ///< controller stage
  PathFollowerOutput<T> last_{};      ///< last valid output (held on bad input)
};

}  // namespace auvlos
