/// @file
/// The whole guidance-and-control tick of a vehicle, as one object: this is what firmware runs
/// at its control rate, what the simulator, the replay tool, the C API and the benchmarks run.
/// Allocation-free, noexcept, float and double.
///
/// One tick (docs/architecture.md, "One tick"):
///   navigation sample -> NavMonitor (non-finite, stale, jump: use, dead-reckon or hold)
///   -> path source: LOS guidance over a waypoint path (LosGuidance), or a straight-line or
///      orbit vector field (LineField, OrbitField; course -> heading with the crab angle)
///   -> Autopilot (heading SMC or LQR, pitch SMC with optional depth hold, speed)
///   -> actuator commands + diagnostics, with a Status.
///
/// Life cycle: a default-constructed Mission does no work and is not configured; `setParams`
/// (once, and again to retune) and one of `setPath`, `setLine`, `setOrbit` make it fly.
///
/// State across calls (what survives what):
/// | call | navigation check | path source | controllers |
/// |---|---|---|---|
/// | `setParams` (retune) | history kept | leg, law states kept | kept where the stage's structure is unchanged (Autopilot::setParams) |
/// | `setPath`/`setLine`/`setOrbit` (replan) | kept | restarts on the new path (leg 0, law states zero, distance flown zero) | kept with Replan::kKeepControl, reset with kResetControl |
/// | `reset` | forgotten | restarts | reset |
///
/// Feature set (include/auvlos/features.hpp): `Mission<T, N, Features>` compiles in only the
/// heading laws, vertical modes and path sources its Features name; the default, AllFeatures,
/// is everything (the simulator, the C API and the Python module use it). A firmware build
/// names what its mission flies and links nothing else, e.g. SMC heading over waypoints:
///
///   struct MyFeatures : auvlos::AllFeatures {        // or auvlos::SmcWaypointFeatures
///     static constexpr bool kLqrHeading = false;     // no LQR design (DARE solver) linked
///     static constexpr bool kDepthHold = false;
///     static constexpr bool kLineField = false;      // setLine refused
///     static constexpr bool kOrbitField = false;     // setOrbit refused
///   };
///   auvlos::Mission<float, 8, MyFeatures> mission;
///
/// A reduced Mission flies bit for bit as the full one on the features it has; what selects a
/// left-out feature (AutopilotParams::heading_law or ::vertical in setParams/validate, setLine,
/// setOrbit) is refused with Status::kFeatureNotBuilt and changes nothing. The parameters of a
/// left-out stage (e.g. MissionParams::line) are then neither read nor checked.
#pragma once

#include <cstddef>
#include <cstdint>

#include "auvlos/autopilot/autopilot.hpp"
#include "auvlos/features.hpp"
#include "auvlos/field/line_field.hpp"
#include "auvlos/field/orbit_field.hpp"
#include "auvlos/field/path_field_common.hpp"
#include "auvlos/guidance/los_guidance.hpp"
#include "auvlos/guidance/monitor.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/nav/nav_monitor.hpp"
#include "auvlos/nav/nav_state.hpp"
#include "auvlos/path/waypoint_path.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Where the tick's reference comes from.
enum class PathSourceKind : std::uint8_t {
  kNone,       ///< no path yet
  kWaypoints,  ///< LOS guidance over a waypoint path
  kLineField,  ///< straight-line vector field (Nelson et al. 2007)
  kOrbitField, ///< orbit vector field (Nelson et al. 2007)
};

/// What a replan does with the controllers' states.
enum class Replan : std::uint8_t {
  kKeepControl,   ///< the vehicle is in motion: integrators and reference models carry on
  kResetControl,  ///< start the controllers afresh (as after `reset`)
};

/// Every parameter of the tick, with the one set of defaults of auvlos.
template <class T>
struct MissionParams {
  NavMonitorParams<T> navigation{};  ///< navigation-health check
  LosParams<T> guidance{};           ///< LOS law, look-ahead, switching, monitors; its
                                     ///< default_speed_mps is also the speed of field missions
  LineFieldParams<T> line{};         ///< straight-line field (approach angle, gain, depth LOS)
  OrbitFieldParams<T> orbit{};       ///< orbit field (gain, depth LOS)
  AutopilotParams<T> control{};      ///< heading, pitch/depth and speed controllers
};

/// One tick's result. `guidance` describes the path stage whatever the source: for a field,
/// segment is 0, along_track_m is the distance flown since the field was set, cross_track_m
/// the field's cross-track error (line: > 0 to starboard; orbit: > 0 outside), vertical_track_m
/// the depth error (> 0 below), lyapunov 1/2 (y_e^2 + z_e^2), path_azimuth_rad the field's
/// course chi_d, and finished true once the field's length is flown.
template <class T>
struct MissionOutput {
  NavCheck<T> navigation{};             ///< health of the sample and what the tick fed (or held)
  PathSourceKind source{PathSourceKind::kNone};  ///< the path source of this tick
  LosOutput<T> guidance{};              ///< psi_d, theta_d, u_d, errors, segment, V_e, flags
  AttitudeReference<T> reference{};     ///< what the controllers tracked
  ActuatorCommand<T> command{};         ///< saturated rudder, stern plane, rpm
  Status status{Status::kNotInitialized};  ///< kOk, kFinished, or why the output is held
};

/// The guidance-and-control tick over a waypoint path of capacity N, or a vector field, with
/// the stages of `Features` compiled in (features.hpp; default: all).
/// Invariant: every returned output is finite; a held output repeats the last valid command.
template <class T, std::size_t N, class Features = AllFeatures>
class Mission {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");

 public:
  using FeatureSet = Features;
  using Control = Autopilot<T, Features>;
  using Params = MissionParams<T>;
  using Output = MissionOutput<T>;
  using Path = WaypointPath<T, N>;

  /// Not configured; no work is done.
  Mission() noexcept = default;

  /// Range check of every stage's parameters. Pure: nothing is configured and no LQR design
  /// runs (a design that does not converge is reported by setParams as kNotConverged).
  /// @param shortest_segment_m shortest leg of the path to fly (radius switching rules must
  ///        be shorter), or 0 when not known yet [m]
  /// Set-up, not the tick: like setParams, setPath and startSource it is marked cold, which
  /// GCC compiles for size (the firmware core's .text) and places apart from the tick.
  /// @return kOk, kNonFiniteInput, kInvalidParameter or kFeatureNotBuilt (a heading law or
  ///         vertical mode Features leaves out; the parameters of left-out path sources are
  ///         not checked)
  [[nodiscard, gnu::cold]] static Status validate(const Params& p, T shortest_segment_m = T(0)) noexcept {
    const Status nav = NavMonitor<T>().setParams(p.navigation);
    if (nav != Status::kOk) {
      return nav;
    }
    const Status g = LosGuidance<T, N>::validate(p.guidance, shortest_segment_m);
    if (g != Status::kOk) {
      return g;
    }
    if constexpr (Features::kLineField) {
      const Status line = LineField<T>().setParams(p.line);
      if (line != Status::kOk) {
        return line;
      }
    }
    if constexpr (Features::kOrbitField) {
      const Status orbit = OrbitField<T>().setParams(p.orbit);
      if (orbit != Status::kOk) {
        return orbit;
      }
    }
    return Control::validate(p.control);
  }

  /// Validate and take every parameter (retune); on error nothing changes. The LQR heading
  /// design runs here, and only when HeadingLaw::kLqr is chosen with a designed gain.
  /// States kept as in the file comment's table.
  /// @return kOk, kNonFiniteInput, kInvalidParameter, kFeatureNotBuilt or kNotConverged
  [[nodiscard, gnu::cold]] Status setParams(const Params& p) noexcept {
    const Status v = validate(p, source_ == PathSourceKind::kWaypoints ? los_.path().shortestSegment() : T(0));
    if (v != Status::kOk) {
      return v;
    }
    // All or nothing: on validated parameters only the LQR design can fail, and then the
    // Autopilot is unchanged and nothing else has been touched yet.
    const Status c = control_.setParams(p.control);
    if (c != Status::kOk) {
      return c;
    }
    // Validated above: none of these can fail now.
    static_cast<void>(nav_.setParams(p.navigation));
    static_cast<void>(los_.setParams(p.guidance));
    if constexpr (Features::kLineField) {
      static_cast<void>(line_.setParams(p.line));
    }
    if constexpr (Features::kOrbitField) {
      static_cast<void>(orbit_.setParams(p.orbit));
    }
    params_ = p;
    configured_ = true;
    return Status::kOk;
  }

  /// Fly a waypoint path from its first leg (replan). Needs setParams first.
  /// @return kOk, kNotInitialized, or the guidance's refusal (kPathTooShort,
  ///         kDegenerateSegment, kInvalidParameter); on error nothing changes
  [[nodiscard, gnu::cold]] Status setPath(const Path& path, Replan replan = Replan::kResetControl) noexcept {
    if (!configured_) {
      return Status::kNotInitialized;
    }
    const Status s = los_.setPath(path);
    if (s == Status::kOk) {
      startSource(PathSourceKind::kWaypoints, replan);
    }
    return s;
  }

  /// Follow a straight line by its vector field (replan).
  /// @param origin_ned a point of the line; its z is the depth to hold, NED [m]
  /// @param course_rad course of the line chi_q, clockwise from north [rad]
  /// @param length_m the mission finishes after this distance flown, > 0 [m]
  /// @return kOk, kNotInitialized, kNonFiniteInput, kInvalidParameter, or kFeatureNotBuilt
  ///         without Features::kLineField; on error nothing changes
  [[nodiscard]] Status setLine(const Vec3<T>& origin_ned, T course_rad, T length_m,
                               Replan replan = Replan::kResetControl) noexcept {
    if constexpr (!Features::kLineField) {
      static_cast<void>(origin_ned);
      static_cast<void>(course_rad);
      static_cast<void>(length_m);
      static_cast<void>(replan);
      return Status::kFeatureNotBuilt;
    } else {
      const Status l = checkLength(length_m);
      if (l != Status::kOk) {
        return l;
      }
      LineField<T> line = line_;
      const Status s = line.setLine(origin_ned, course_rad);
      if (s == Status::kOk) {
        line_ = line;
        field_length_m_ = length_m;
        startSource(PathSourceKind::kLineField, replan);
      }
      return s;
    }
  }

  /// Follow a circle by its vector field (replan).
  /// @param centre_ned centre; its z is the depth to hold, NED [m]
  /// @param radius_m radius rho, > 0 [m]
  /// @param direction clockwise or counter-clockwise seen from above
  /// @param length_m the mission finishes after this distance flown, > 0 [m]
  /// @return kOk, kNotInitialized, kNonFiniteInput, kInvalidParameter, or kFeatureNotBuilt
  ///         without Features::kOrbitField; on error nothing changes
  [[nodiscard]] Status setOrbit(const Vec3<T>& centre_ned, T radius_m, OrbitDirection direction, T length_m,
                                Replan replan = Replan::kResetControl) noexcept {
    if constexpr (!Features::kOrbitField) {
      static_cast<void>(centre_ned);
      static_cast<void>(radius_m);
      static_cast<void>(direction);
      static_cast<void>(length_m);
      static_cast<void>(replan);
      return Status::kFeatureNotBuilt;
    } else {
      const Status l = checkLength(length_m);
      if (l != Status::kOk) {
        return l;
      }
      OrbitField<T> orbit = orbit_;
      const Status s = orbit.setOrbit(centre_ned, radius_m, direction);
      if (s == Status::kOk) {
        orbit_ = orbit;
        field_length_m_ = length_m;
        startSource(PathSourceKind::kOrbitField, replan);
      }
      return s;
    }
  }

  /// Back to the start of the current path: navigation history forgotten, guidance at its
  /// first leg (or no distance flown), controllers reset. Parameters and path are kept.
  void reset() noexcept {
    nav_.reset();
    startSource(source_, Replan::kResetControl);
  }

  /// One guidance-and-control tick.
  /// @param nav navigation sample as delivered (position NED [m], attitude [rad], body
  ///        velocity over ground [m/s], rates [rad/s]); checked by the navigation monitor
  /// @param dt_s time since the previous call, > 0 [s]
  /// @return commands and diagnostics. When nothing can advance (not configured or no path:
  ///         kNotInitialized; dt not finite or <= 0; a sample the monitor holds, e.g.
  ///         non-finite) the last valid output is returned with the failing status and the
  ///         navigation check of this sample.
  ///
  /// Time across held ticks: the dt of a call whose sample is held is not lost; the next tick
  /// that advances is given the time since the last one that did (the navigation fix ages, the
  /// integrators integrate over the outage). A call refused for its dt adds nothing.
  Output update(const NavState<T>& nav, T dt_s) noexcept {
    const Status s = advance(nav, dt_s);
    return s == Status::kOk ? last_ : held(s);
  }

  [[nodiscard]] const Params& params() const noexcept { return params_; }
  [[nodiscard]] PathSourceKind source() const noexcept { return source_; }
  [[nodiscard]] const LosGuidance<T, N>& guidance() const noexcept { return los_; }
  [[nodiscard]] const Control& control() const noexcept { return control_; }
  [[nodiscard]] const NavMonitor<T>& navigation() const noexcept { return nav_; }
  [[nodiscard]] const Output& lastOutput() const noexcept { return last_; }
  /// Distance flown along a field mission since it was set [m] (0 for waypoint paths).
  [[nodiscard]] T fieldDistanceFlown() const noexcept { return flown_m_; }

 private:
  Status checkLength(T length_m) const noexcept {
    if (!configured_) {
      return Status::kNotInitialized;
    }
    if (!isFinite(length_m)) {
      return Status::kNonFiniteInput;
    }
    return length_m > T(0) ? Status::kOk : Status::kInvalidParameter;
  }

  [[gnu::cold]] void startSource(PathSourceKind source, Replan replan) noexcept {
    source_ = source;
    if (source == PathSourceKind::kWaypoints) {
      los_.reset();
    }
    flown_m_ = T(0);
    has_position_ = false;
    held_s_ = T(0);
    if (replan == Replan::kResetControl) {
      control_.reset();
    }
    const ActuatorCommand<T> command = last_.command;
    last_ = Output{};
    last_.source = source;
    if (replan == Replan::kKeepControl) {
      last_.command = command;  // the vehicle is flying: hold its command, not zero, until a tick
    }
    if (source == PathSourceKind::kWaypoints) {
      last_.guidance = los_.lastOutput();
      last_.reference.heading_rad = last_.guidance.heading_rad;
      last_.reference.pitch_rad = last_.guidance.pitch_rad;
      last_.reference.speed_mps = last_.guidance.speed_mps;
      last_.reference.depth_m = path().position(0).z();
      last_.command.pitch_cmd_rad = replan == Replan::kKeepControl ? command.pitch_cmd_rad : last_.guidance.pitch_rad;
    }
  }

  const Path& path() const noexcept { return los_.path(); }

  /// Depth of leg k at along-track fraction p*, clamped to the leg [m].
  T legDepth(std::size_t k, T fraction) const noexcept {
    const T z0 = path().position(k).z();
    const T z1 = path().position(k + 1).z();
    return z0 + clamp(fraction, T(0), T(1)) * (z1 - z0);
  }

  /// One tick written into last_ (built in place: no output temporaries in `update`).
  /// @return kOk when last_ holds this tick's output, else why nothing advanced (the sample's
  ///         navigation check is then in held_check_)
  Status advance(const NavState<T>& nav, T dt_s) noexcept {
    // held_check_ is written on the held paths only (a tick that advances does not need it).
    if (!configured_ || source_ == PathSourceKind::kNone) {
      held_check_ = last_.navigation;
      return Status::kNotInitialized;
    }
    if (!isFinite(dt_s) || !(dt_s > T(0))) {
      held_check_ = last_.navigation;
      return isFinite(dt_s) ? Status::kInvalidParameter : Status::kNonFiniteInput;
    }
    const T elapsed_s = dt_s + held_s_;  // since the last tick that advanced
    const NavCheck<T> check = nav_.update(nav, elapsed_s);
    if (check.action == NavAction::kHold) {
      held_s_ = elapsed_s;
      held_check_ = check;
      return check.status == Status::kOk ? Status::kNonFiniteInput : check.status;
    }
    const Status s =
        source_ == PathSourceKind::kWaypoints ? waypointTick(check.nav, elapsed_s) : fieldTick(check.nav);
    if (s != Status::kOk) {
      held_s_ = elapsed_s;
      held_check_ = check;
      return s;
    }
    held_s_ = T(0);
    last_.navigation = check;
    last_.source = source_;
    // The sample is finite (the navigation check holds any other), so is the reference
    // (guidance checks its output) and dt was checked above: the autopilot's own input
    // checks would only repeat these.
    const bool commanded = control_.updatePrechecked(last_.reference, check.nav, elapsed_s);
    last_.command = control_.lastCommand();
    if (!commanded) {
      last_.command.status = Status::kNonFiniteInput;  // overflowed: the last command, held
    }
    last_.status = isValid(last_.command.status) ? last_.guidance.status : last_.command.status;
    return Status::kOk;
  }

  /// LOS guidance on the waypoint path into last_.guidance and last_.reference.
  /// Precondition (what `advance` has checked): nav finite, dt_s finite and > 0.
  Status waypointTick(const NavState<T>& nav, T dt_s) noexcept {
    const Status s = los_.updatePrechecked(nav.pos_ned, dt_s);
    if (!isValid(s)) {
      return s;
    }
    const LosOutput<T>& g = los_.lastOutput();
    last_.guidance = g;
    last_.reference.heading_rad = g.heading_rad;
    last_.reference.pitch_rad = g.pitch_rad;
    last_.reference.speed_mps = g.speed_mps;
    last_.reference.depth_m = legDepth(g.segment, g.along_track_fraction);
    return Status::kOk;
  }

  /// The line or orbit field into last_.guidance and last_.reference. The distance flown is
  /// the sum of the steps between the positions fed to the tick.
  Status fieldTick(const NavState<T>& nav) noexcept {
    if constexpr (!kHasFields) {
      static_cast<void>(nav);
      return Status::kNotInitialized;  // not reached: no field can be set
    } else {
      const PathFieldOutput<T> f = fieldCompute(nav.pos_ned);
      if (f.status != Status::kOk) {
        return f.status;
      }
      const T flown_m = flown_m_ + (has_position_ ? (nav.pos_ned - last_position_).norm() : T(0));
      // Finite errors can still square past the scalar's range (float: |e| > 1.8e19 m): hold,
      // as LOS guidance does, rather than output an infinite V_e or distance flown.
      const T lyapunov = lyapunovValue(f.cross_track_m, f.depth_error_m);
      if (!allFinite(flown_m, lyapunov)) {
        return Status::kNonFiniteInput;
      }
      flown_m_ = flown_m;
      last_position_ = nav.pos_ned;
      has_position_ = true;
      const bool finished = flown_m_ >= field_length_m_;
      LosOutput<T>& g = last_.guidance;
      g.heading_rad = headingForCourse(f.course_rad, nav.surge_mps, nav.sway_mps);
      g.pitch_rad = f.pitch_rad;
      g.speed_mps = params_.guidance.default_speed_mps;
      g.segment = 0;
      g.path_azimuth_rad = f.course_rad;
      g.along_track_m = flown_m_;
      g.cross_track_m = f.cross_track_m;
      g.vertical_track_m = f.depth_error_m;
      // Finished: 1, not flown / length, which overflows for a length as short as a denormal.
      g.along_track_fraction = finished ? T(1) : flown_m_ / field_length_m_;
      g.lyapunov = lyapunov;
      g.switched = finished && !g.finished;
      g.finished = finished;
      g.status = finished ? Status::kFinished : Status::kOk;
      last_.reference.heading_rad = g.heading_rad;
      last_.reference.pitch_rad = f.pitch_rad;
      last_.reference.speed_mps = g.speed_mps;
      last_.reference.depth_m = fieldDepth();
      return Status::kOk;
    }
  }

  static constexpr bool kHasFields = Features::kLineField || Features::kOrbitField;

  /// The active field's output at pos_ned.
  PathFieldOutput<T> fieldCompute(const Vec3<T>& pos_ned) noexcept {
    if constexpr (Features::kLineField && Features::kOrbitField) {
      return source_ == PathSourceKind::kLineField ? line_.compute(pos_ned) : orbit_.compute(pos_ned);
    } else if constexpr (Features::kLineField) {
      return line_.compute(pos_ned);
    } else if constexpr (Features::kOrbitField) {
      return orbit_.compute(pos_ned);
    } else {
      static_cast<void>(pos_ned);
      return PathFieldOutput<T>{};
    }
  }
  /// Depth the active field holds, NED z [m].
  T fieldDepth() const noexcept {
    if constexpr (Features::kLineField && Features::kOrbitField) {
      return source_ == PathSourceKind::kLineField ? line_.origin().z() : orbit_.centre().z();
    } else if constexpr (Features::kLineField) {
      return line_.origin().z();
    } else if constexpr (Features::kOrbitField) {
      return orbit_.centre().z();
    } else {
      return T(0);
    }
  }

  /// The output of a tick that did not advance: an unlikely path, marked cold (compiled for
  /// size, out of the tick's way).
  [[gnu::cold]] Output held(Status status) const noexcept {
    Output out = last_;
    out.navigation = held_check_;
    out.status = status;
    out.guidance.status = status;
    out.command.status = status;
    out.guidance.switched = false;
    return out;
  }

  Params params_{};                     ///< accepted parameters
  bool configured_{false};              ///< setParams has succeeded once
  PathSourceKind source_{PathSourceKind::kNone};  ///< active path source
  NavMonitor<T> nav_{};                 ///< navigation-health check
  LosGuidance<T, N> los_{};             ///< waypoint guidance
  detail::StageIf<Features::kLineField, LineField<T>> line_{};     ///< line field
  detail::StageIf<Features::kOrbitField, OrbitField<T>> orbit_{};  ///< orbit field
  T field_length_m_{T(0)};              ///< length of the field mission [m]
  T flown_m_{T(0)};                     ///< distance flown on the field mission [m]
  Vec3<T> last_position_{Vec3<T>::Zero()};  ///< last position fed to a field tick, NED [m]
  bool has_position_{false};            ///< last_position_ is set
  T held_s_{T(0)};                      ///< time of the held calls since the last tick that advanced [s]
  NavCheck<T> held_check_{};            ///< navigation check of the last held call
  Control control_{};                   ///< controller stage
  Output last_{};                       ///< last valid output (held on bad input)
};

}  // namespace auvlos
