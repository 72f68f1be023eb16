/// @file
/// Compile-time feature sets of the tick: which heading laws, vertical modes and path sources
/// a `Mission` (and its `Autopilot`) compiles in. A stage left out is not instantiated, so its
/// code is not linked (the LQR heading law's DARE design is the large one); parameters that
/// select it are refused with Status::kFeatureNotBuilt.
///
/// The default, `AllFeatures`, is everything: what the simulator, the C API and the Python
/// module run. A firmware build names only what its mission flies, by deriving from
/// `AllFeatures` and switching features off (a derived constant hides the base's):
///
///   struct SmcWaypointFeatures : auvlos::AllFeatures {
///     static constexpr bool kLqrHeading = false;  // no DARE design linked
///     static constexpr bool kDepthHold = false;
///     static constexpr bool kLineField = false;
///     static constexpr bool kOrbitField = false;
///   };
///   auvlos::Mission<float, 8, SmcWaypointFeatures> mission;
///
/// Parameters of a left-out stage (e.g. `MissionParams::line` without kLineField) are neither
/// read nor checked; the parameters that select a stage (AutopilotParams::heading_law and
/// ::vertical, Mission::setLine / ::setOrbit) are what is refused.
#pragma once

#include <type_traits>

namespace auvlos {

/// Every feature compiled in (the default feature set).
struct AllFeatures {
  static constexpr bool kSmcHeading = true;  ///< HeadingLaw::kSmc, integral sliding mode
  static constexpr bool kLqrHeading = true;  ///< HeadingLaw::kLqr, with its DARE design
  static constexpr bool kDepthHold = true;   ///< VerticalControl::kDepth (kPitch is always in)
  static constexpr bool kLineField = true;   ///< Mission::setLine, the straight-line vector field
  static constexpr bool kOrbitField = true;  ///< Mission::setOrbit, the orbit vector field
};

/// A feature set for a firmware mission over waypoints with SMC heading and LOS pitch: what the
/// auvlos firmware demo flies (apps/firmware/common/gnc_config.hpp).
struct SmcWaypointFeatures : AllFeatures {
  static constexpr bool kLqrHeading = false;
  static constexpr bool kDepthHold = false;
  static constexpr bool kLineField = false;
  static constexpr bool kOrbitField = false;
};

namespace detail {

/// Stand-in member for a stage a feature set leaves out: no state, no code.
struct Omitted {};

/// `Stage` when `kBuilt`, else `Omitted`.
template <bool kBuilt, class Stage>
using StageIf = std::conditional_t<kBuilt, Stage, Omitted>;

/// Checks every feature set must pass.
template <class Features>
constexpr bool isFeatureSet() noexcept {
  return Features::kSmcHeading || Features::kLqrHeading;
}

}  // namespace detail

}  // namespace auvlos
