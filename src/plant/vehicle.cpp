// The vehicle registry: each model's construction, control allocation and actuator readout,
// and the run-time plant over them (see include/auvlos/sim/plant/vehicle.hpp).
#include "auvlos/sim/plant/vehicle.hpp"

#include <type_traits>
#include <variant>

namespace auvlos::sim {
namespace {

/// What a run needs of a model beyond BasicPlant's traits. One specialisation per model:
///   static Model make(const VehicleConfig&);
///   static Command allocate(const Model&, const ActuatorCommand& generalised) noexcept;
///   static void read(const Model&, const State&, ActuatorReadout&) noexcept;   (states)
///   static void readCommand(const Command&, ActuatorReadout&) noexcept;        (fin commands)
template <class Vehicle>
struct VehicleTraits;

// The REMUS 100's fins in the torpedo's per-fin convention: (δ_r, −δ_r, −δ_s, δ_s).
std::array<double, 4> remusFins(double rudder_rad, double stern_plane_rad) noexcept {
  return {rudder_rad, -rudder_rad, -stern_plane_rad, stern_plane_rad};
}

template <>
struct VehicleTraits<Remus100Vehicle> {
  static Remus100Model make(const VehicleConfig& c) { return makeRemus100(c.params); }
  // Its actuators are the generalised ones.
  static ActuatorCommand allocate(const Remus100Model& /*m*/, const ActuatorCommand& g) noexcept { return g; }
  static void read(const Remus100Model& /*m*/, const PlantState& s, ActuatorReadout& out) noexcept {
    out.fin_rad = remusFins(s.rudder_rad, s.stern_plane_rad);
    out.rudder_rad = s.rudder_rad;
    out.stern_plane_rad = s.stern_plane_rad;
    out.rpm = s.rpm;
  }
  static void readCommand(const ActuatorCommand& c, ActuatorReadout& out) noexcept {
    out.fin_cmd_rad = remusFins(c.rudder_rad, c.stern_plane_rad);
  }
};

template <>
struct VehicleTraits<TorpedoVehicle> {
  static TorpedoModel make(const VehicleConfig& c) { return makeTorpedo(c.torpedo); }
  static TorpedoCommand allocate(const TorpedoModel& m, const ActuatorCommand& g) noexcept {
    return sim::allocate(m, g);
  }
  // The generalised deflections the fins realise: the least-squares inverse of the allocation
  // δ_k = −sin φ_k δ_r + cos φ_k δ_s (exact when the fins follow it).
  static void read(const TorpedoModel& m, const TorpedoState& s, ActuatorReadout& out) noexcept {
    double yaw = 0.0;
    double yaw_norm = 0.0;
    double pitch = 0.0;
    double pitch_norm = 0.0;
    for (std::size_t k = 0; k < s.fin_rad.size(); ++k) {
      yaw -= m.fin_sin[k] * s.fin_rad[k];
      yaw_norm += m.fin_sin[k] * m.fin_sin[k];
      pitch += m.fin_cos[k] * s.fin_rad[k];
      pitch_norm += m.fin_cos[k] * m.fin_cos[k];
    }
    out.fin_rad = s.fin_rad;
    out.rudder_rad = yaw_norm > 0.0 ? yaw / yaw_norm : 0.0;
    out.stern_plane_rad = pitch_norm > 0.0 ? pitch / pitch_norm : 0.0;
    out.rpm = s.rpm;
  }
  static void readCommand(const TorpedoCommand& c, ActuatorReadout& out) noexcept { out.fin_cmd_rad = c.fin_rad; }
};

}  // namespace

const char* toString(VehicleModel m) noexcept {
  switch (m) {
    case VehicleModel::kRemus100: return "remus100";
    case VehicleModel::kTorpedo: return "torpedo";
  }
  return "unknown";
}

// The registered models, in VehicleModel order.
struct VehiclePlant::Impl {
  using Plants = std::variant<BasicPlant<Remus100Vehicle>, BasicPlant<TorpedoVehicle>>;
  Plants plant;

  template <class Vehicle>
  static Plants build(const VehicleConfig& c, const IntegratorOptions& o) {
    return Plants{std::in_place_type<BasicPlant<Vehicle>>, VehicleTraits<Vehicle>::make(c), o};
  }
  static Plants build(const VehicleConfig& c, const IntegratorOptions& o) {
    switch (c.model) {
      case VehicleModel::kTorpedo: return build<TorpedoVehicle>(c, o);
      case VehicleModel::kRemus100: break;
    }
    return build<Remus100Vehicle>(c, o);
  }
};

namespace {
template <class P>
using TraitsOf = VehicleTraits<typename std::decay_t<P>::VehicleType>;
}  // namespace

VehiclePlant::VehiclePlant(const VehicleConfig& config, const IntegratorOptions& options)
    : impl_(new Impl{Impl::build(config, options)}) {}

VehiclePlant::~VehiclePlant() = default;

PlantStatus VehiclePlant::setState(const Vec6<double>& eta, const Vec6<double>& nu) noexcept {
  return std::visit(
      [&](auto& p) {
        typename std::decay_t<decltype(p)>::State s{};
        s.eta = eta;
        s.nu = nu;
        return p.setState(s);
      },
      impl_->plant);
}

PlantStatus VehiclePlant::step(const ActuatorCommand& generalised, const Current& current, double dt_s) noexcept {
  return std::visit(
      [&](auto& p) {
        using Traits = TraitsOf<decltype(p)>;
        return p.step(Traits::allocate(p.model(), generalised), current, dt_s);
      },
      impl_->plant);
}

VehicleModel VehiclePlant::model() const noexcept { return static_cast<VehicleModel>(impl_->plant.index()); }

const Vec6<double>& VehiclePlant::eta() const noexcept {
  return std::visit([](const auto& p) -> const Vec6<double>& { return p.state().eta; }, impl_->plant);
}

const Vec6<double>& VehiclePlant::nu() const noexcept {
  return std::visit([](const auto& p) -> const Vec6<double>& { return p.state().nu; }, impl_->plant);
}

ActuatorReadout VehiclePlant::actuators(const ActuatorCommand& generalised) const noexcept {
  ActuatorReadout out;
  std::visit(
      [&](const auto& p) {
        using Traits = TraitsOf<decltype(p)>;
        Traits::read(p.model(), p.state(), out);
        Traits::readCommand(Traits::allocate(p.model(), generalised), out);
      },
      impl_->plant);
  return out;
}

}  // namespace auvlos::sim
