/// @file
/// The spelling of every scenario enum in the YAML file: one table per enum, shared by
/// the loader (parsing, docs) and `toString`.
#pragma once

#include <utility>
#include <vector>

#include "auvlos/sim/scenario/scenario.hpp"

namespace auvlos::sim::detail {

template <class E>
using Choices = std::vector<std::pair<const char*, E>>;

template <class E>
const Choices<E>& choices();

template <>
inline const Choices<LosLaw>& choices<LosLaw>() {
  static const Choices<LosLaw> c{{"los", LosLaw::kPlain}, {"ilos", LosLaw::kIntegral}, {"alos", LosLaw::kAdaptive}};
  return c;
}
template <>
inline const Choices<VerticalMode>& choices<VerticalMode>() {
  static const Choices<VerticalMode> c{{"coupled", VerticalMode::kCoupled},
                                       {"decoupled", VerticalMode::kDecoupled}};
  return c;
}
template <>
inline const Choices<SwitchRule>& choices<SwitchRule>() {
  static const Choices<SwitchRule> c{{"along_track", SwitchRule::kAlongTrackFraction},
                                     {"radius", SwitchRule::kAlongTrackDistance},
                                     {"sphere", SwitchRule::kAcceptanceSphere},
                                     {"wheel_over", SwitchRule::kWheelOver}};
  return c;
}
template <>
inline const Choices<HeadingLaw>& choices<HeadingLaw>() {
  static const Choices<HeadingLaw> c{{"smc", HeadingLaw::kSmc}, {"lqr", HeadingLaw::kLqr}};
  return c;
}
template <>
inline const Choices<VerticalControl>& choices<VerticalControl>() {
  static const Choices<VerticalControl> c{{"pitch", VerticalControl::kPitch}, {"depth", VerticalControl::kDepth}};
  return c;
}
template <>
inline const Choices<NavFaultType>& choices<NavFaultType>() {
  static const Choices<NavFaultType> c{{"drop", NavFaultType::kDrop},
                                       {"freeze", NavFaultType::kFreeze},
                                       {"nan", NavFaultType::kNan},
                                       {"jump", NavFaultType::kJump}};
  return c;
}
template <>
inline const Choices<Integrator>& choices<Integrator>() {
  static const Choices<Integrator> c{{"rk4", Integrator::kRk4}, {"dopri5", Integrator::kDopri5}};
  return c;
}
template <>
inline const Choices<FieldShape>& choices<FieldShape>() {
  static const Choices<FieldShape> c{{"line", FieldShape::kLine}, {"orbit", FieldShape::kOrbit}};
  return c;
}
template <>
inline const Choices<PathSource>& choices<PathSource>() {
  static const Choices<PathSource> c{{"waypoints", PathSource::kWaypoints},
                                     {"planner", PathSource::kPlanner},
                                     {"path_field", PathSource::kPathField}};
  return c;
}
template <>
inline const Choices<VehicleModel>& choices<VehicleModel>() {
  static const Choices<VehicleModel> c{{toString(VehicleModel::kRemus100), VehicleModel::kRemus100},
                                       {toString(VehicleModel::kTorpedo), VehicleModel::kTorpedo}};
  return c;
}
template <>
inline const Choices<FinSpeed>& choices<FinSpeed>() {
  static const Choices<FinSpeed> c{{"published", FinSpeed::kSumOfSquares}, {"projected", FinSpeed::kProjected}};
  return c;
}

template <class E>
const char* nameOf(E value) noexcept {
  for (const auto& [name, v] : choices<E>()) {
    if (v == value) {
      return name;
    }
  }
  return "unknown";
}

}  // namespace auvlos::sim::detail
