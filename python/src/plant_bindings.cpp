/// @file
/// The REMUS 100 plant and the scenario's current from Python, for loops closed in Python.
#include <string>

#include "auvlos/sim/plant/plant.hpp"
#include "bindings.hpp"
#include "scenario_handle.hpp"

namespace auvlos::python {

namespace {

class PyPlant {
 public:
  explicit PyPlant(const ScenarioHandle& h)
      : plant_(sim::makeRemus100(remusParamsOf(h.scenario)), integratorOf(h.scenario)) {
    setState(initialStateOf(h.scenario));
  }
  void setState(const sim::PlantState& x) {
    const sim::PlantStatus st = plant_.setState(x);
    if (st != sim::PlantStatus::kOk) {
      raiseStatus("Plant.set_state", sim::toString(st));
    }
  }
  void step(double rudder_rad, double stern_plane_rad, double rpm, double dt_s, double current_speed_mps,
            double current_direction_rad) {
    sim::ActuatorCommand c;
    c.rudder_rad = rudder_rad;
    c.stern_plane_rad = stern_plane_rad;
    c.rpm = rpm;
    sim::Current current;
    current.speed_mps = current_speed_mps;
    current.direction_rad = current_direction_rad;
    const sim::PlantStatus st = plant_.step(c, current, dt_s);
    if (st != sim::PlantStatus::kOk) {
      raiseStatus("Plant.step", sim::toString(st));
    }
  }
  const sim::Plant& plant() const { return plant_; }

 private:
  // This binding steps the REMUS 100 (auvlos.run flies every model).
  static const sim::Remus100Params& remusParamsOf(const sim::Scenario& s) {
    if (s.vehicle.model != sim::VehicleModel::kRemus100) {
      throw py::value_error(std::string("Plant: binds the remus100 model only (vehicle.model is ") +
                            sim::toString(s.vehicle.model) + "); auvlos.run flies every model");
    }
    return s.vehicle.params;
  }
  static sim::IntegratorOptions integratorOf(const sim::Scenario& s) {
    sim::IntegratorOptions io;
    io.method = s.sim.integrator;
    return io;
  }
  sim::Plant plant_;
};

/// The scenario's ocean current (mean plus seeded Gauss-Markov variation), seeded as a run is.
class PyCurrent {
 public:
  explicit PyCurrent(const ScenarioHandle& h) : model_(paramsOf(h.scenario)) {}
  py::tuple sample(double dt_s) {
    const sim::Current c = model_.sample(dt_s);
    return py::make_tuple(c.speed_mps, c.direction_rad);
  }
  py::tuple now() const {
    const sim::Current c = model_.current();
    return py::make_tuple(c.speed_mps, c.direction_rad);
  }
  void reset() { model_.reset(); }

 private:
  static sim::CurrentModelParams paramsOf(const sim::Scenario& s) {
    sim::CurrentModelParams p = s.current;
    p.seed = s.sim.seed;
    return p;
  }
  sim::CurrentModel model_;
};


}  // namespace

void bindPlant(py::module_& m) {
  py::class_<PyPlant>(m, "Plant", R"doc(
The REMUS 100 6-DOF plant of the simulator (RK4 or dopri5 at the scenario's choice), for closing
a loop from Python. Commands and current are held over each step. A refused step raises
StatusError (.status e.g. 'pitch_singular'); the state is then unchanged. A scenario whose
vehicle.model is not remus100 raises ValueError (auvlos.run flies every model).)doc")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"),
           "The scenario's vehicle and integrator, at its initial state.")
      .def("step", &PyPlant::step, py::arg("rudder_rad"), py::arg("stern_plane_rad"), py::arg("rpm"), py::arg("dt_s"),
           py::arg("current_speed_mps") = 0.0, py::arg("current_direction_rad") = 0.0,
           "Advance dt_s [s] with the commands [rad, rad, rpm] and current [m/s, rad] held.")
      .def("set_state", [](PyPlant& p, const py::object& eta, const py::object& nu, double rudder_rad,
                           double stern_plane_rad, double rpm) {
             sim::PlantState x;
             x.eta = toVector<6>(eta, "eta");
             x.nu = toVector<6>(nu, "nu");
             x.rudder_rad = rudder_rad;
             x.stern_plane_rad = stern_plane_rad;
             x.rpm = rpm;
             p.setState(x);
           }, py::arg("eta"), py::arg("nu"), py::arg("rudder_rad") = 0.0, py::arg("stern_plane_rad") = 0.0,
           py::arg("rpm") = 0.0)
      .def_property_readonly("eta", [](const PyPlant& p) { return toArray<6>(p.plant().state().eta); },
                             "[x, y, z] NED [m], [phi, theta, psi] [rad]")
      .def_property_readonly("nu", [](const PyPlant& p) { return toArray<6>(p.plant().state().nu); },
                             "[u, v, w] [m/s], [p, q, r] [rad/s], body")
      .def_property_readonly("actuators", [](const PyPlant& p) {
            const auto& x = p.plant().state();
            return toArray(Vec3<double>(x.rudder_rad, x.stern_plane_rad, x.rpm));
          }, "actuator states [delta_r rad, delta_s rad, n rpm]")
      .def_property_readonly("time_s", [](const PyPlant& p) { return p.plant().time_s(); });

  py::class_<PyCurrent>(m, "Current", R"doc(
The scenario's ocean current: its mean speed and direction with the seeded Gauss-Markov
variation of the current.variation.* keys, seeded with sim.seed as a run is. A run samples it once per
step, before the plant step: Plant.step(..., *current.sample(dt_s)).)doc")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def("sample", &PyCurrent::sample, py::arg("dt_s"),
           "Advance dt_s [s]; the new (speed [m/s], direction it flows toward, NED [rad]).")
      .def_property_readonly("now", &PyCurrent::now, "the current now (speed [m/s], direction [rad])")
      .def("reset", &PyCurrent::reset, "back to the mean and the seed's first draw");
}

}  // namespace auvlos::python
