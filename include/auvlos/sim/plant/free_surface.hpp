/// @file
/// The free surface z = 0 as the plant sees it: how much of the hull, and of its fins and
/// propeller at the tail, is under water. A pure function of depths, kept apart from the
/// vehicle model so that any hull shape can use it.
///
/// Model: the hull's cross-section is a circle of radius r (the REMUS 100's is, d = 0.19 m);
/// at a depth z of its centre (NED, z > 0 below the surface) the submerged share of the
/// section is the circular segment below z = 0 over pi r^2 (the strip model of a slender hull
/// near the surface, e.g. Fossen 2021 §4.1 on partly submerged bodies, with the waterline
/// level along the hull):
///   f(z) = 0 for z <= -r, 1 for z >= r, else (acos(-h) + h sqrt(1 - h^2)) / pi, h = z / r.
/// What scales with it: buoyancy with f at the hull's centre (the displaced volume), the
/// propeller thrust and torque and the fin forces with f at the tail, where they are. Added
/// mass, damping and hull drag are kept as submerged (a slight overestimate of the drag of a
/// hull partly out of the water). Waves are not modelled. Fully submerged (z >= r) every
/// factor is exactly 1, so the submerged model is unchanged bit for bit.
#pragma once

namespace auvlos::sim {

/// Submerged share of a circular section of `radius_m` whose centre is `depth_m` below the
/// free surface (NED depth, > 0 under water) [-], in [0, 1].
/// Precondition: radius_m > 0. Non-finite depths give a non-finite result.
double submergedFraction(double depth_m, double radius_m) noexcept;

/// How much of the vehicle works as under water.
struct SurfaceImmersion {
  double hull{1.0};  ///< submerged share at the hull's centre: scales buoyancy [-]
  double tail{1.0};  ///< submerged share at the tail: scales fin forces and thrust [-]
};

/// The immersion of a hull of `radius_m` with its centre at `centre_depth_m` and its tail
/// (fins, propeller) at `tail_depth_m` [m, NED depth].
SurfaceImmersion surfaceImmersion(double centre_depth_m, double tail_depth_m, double radius_m) noexcept;

}  // namespace auvlos::sim
