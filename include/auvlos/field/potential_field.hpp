/// @file
/// Artificial potential field of one goal and up to MaxObstacles spherical obstacles
/// (seed §2, eq. 1–2; Khatib 1986; Choset et al. 2005, ch. 4).
///
///   U(q) = U_att(q) + sum_j U_rep,j(q),     F(q) = -grad U(q)          (seed eq. 1, 2)
///
/// U_att is quadratic within d* of the goal and conic beyond; U_rep,j = ½ eta (1/rho_j - 1/rho0)²
/// inside the influence distance rho0, where rho_j is the distance to obstacle j's SURFACE
/// (centre distance minus radius). See `potential_terms.hpp` for the formulas and units.
/// Obstacles are spheres in 3-D; with all z equal they act as circles in the plane.
///
/// The field has local minima (seed §2.3, Fig. 3): where the attraction and the sum of the
/// repulsions cancel away from the goal. The planner (`planner/field_planner.hpp`) detects
/// them and reports `Status::kLocalMinimum`.
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include "auvlos/config.hpp"
#include "auvlos/field/potential_terms.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/math/saturation.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Gains of the potential field. All must be finite and > 0. The defaults are for a vehicle
/// planning around obstacles of metres to tens of metres over a few hundred metres (the
/// simulator's planner scenarios use them as they are).
template <class T>
struct PotentialFieldParams {
  T attractive_gain{T(1)};        ///< zeta [1/m^2]
  T switch_distance_m{T(50)};     ///< d*: quadratic inside, conic beyond [m]
  T repulsive_gain{T(5000)};      ///< eta [m^2]
  T influence_distance_m{T(30)};  ///< rho0: no repulsion farther than this from a surface [m]
};

/// A spherical obstacle in NED.
template <class T>
struct SphereObstacle {
  Vec3<T> centre_ned{Vec3<T>::Zero()};  ///< centre, NED [m]
  T radius_m{T(1)};                      ///< radius, > 0 [m]
};

/// The field at one point, for the planner and for plotting (seed Fig. 1–3).
template <class T>
struct PotentialFieldSample {
  T potential{T(0)};                     ///< U = U_att + U_rep [-]
  Vec3<T> force_ned{Vec3<T>::Zero()};    ///< F = -grad U, NED [1/m]
  Vec3<T> attractive_force_ned{Vec3<T>::Zero()};  ///< -grad U_att alone, NED [1/m]
  T clearance_m{T(0)};                   ///< distance to the nearest obstacle surface, < 0 inside [m]
  Status status{Status::kNotInitialized};  ///< kOk, kNonFiniteInput or kNotInitialized (no goal)
};

/// Potential field with a fixed obstacle capacity. No heap.
///
/// Invariant: the parameters are valid; every obstacle is finite with radius > 0; when a goal
/// is set it lies outside every obstacle (setters that would break this are rejected).
template <class T, std::size_t MaxObstacles>
class PotentialField {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  static_assert(MaxObstacles >= 1, "auvlos: room for at least one obstacle");

 public:
  using Params = PotentialFieldParams<T>;
  using Obstacle = SphereObstacle<T>;
  using Sample = PotentialFieldSample<T>;

  /// Surface distances below this are clamped: U_rep grows as 1/rho² and is infinite on the
  /// surface; the clamp keeps samples inside an obstacle finite (for plots) [m].
  static constexpr T kMinSurfaceDistance{T(1e-3)};
  /// Closer to an obstacle's centre the outward direction is undefined; north is used [m].
  static constexpr T kMinCentreDistance{T(1e-6)};
  /// Clearance reported when there are no obstacles [m].
  static constexpr T kNoObstacleClearance{std::numeric_limits<T>::max()};

  /// Replace the gains. @return kOk, or kNonFiniteInput / kInvalidParameter (nothing changed).
  [[nodiscard]] Status setParams(const Params& p) noexcept {
    if (!allFinite(p.attractive_gain, p.switch_distance_m, p.repulsive_gain, p.influence_distance_m)) {
      return Status::kNonFiniteInput;
    }
    if (!(p.attractive_gain > T(0)) || !(p.switch_distance_m > T(0)) || !(p.repulsive_gain > T(0)) ||
        !(p.influence_distance_m > T(0))) {
      return Status::kInvalidParameter;
    }
    params_ = p;
    return Status::kOk;
  }

  /// Set the goal (the attractive minimum).
  /// @param goal_ned goal position, NED [m]
  /// @return kOk, kNonFiniteInput, or kInvalidParameter when it lies inside an obstacle
  [[nodiscard]] Status setGoal(const Vec3<T>& goal_ned) noexcept {
    if (!isFinite(goal_ned)) {
      return Status::kNonFiniteInput;
    }
    if (clearance(goal_ned) <= T(0)) {
      return Status::kInvalidParameter;
    }
    goal_ned_ = goal_ned;
    has_goal_ = true;
    return Status::kOk;
  }

  /// Add a spherical obstacle.
  /// @param centre_ned centre, NED [m]
  /// @param radius_m radius, > 0 [m]
  /// @return kOk, kNonFiniteInput, kInvalidParameter (radius <= 0, or it would contain the goal),
  ///         kCapacityExceeded; on error nothing changed
  [[nodiscard]] Status addObstacle(const Vec3<T>& centre_ned, T radius_m) noexcept {
    if (!isFinite(centre_ned) || !isFinite(radius_m)) {
      return Status::kNonFiniteInput;
    }
    if (!(radius_m > T(0))) {
      return Status::kInvalidParameter;
    }
    if (has_goal_ && surfaceDistance<T>(goal_ned_ - centre_ned, radius_m) <= T(0)) {
      return Status::kInvalidParameter;
    }
    if (count_ >= MaxObstacles) {
      return Status::kCapacityExceeded;
    }
    obstacles_[count_] = Obstacle{centre_ned, radius_m};
    ++count_;
    return Status::kOk;
  }

  /// Remove every obstacle (keeps the goal and the gains).
  void clearObstacles() noexcept { count_ = 0; }

  [[nodiscard]] const Params& params() const noexcept { return params_; }
  [[nodiscard]] bool hasGoal() const noexcept { return has_goal_; }
  /// Goal, NED [m]; the origin until one is set.
  [[nodiscard]] const Vec3<T>& goal() const noexcept { return goal_ned_; }
  [[nodiscard]] std::size_t obstacleCount() const noexcept { return count_; }
  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return MaxObstacles; }
  /// Obstacle i. Precondition: i < obstacleCount().
  [[nodiscard]] const Obstacle& obstacle(std::size_t i) const noexcept {
    AUVLOS_ASSERT(i < count_);
    return obstacles_[i];
  }

  /// U and F at one point (a plot samples a grid by calling this per node).
  /// @param pos_ned query point, NED [m]
  [[nodiscard]] Sample evaluate(const Vec3<T>& pos_ned) const noexcept {
    Sample out;
    if (!isFinite(pos_ned)) {
      out.status = Status::kNonFiniteInput;
      return out;
    }
    if (!has_goal_) {
      out.status = Status::kNotInitialized;
      return out;
    }
    const Vec3<T> to_goal = pos_ned - goal_ned_;
    out.potential = attractivePotential(to_goal.norm(), params_.attractive_gain, params_.switch_distance_m);
    out.attractive_force_ned = -attractiveGradient(to_goal, params_.attractive_gain, params_.switch_distance_m);
    out.force_ned = out.attractive_force_ned;
    out.clearance_m = kNoObstacleClearance;
    for (std::size_t j = 0; j < count_; ++j) {
      const Vec3<T> offset = pos_ned - obstacles_[j].centre_ned;
      const T rho = surfaceDistance(offset, obstacles_[j].radius_m);
      out.clearance_m = rho < out.clearance_m ? rho : out.clearance_m;
      const T rho_clamped = rho > kMinSurfaceDistance ? rho : kMinSurfaceDistance;
      out.potential += repulsivePotential(rho_clamped, params_.repulsive_gain, params_.influence_distance_m);
      const T magnitude = repulsiveForceMagnitude(rho_clamped, params_.repulsive_gain, params_.influence_distance_m);
      out.force_ned += magnitude * outwardDirection(offset);
    }
    out.status = Status::kOk;
    return out;
  }

  /// Distance from a point to the nearest obstacle surface, < 0 inside one [m];
  /// `kNoObstacleClearance` without obstacles.
  [[nodiscard]] T clearance(const Vec3<T>& pos_ned) const noexcept {
    T nearest = kNoObstacleClearance;
    for (std::size_t j = 0; j < count_; ++j) {
      const T rho = surfaceDistance<T>(pos_ned - obstacles_[j].centre_ned, obstacles_[j].radius_m);
      nearest = rho < nearest ? rho : nearest;
    }
    return nearest;
  }

  /// Smallest distance from the straight segment a-b to any obstacle surface, < 0 when the
  /// segment cuts an obstacle [m]; `kNoObstacleClearance` without obstacles.
  [[nodiscard]] T segmentClearance(const Vec3<T>& a_ned, const Vec3<T>& b_ned) const noexcept {
    T nearest = kNoObstacleClearance;
    for (std::size_t j = 0; j < count_; ++j) {
      const Vec3<T> closest = closestPointOnSegment(a_ned, b_ned, obstacles_[j].centre_ned);
      const T rho = surfaceDistance<T>(closest - obstacles_[j].centre_ned, obstacles_[j].radius_m);
      nearest = rho < nearest ? rho : nearest;
    }
    return nearest;
  }

 private:
  static Vec3<T> outwardDirection(const Vec3<T>& offset) noexcept {
    const T n = offset.norm();
    return n > kMinCentreDistance ? Vec3<T>(offset / n) : Vec3<T>::UnitX();
  }

  static Vec3<T> closestPointOnSegment(const Vec3<T>& a, const Vec3<T>& b, const Vec3<T>& p) noexcept {
    const Vec3<T> ab = b - a;
    const T len2 = ab.squaredNorm();
    if (!(len2 > T(0))) {
      return a;
    }
    const T t = clamp((p - a).dot(ab) / len2, T(0), T(1));
    return a + t * ab;
  }

  Params params_{};                              ///< gains (valid)
  std::array<Obstacle, MaxObstacles> obstacles_{};  ///< obstacles [0, count_)
  std::size_t count_{0};                         ///< number of obstacles
  Vec3<T> goal_ned_{Vec3<T>::Zero()};            ///< goal, NED [m]
  bool has_goal_{false};                         ///< a goal has been set
};

}  // namespace auvlos
