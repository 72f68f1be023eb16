/// @file
/// NavFaultInjector: noise, then the scheduled faults in list order.
#include "auvlos/sim/nav/nav_faults.hpp"

#include <limits>

namespace auvlos::sim {

const char* toString(NavFaultType t) noexcept {
  switch (t) {
    case NavFaultType::kDrop: return "drop";
    case NavFaultType::kFreeze: return "freeze";
    case NavFaultType::kNan: return "nan";
    case NavFaultType::kJump: return "jump";
  }
  return "unknown";
}

NavFaultInjector::NavFaultInjector(const NavigationConfig& config, std::uint32_t seed)
    : config_(config),
      rng_(seed ^ 0x9e3779b9u),  // a stream apart from the current model's
      frozen_(config.faults.size(), false),
      frozen_pos_(config.faults.size(), Vec3<double>::Zero()) {}

bool NavFaultInjector::faultActive(double t_s) const {
  for (const auto& f : config_.faults) {
    if (active(f, t_s)) {
      return true;
    }
  }
  return false;
}

NavState<double> NavFaultInjector::sample(double t_s, const NavState<double>& truth) {
  NavState<double> s = truth;
  // Noise is drawn every tick, faulted or not, so a fault does not shift the noise sequence.
  // Without noise nothing is drawn (the draws would be multiplied by zero); with either
  // deviation non-zero all four are drawn, so each channel's sequence does not depend on
  // whether the other one is zero.
  if (config_.noise_pos_m != 0.0 || config_.noise_heading_rad != 0.0) {
    const Vec3<double> noise(unit_(rng_), unit_(rng_), unit_(rng_));
    const double heading_noise = unit_(rng_);
    s.pos_ned += config_.noise_pos_m * noise;
    s.heading_rad += config_.noise_heading_rad * heading_noise;
  }
  bool dropped = false;
  for (std::size_t i = 0; i < config_.faults.size(); ++i) {
    const NavFault& f = config_.faults[i];
    if (!active(f, t_s)) {
      frozen_[i] = false;
      continue;
    }
    switch (f.type) {
      case NavFaultType::kDrop: dropped = true; break;
      case NavFaultType::kFreeze:
        if (!frozen_[i]) {
          frozen_[i] = true;
          frozen_pos_[i] = s.pos_ned;
        }
        s.pos_ned = frozen_pos_[i];
        break;
      case NavFaultType::kNan: s.pos_ned.x() = std::numeric_limits<double>::quiet_NaN(); break;
      case NavFaultType::kJump: s.pos_ned += f.offset_m; break;
    }
  }
  if (dropped && has_delivered_) {
    return delivered_;
  }
  delivered_ = s;
  has_delivered_ = true;
  return s;
}

}  // namespace auvlos::sim
