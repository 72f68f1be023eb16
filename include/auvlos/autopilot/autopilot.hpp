/// @file
/// The controller stage of one tick: heading (SMC or LQR), pitch (SMC, optionally fed by a
/// depth-hold outer loop) and surge speed, from an attitude reference and a navigation state
/// to saturated actuator commands. Allocation-free; float and double.
///
/// Pipeline (docs/architecture.md, "One tick"): reference + navigation -> [depth hold -> theta_d] ->
/// heading law -> pitch SMC -> speed controller -> commands. Each stage is a controller of
/// `include/auvlos/control/`; this class only selects and chains them.
///
/// Sign conventions: rudder delta_r > 0 turns to starboard (r > 0); stern plane delta_s > 0
/// pitches the nose down; theta > 0 is nose up; depth z > 0 down.
///
/// Feature set (features.hpp): `Autopilot<T, Features>` compiles in only the heading laws and
/// vertical modes its Features name; the others are empty members whose code is not
/// instantiated (without kLqrHeading no DARE design is linked). Parameters selecting a
/// left-out law or mode are refused with Status::kFeatureNotBuilt.
#pragma once

#include <cstdint>

#include "auvlos/config.hpp"
#include "auvlos/control/depth_hold.hpp"
#include "auvlos/control/heading_smc.hpp"
#include "auvlos/control/lqr_heading.hpp"
#include "auvlos/control/pitch_smc.hpp"
#include "auvlos/control/speed_controller.hpp"
#include "auvlos/features.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/nav/nav_state.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// What the controllers are asked to track this tick.
template <class T>
struct AttitudeReference {
  T heading_rad{T(0)};  ///< psi_d [rad]
  T pitch_rad{T(0)};    ///< theta_d, > 0 nose up [rad] (used in VerticalControl::kPitch)
  T depth_m{T(0)};      ///< z_d, > 0 down [m] (used in VerticalControl::kDepth)
  T speed_mps{T(0)};    ///< u_d [m/s]
};

/// Which heading law closes the yaw loop.
enum class HeadingLaw : std::uint8_t {
  kSmc,  ///< integral sliding mode on the Nomoto model (the seed's choice)
  kLqr,  ///< LQR on the discretised Nomoto model (the seed's abstract)
};

/// What the vertical loop tracks.
enum class VerticalControl : std::uint8_t {
  kPitch,  ///< theta_d from guidance (LOS) straight into the pitch SMC
  kDepth,  ///< depth hold: depth error -> bounded theta_d -> pitch SMC
};

/// Parameters of every stage; validated together by `Autopilot::setParams`.
template <class T>
struct AutopilotParams {
  HeadingLaw heading_law{HeadingLaw::kSmc};                 ///< yaw-loop law
  typename HeadingSmc<T>::Params heading_smc{};             ///< used with HeadingLaw::kSmc
  LqrHeadingParams<T> heading_lqr{};                        ///< used with HeadingLaw::kLqr
  VerticalControl vertical{VerticalControl::kPitch};        ///< vertical-loop mode
  typename DepthHold<T>::Params depth{};                    ///< used with VerticalControl::kDepth
  typename PitchSmc<T>::Params pitch{};                     ///< pitch SMC
  typename SpeedController<T>::Params speed{};              ///< propeller speed control
};

/// Saturated actuator commands of one tick.
template <class T>
struct ActuatorCommand {
  T rudder_rad{T(0)};       ///< delta_r,c, > 0 turns to starboard [rad]
  T stern_plane_rad{T(0)};  ///< delta_s,c, > 0 pitches the nose down [rad]
  T rpm{T(0)};              ///< n_c, propeller speed [rpm]
  T pitch_cmd_rad{T(0)};    ///< theta_d the pitch SMC tracked (from guidance or depth hold) [rad]
  bool rudder_saturated{false};       ///< the rudder limit was active
  bool stern_plane_saturated{false};  ///< the stern-plane limit was active
  bool rpm_saturated{false};          ///< the propeller limit was active
  Status status{Status::kNotInitialized};  ///< kOk, or why the previous command is held
};

/// Heading, pitch/depth and speed control as one stage, with the laws and modes of
/// `Features` compiled in (features.hpp; default: all).
/// Invariant: the stored parameters were accepted by every selected controller, and select
/// only stages that Features builds.
template <class T, class Features = AllFeatures>
class Autopilot {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  static_assert(detail::isFeatureSet<Features>(), "auvlos: a feature set needs a heading law");

 public:
  /// Range check of every selected stage's parameters. Pure: no controller is configured and
  /// no LQR design is run (a design that does not converge is reported by setParams).
  /// Set-up, not the tick (as setParams): marked cold, compiled for size by GCC.
  /// @return kOk, kInvalidParameter, or kFeatureNotBuilt (a heading law or vertical mode that
  ///         Features leaves out)
  [[nodiscard, gnu::cold]] static Status validate(const AutopilotParams<T>& p) noexcept {
    if (p.heading_law != HeadingLaw::kSmc && p.heading_law != HeadingLaw::kLqr) {
      return Status::kInvalidParameter;
    }
    if (p.vertical != VerticalControl::kPitch && p.vertical != VerticalControl::kDepth) {
      return Status::kInvalidParameter;
    }
    const bool lqr = p.heading_law == HeadingLaw::kLqr;
    const bool depth = p.vertical == VerticalControl::kDepth;
    if ((lqr && !Features::kLqrHeading) || (!lqr && !Features::kSmcHeading) || (depth && !Features::kDepthHold)) {
      return Status::kFeatureNotBuilt;
    }
    bool heading_ok = false;
    if constexpr (Features::kLqrHeading) {
      heading_ok = lqr && lqrHeadingParamsValid(p.heading_lqr) &&
                   AngleReferenceModel<T>().setParams(p.heading_lqr.reference) == Status::kOk;
    }
    if constexpr (Features::kSmcHeading) {
      heading_ok = heading_ok || (!lqr && HeadingSmc<T>().setParams(p.heading_smc) == Status::kOk);
    }
    bool depth_ok = !depth;
    if constexpr (Features::kDepthHold) {
      depth_ok = depth_ok || DepthHold<T>().setParams(p.depth) == Status::kOk;
    }
    const bool ok = heading_ok && depth_ok && PitchSmc<T>().setParams(p.pitch) == Status::kOk &&
                    SpeedController<T>().setParams(p.speed) == Status::kOk;
    return ok ? Status::kOk : Status::kInvalidParameter;
  }

  /// Validate and take every stage's parameters; on error nothing changes. Only the selected
  /// heading law is configured, so the LQR design (one DARE solve, unless its gain is given)
  /// runs only with HeadingLaw::kLqr.
  ///
  /// State across a retune: a stage whose structure is unchanged keeps its integrator and
  /// reference-model state (new gains act from the next update on). Changing the heading law
  /// restarts the heading loop; changing the vertical mode restarts the depth loop. Pitch and
  /// speed loops always keep their state.
  /// @return kOk, or the first failing stage's status (kInvalidParameter, kFeatureNotBuilt,
  ///         kNotConverged for an LQR whose Riccati iteration did not converge)
  [[nodiscard, gnu::cold]] Status setParams(const AutopilotParams<T>& p) noexcept {
    const Status v = validate(p);
    if (v != Status::kOk) {
      return v;
    }
    const bool heading_restarts = !configured_ || p.heading_law != params_.heading_law;
    const bool depth_restarts = !configured_ || p.vertical != params_.vertical;
    // Every stage's setParams is all or nothing, and on validated parameters only the LQR
    // design can still fail (kNotConverged): it goes first, so that a failure changes nothing.
    if constexpr (Features::kLqrHeading) {
      if (p.heading_law == HeadingLaw::kLqr) {
        const Status s = heading_lqr_.setParams(p.heading_lqr);
        if (s != Status::kOk) {
          return s;
        }
      }
    }
    if constexpr (Features::kSmcHeading) {
      if (p.heading_law == HeadingLaw::kSmc) {
        static_cast<void>(heading_smc_.setParams(p.heading_smc));
      }
    }
    if constexpr (Features::kDepthHold) {
      if (p.vertical == VerticalControl::kDepth) {
        static_cast<void>(depth_.setParams(p.depth));
      }
    }
    static_cast<void>(pitch_.setParams(p.pitch));
    static_cast<void>(speed_.setParams(p.speed));
    if (heading_restarts) {
      resetHeading();
    }
    if (depth_restarts) {
      resetDepth();
    }
    params_ = p;
    configured_ = true;
    return Status::kOk;
  }

  /// Back to zero integrators and reference-model states; keeps the parameters.
  void reset() noexcept {
    resetHeading();
    resetDepth();
    pitch_.reset();
    speed_.reset();
    last_ = ActuatorCommand<T>{};
    last_.status = configured_ ? Status::kOk : Status::kNotInitialized;
  }

  /// One control step.
  /// @param ref what to track (heading, pitch or depth, speed)
  /// @param nav navigation state
  /// @param dt_s time since the previous step, > 0 [s]
  /// @return saturated commands; on bad input the previous command with the failing status
  ActuatorCommand<T> update(const AttitudeReference<T>& ref, const NavState<T>& nav, T dt_s) noexcept {
    if (!configured_) {
      return held(Status::kNotInitialized);
    }
    if (!isFinite(nav) || !allFinite(ref.heading_rad, ref.pitch_rad, ref.depth_m, ref.speed_mps, dt_s)) {
      return held(Status::kNonFiniteInput);
    }
    if (!(dt_s > T(0))) {
      return held(Status::kInvalidParameter);
    }
    return updatePrechecked(ref, nav, dt_s) ? last_ : held(Status::kNonFiniteInput);
  }

  /// The step of a caller that has checked the input itself (the Mission: its navigation
  /// check passes on finite samples only, its guidance output is finite, it refuses a bad
  /// dt): the same step as `update`, without its input checks, the new command left in
  /// `lastCommand()` instead of copied out. The SMC and speed stages are given only inputs
  /// checked here (or the depth hold's output, finite by its invariant), so their own checks
  /// are skipped as well.
  /// Precondition: configured (setParams succeeded), nav and ref finite, dt_s finite and > 0.
  /// @return true when lastCommand() is this step's command (with its status); false when
  ///         finite but extreme input overflowed (the last command is then unchanged)
  [[nodiscard]] bool updatePrechecked(const AttitudeReference<T>& ref, const NavState<T>& nav, T dt_s) noexcept {
    AUVLOS_ASSERT(configured_ && isFinite(nav) && allFinite(ref.heading_rad, ref.pitch_rad, ref.depth_m,
                                                            ref.speed_mps, dt_s) && dt_s > T(0));
    ActuatorCommand<T> out;
    Status status = Status::kOk;
    const auto worst = [&status](Status s) noexcept { status = status == Status::kOk ? s : status; };

    if (lqrSelected()) {
      if constexpr (Features::kLqrHeading) {
        const auto h = heading_lqr_.update(ref.heading_rad, nav.heading_rad, nav.yaw_rate_radps, dt_s);
        out.rudder_rad = h.rudder_rad;
        out.rudder_saturated = h.saturated;
        worst(h.status);
      }
    } else {
      if constexpr (Features::kSmcHeading) {
        const auto h = heading_smc_.updatePrechecked(ref.heading_rad, nav.heading_rad, nav.yaw_rate_radps, dt_s);
        out.rudder_rad = h.rudder_rad;
        out.rudder_saturated = h.saturated;
        worst(h.status);
      }
    }

    out.pitch_cmd_rad = ref.pitch_rad;
    if (depthSelected()) {
      if constexpr (Features::kDepthHold) {
        const auto d = depth_.update(ref.depth_m, nav.pos_ned.z(), dt_s);
        out.pitch_cmd_rad = d.pitch_cmd_rad;
        worst(d.status);
      }
    }
    const auto q = pitch_.updatePrechecked(out.pitch_cmd_rad, nav.pitch_rad, nav.pitch_rate_radps, dt_s);
    out.stern_plane_rad = q.stern_plane_rad;
    out.stern_plane_saturated = q.saturated;
    worst(q.status);

    const auto u = speed_.updatePrechecked(ref.speed_mps, nav.surge_mps, dt_s);
    out.rpm = u.rpm;
    out.rpm_saturated = u.saturated;
    worst(u.status);

    out.status = status;
    // Finite inputs with extreme accepted gains can still overflow (inf - inf): never let a
    // non-finite command out, hold the last one and say so.
    if (!allFinite(out.rudder_rad, out.stern_plane_rad, out.rpm, out.pitch_cmd_rad)) {
      return false;
    }
    last_ = out;
    return true;
  }

  [[nodiscard]] const AutopilotParams<T>& params() const noexcept { return params_; }
  /// The last command returned by a valid update.
  [[nodiscard]] const ActuatorCommand<T>& lastCommand() const noexcept { return last_; }

 private:
  /// The command of a step refused for its input: an unlikely path, marked cold.
  [[gnu::cold]] ActuatorCommand<T> held(Status status) const noexcept {
    ActuatorCommand<T> out = last_;
    out.status = status;
    return out;
  }

  /// The accepted parameters select the LQR heading law (a constant when Features has one law).
  bool lqrSelected() const noexcept {
    if constexpr (Features::kLqrHeading && Features::kSmcHeading) {
      return params_.heading_law == HeadingLaw::kLqr;
    } else {
      return Features::kLqrHeading;
    }
  }
  /// The accepted parameters select depth hold (false when Features leaves it out).
  bool depthSelected() const noexcept {
    return Features::kDepthHold && params_.vertical == VerticalControl::kDepth;
  }

  void resetHeading() noexcept {
    if constexpr (Features::kSmcHeading) {
      heading_smc_.reset();
    }
    if constexpr (Features::kLqrHeading) {
      heading_lqr_.reset();
    }
  }
  void resetDepth() noexcept {
    if constexpr (Features::kDepthHold) {
      depth_.reset();
    }
  }

  AutopilotParams<T> params_{};      ///< accepted parameters
  bool configured_{false};           ///< setParams has succeeded once
  detail::StageIf<Features::kSmcHeading, HeadingSmc<T>> heading_smc_{};  ///< yaw loop, HeadingLaw::kSmc
  detail::StageIf<Features::kLqrHeading, LqrHeading<T>> heading_lqr_{};  ///< yaw loop, HeadingLaw::kLqr
                                                                         ///< (unconfigured otherwise)
  detail::StageIf<Features::kDepthHold, DepthHold<T>> depth_{};  ///< depth outer loop, VerticalControl::kDepth
  PitchSmc<T> pitch_{};              ///< pitch loop
  SpeedController<T> speed_{};       ///< propeller loop
  ActuatorCommand<T> last_{};        ///< last valid command (held on bad input)
};

}  // namespace auvlos
