/// @file
/// Fixed-capacity waypoint list for LOS guidance: no heap, every insertion validated.
#pragma once

#include <array>
#include <cstddef>

#include "auvlos/config.hpp"
#include "auvlos/math/finite.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace auvlos {

/// Waypoints in NED [m], each with an optional speed [m/s], capacity N fixed at compile time.
///
/// Invariant: every stored position is finite and at least `minSegmentLength()` from its
/// predecessor; every stored speed is finite and > 0 or absent. A rejected `add` leaves the
/// path unchanged.
template <class T, std::size_t N>
class WaypointPath {
  static_assert(kIsScalar<T>, "auvlos: scalar must be float or double");
  static_assert(N >= 2, "auvlos: a path needs room for at least two waypoints");

 public:
  static constexpr T kDefaultMinSegmentLength{T(1e-3)};  ///< shorter is degenerate [m]

  /// An empty path. Unused capacity is zeroed so that copies never read indeterminate values.
  WaypointPath() noexcept {
    for (Vec3<T>& p : pos_ned_) {
      p.setZero();
    }
  }

  /// Append a waypoint without its own speed (the guidance default applies).
  /// @param pos_ned waypoint position in NED [m]
  /// @return kOk, kNonFiniteInput, kDegenerateSegment or kCapacityExceeded
  [[nodiscard]] Status add(const Vec3<T>& pos_ned) noexcept { return insert(pos_ned, kNoSpeed); }

  /// Append a waypoint with the speed to hold on the leg that ends at it.
  /// @param speed_mps desired surge speed, finite and > 0 [m/s]
  [[nodiscard]] Status add(const Vec3<T>& pos_ned, T speed_mps) noexcept {
    if (!isFinite(speed_mps) || !(speed_mps > T(0))) {
      return isFinite(speed_mps) ? Status::kInvalidParameter : Status::kNonFiniteInput;
    }
    return insert(pos_ned, speed_mps);
  }

  /// Set the minimum distance between consecutive waypoints [m] (> 0, finite).
  /// Only affects later insertions; an empty path is required so the invariant holds.
  [[nodiscard]] Status setMinSegmentLength(T length_m) noexcept {
    if (!isFinite(length_m) || !(length_m > T(0))) {
      return Status::kInvalidParameter;
    }
    if (size_ != 0) {
      return Status::kInvalidParameter;
    }
    min_segment_length_ = length_m;
    return Status::kOk;
  }

  /// Remove every waypoint (keeps the minimum segment length).
  void clear() noexcept { size_ = 0; }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return N; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  /// Following needs at least two waypoints.
  [[nodiscard]] bool isFollowable() const noexcept { return size_ >= 2; }
  [[nodiscard]] T minSegmentLength() const noexcept { return min_segment_length_; }

  /// Position of waypoint i in NED [m]. Precondition: i < size().
  [[nodiscard]] const Vec3<T>& position(std::size_t i) const noexcept {
    AUVLOS_ASSERT(i < size_);
    return pos_ned_[i];
  }
  /// True when waypoint i carries its own speed. Precondition: i < size().
  [[nodiscard]] bool hasSpeed(std::size_t i) const noexcept {
    AUVLOS_ASSERT(i < size_);
    return speed_mps_[i] > T(0);
  }
  /// Speed of waypoint i [m/s], or `fallback_mps` when it has none. Precondition: i < size().
  [[nodiscard]] T speedOr(std::size_t i, T fallback_mps) const noexcept {
    return hasSpeed(i) ? speed_mps_[i] : fallback_mps;
  }

  /// Length of the shortest segment [m]; 0 when there is no segment.
  [[nodiscard]] T shortestSegment() const noexcept {
    T shortest = T(0);
    for (std::size_t i = 1; i < size_; ++i) {
      const T len = (pos_ned_[i] - pos_ned_[i - 1]).norm();
      shortest = (i == 1 || len < shortest) ? len : shortest;
    }
    return shortest;
  }

  /// Total length of the polyline [m].
  [[nodiscard]] T length() const noexcept {
    T total = T(0);
    for (std::size_t i = 1; i < size_; ++i) {
      total += (pos_ned_[i] - pos_ned_[i - 1]).norm();
    }
    return total;
  }

 private:
  static constexpr T kNoSpeed{T(-1)};  ///< marks "no speed of its own"

  Status insert(const Vec3<T>& pos_ned, T speed_mps) noexcept {
    if (!isFinite(pos_ned)) {
      return Status::kNonFiniteInput;
    }
    if (size_ >= N) {
      return Status::kCapacityExceeded;
    }
    if (size_ > 0 && (pos_ned - pos_ned_[size_ - 1]).norm() < min_segment_length_) {
      return Status::kDegenerateSegment;
    }
    pos_ned_[size_] = pos_ned;
    speed_mps_[size_] = speed_mps;
    ++size_;
    return Status::kOk;
  }

  std::array<Vec3<T>, N> pos_ned_;                    ///< waypoint positions, NED [m]
  std::array<T, N> speed_mps_{};                      ///< per-waypoint speed, kNoSpeed if none [m/s]
  std::size_t size_{0};                               ///< number of stored waypoints
  T min_segment_length_{kDefaultMinSegmentLength};    ///< minimum spacing [m]
};

}  // namespace auvlos
