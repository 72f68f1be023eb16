/// @file
/// The vehicle a run flies, chosen at run time: the registered models, each with its
/// actuators and its control allocation from the autopilot's generalised command (rudder
/// δ_r, stern plane δ_s in REMUS signs, propeller rpm) onto them.
///
/// Adding a model: write its file (parameters, model, State/Command, derivative, a traits
/// type for BasicPlant and its instantiation, as torpedo.hpp/.cpp), then register it in
/// src/plant/vehicle.cpp (a VehicleModel value, its name, and a VehicleTraits
/// specialisation: how to build it, its allocation and its actuator readout) and in the scenario loader's `vehicle.model`.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "auvlos/sim/plant/current.hpp"
#include "auvlos/sim/plant/plant.hpp"
#include "auvlos/sim/plant/remus100.hpp"
#include "auvlos/sim/plant/torpedo.hpp"
#include "auvlos/types.hpp"

namespace auvlos::sim {

/// The registered vehicle models.
enum class VehicleModel : std::uint8_t {
  kRemus100,  ///< REMUS 100 (remus100.hpp): rudder, stern plane, propeller
  kTorpedo,   ///< torpedo-shaped AUV with four fins (torpedo.hpp)
};

/// Stable name of a model (the scenario's `vehicle.model`).
const char* toString(VehicleModel m) noexcept;

/// The constants of the vehicle to fly: the chosen model and the parameters of each model.
struct VehicleConfig {
  VehicleModel model{VehicleModel::kRemus100};  ///< which model flies
  Remus100Params params{};                      ///< the REMUS 100's constants
  TorpedoParams torpedo{};                      ///< the torpedo's constants
};

/// A vehicle's actuators as the log and the plots show them. Every registered vehicle is
/// torpedo-shaped with four tail fins and a propeller: fin k is given in the torpedo's
/// per-fin convention (torpedo.hpp; the REMUS 100's rudder pair is fins 1 and 2, moved as
/// (δ_r, −δ_r), its stern-plane pair fins 3 and 4, moved as (−δ_s, δ_s)).
struct ActuatorReadout {
  std::array<double, 4> fin_rad{};      ///< fin states δ_1 … δ_4 [rad]
  std::array<double, 4> fin_cmd_rad{};  ///< fin commands after the allocation [rad]
  double rudder_rad{0.0};               ///< the rudder deflection δ_r the fins realise [rad]
  double stern_plane_rad{0.0};          ///< the stern-plane deflection δ_s the fins realise [rad]
  double rpm{0.0};                      ///< propeller state n [rpm]
};

/// A vehicle's plant behind one interface: the generalised command in, each actuator's
/// state and allocated command out. Allocation-free per step.
class VehiclePlant {
 public:
  /// @throws std::invalid_argument for invalid parameters (from the model's make function).
  VehiclePlant(const VehicleConfig& config, const IntegratorOptions& options);
  ~VehiclePlant();
  VehiclePlant(const VehiclePlant&) = delete;
  VehiclePlant& operator=(const VehiclePlant&) = delete;

  /// Set pose and velocity, actuators at rest; refused as BasicPlant::setState.
  [[nodiscard]] PlantStatus setState(const Vec6<double>& eta, const Vec6<double>& nu) noexcept;

  /// Allocate the generalised command onto the actuators and advance by dt_s [s].
  [[nodiscard]] PlantStatus step(const ActuatorCommand& generalised, const Current& current,
                                 double dt_s) noexcept;

  [[nodiscard]] VehicleModel model() const noexcept;
  [[nodiscard]] const Vec6<double>& eta() const noexcept;  ///< η [m, rad]
  [[nodiscard]] const Vec6<double>& nu() const noexcept;   ///< ν [m/s, rad/s]
  /// The actuator states now, and the fin commands `generalised` allocates to.
  [[nodiscard]] ActuatorReadout actuators(const ActuatorCommand& generalised) const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvlos::sim
