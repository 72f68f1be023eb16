/// @file
/// Landmark vector field over a fixed-capacity set of points (seed §3, eq. 3–5).
///
///   U_i(q) = |q_i - q|                                   (seed eq. 3)
///   U(q)   = sum_i |q_i - q|                             (seed eq. 4)
///   Q(q)   = grad U(q) = -sum_i (q_i - q) / |q_i - q|    (seed eq. 5)
///
/// Each term of -Q is a unit vector from q towards landmark i, so the flow along -Q/|-Q|
/// heads into the point set (seed Fig. 4: the field around a straight line sampled into
/// landmarks). U is convex; its minimum is the geometric median of the landmarks, where Q
/// vanishes and the direction is undefined.
/// Positions in NED [m]; U in [m]; Q is dimensionless.
#pragma once

#include <array>
#include <cstddef>

#include "auvlos/config.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// The landmark field at one point.
template <class T>
struct LandmarkFieldSample {
  T potential_m{T(0)};                      ///< U(q), sum of distances to the landmarks [m]
  Vec3<T> gradient_ned{Vec3<T>::Zero()};    ///< Q = grad U, NED [-]
  Vec3<T> direction_ned{Vec3<T>::Zero()};   ///< unit flow direction -Q/|Q|, NED [-]; zero unless kOk
  Status status{Status::kNotInitialized};   ///< kOk; kLocalMinimum where |Q| vanishes (direction zero);
                                            ///< kNonFiniteInput; kNotInitialized without landmarks
};

/// Landmark field with capacity MaxPoints. No heap.
/// Invariant: every stored landmark is finite.
template <class T, std::size_t MaxPoints>
class LandmarkField {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  static_assert(MaxPoints >= 1, "auvlos: room for at least one landmark");

 public:
  using Sample = LandmarkFieldSample<T>;

  /// At a landmark, |q_i - q| -> 0 and its unit term is undefined; closer than this the term
  /// is left out of Q (0 is in the subgradient of |q_i - q| there) [m].
  static constexpr T kSingularDistance{T(1e-6)};
  /// Below this |Q| the flow direction is undefined (the minimum of U) [-].
  static constexpr T kMinGradientNorm{T(1e-6)};

  /// Append a landmark. @return kOk, kNonFiniteInput or kCapacityExceeded (nothing changed).
  [[nodiscard]] Status add(const Vec3<T>& point_ned) noexcept {
    if (!isFinite(point_ned)) {
      return Status::kNonFiniteInput;
    }
    if (count_ >= MaxPoints) {
      return Status::kCapacityExceeded;
    }
    points_ned_[count_] = point_ned;
    ++count_;
    return Status::kOk;
  }

  /// Remove every landmark.
  void clear() noexcept { count_ = 0; }

  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return MaxPoints; }
  /// Landmark i, NED [m]. Precondition: i < size().
  [[nodiscard]] const Vec3<T>& point(std::size_t i) const noexcept {
    AUVLOS_ASSERT(i < count_);
    return points_ned_[i];
  }

  /// U, Q and the unit flow direction at q (seed eq. 4–5).
  /// @param pos_ned query point q, NED [m]
  [[nodiscard]] Sample evaluate(const Vec3<T>& pos_ned) const noexcept {
    Sample out;
    if (!isFinite(pos_ned)) {
      out.status = Status::kNonFiniteInput;
      return out;
    }
    if (count_ == 0) {
      out.status = Status::kNotInitialized;
      return out;
    }
    for (std::size_t i = 0; i < count_; ++i) {
      const Vec3<T> to_point = points_ned_[i] - pos_ned;
      const T distance = to_point.norm();
      out.potential_m += distance;
      if (distance > kSingularDistance) {
        out.gradient_ned -= to_point / distance;
      }
    }
    const T norm = out.gradient_ned.norm();
    if (norm < kMinGradientNorm) {
      out.status = Status::kLocalMinimum;
      return out;
    }
    out.direction_ned = -out.gradient_ned / norm;
    out.status = Status::kOk;
    return out;
  }

 private:
  std::array<Vec3<T>, MaxPoints> points_ned_{};  ///< landmarks [0, count_), NED [m]
  std::size_t count_{0};                         ///< number of landmarks
};

}  // namespace auvlos
