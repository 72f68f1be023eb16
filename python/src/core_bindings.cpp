/// @file
/// The core tick step by step from Python: the Mission (navigation check, LOS guidance or a
/// line/orbit field, autopilot) and its LOS guidance and autopilot stages on their own, in
/// double precision, configured from a scenario (its `mission` parameters and path, set up by
/// include/auvlos/sim/scenario/mission_setup.hpp as auvsim sets them up) so that Python and
/// auvsim fly the same tick. A refused setter raises StatusError; an update that holds its output
/// (non-finite input, dt <= 0) raises too unless strict=False, when the held output comes back
/// with its status.
#include <memory>
#include <string>

#include "auvlos/mission/mission.hpp"
#include "auvlos/sim/scenario/mission_setup.hpp"
#include "bindings.hpp"
#include "scenario_handle.hpp"

namespace auvlos::python {

namespace {

constexpr std::size_t kN = sim::kSimMaxWaypoints;
using Guidance = LosGuidance<double, kN>;
using Tick = sim::SimMission;
using Path = WaypointPath<double, kN>;

void require(Status s, const char* where) {
  if (s != Status::kOk) {
    raiseStatus(where, toString(s));
  }
}

/// Waypoints (n, 3) NED [m] and optional per-leg speeds (n,) [m/s] (NaN or 0: the default).
Path pathOf(const py::object& waypoints, const py::object& speeds) {
  const auto w = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(waypoints);
  if (!w || w.ndim() != 2 || w.shape(1) != 3) {
    throw py::value_error("waypoints: must be an (n, 3) array of NED positions [m]");
  }
  py::array_t<double, py::array::c_style | py::array::forcecast> v;
  if (!speeds.is_none()) {
    v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(speeds);
    if (!v || v.ndim() != 1 || v.shape(0) != w.shape(0)) {
      throw py::value_error("speeds: must be one speed [m/s] per waypoint");
    }
  }
  Path path;
  for (py::ssize_t i = 0; i < w.shape(0); ++i) {
    const Vec3<double> p(w.at(i, 0), w.at(i, 1), w.at(i, 2));
    const double speed = speeds.is_none() ? 0.0 : v.at(i);
    const Status s = speed > 0.0 ? path.add(p, speed) : path.add(p);
    if (s != Status::kOk) {
      raiseStatus("waypoint " + std::to_string(i), toString(s));
    }
  }
  return path;
}

void checkOutput(Status s, bool strict, const char* where) {
  if (strict && !isValid(s)) {
    raiseStatus(where, toString(s));
  }
}

class PyGuidance {
 public:
  explicit PyGuidance(const ScenarioHandle& h) : los_(std::make_unique<Guidance>()) {
    require(los_->setParams(h.scenario.mission.guidance), "LosGuidance.set_params");
    if (!h.scenario.waypoints.empty()) {
      require(los_->setPath(sim::waypointPath(h.scenario)), "LosGuidance.set_path");
    }
  }
  void setPath(const py::object& waypoints, const py::object& speeds) {
    require(los_->setPath(pathOf(waypoints, speeds)), "LosGuidance.set_path");
  }
  LosOutput<double> update(const py::object& pos, double dt_s, bool strict) {
    LosOutput<double> o = los_->update(toVec3(pos, "pos_ned"), dt_s);
    checkOutput(o.status, strict, "LosGuidance.update");
    return o;
  }
  void reset() { los_->reset(); }
  const Guidance& core() const { return *los_; }

 private:
  std::unique_ptr<Guidance> los_;  // large (the path): on the heap
};

class PyAutopilot {
 public:
  explicit PyAutopilot(const ScenarioHandle& h) {
    require(ap_.setParams(h.scenario.mission.control), "Autopilot.set_params");
  }
  ActuatorCommand<double> update(const AttitudeReference<double>& ref, const NavState<double>& nav, double dt_s,
                                 bool strict) {
    ActuatorCommand<double> c = ap_.update(ref, nav, dt_s);
    checkOutput(c.status, strict, "Autopilot.update");
    return c;
  }
  void reset() { ap_.reset(); }

 private:
  Autopilot<double> ap_{};
};

Replan replanOf(bool keep_control) { return keep_control ? Replan::kKeepControl : Replan::kResetControl; }

class PyMission {
 public:
  /// The scenario's parameters, and its waypoints or line/orbit field (a planner scenario's
  /// path is planned by run(): give it with set_path).
  explicit PyMission(const ScenarioHandle& h) : m_(std::make_unique<Tick>()) {
    const sim::Scenario& s = h.scenario;
    if (s.path_source == sim::PathSource::kPlanner) {
      require(m_->setParams(s.mission), "Mission.set_params");
      return;
    }
    const auto refused = sim::setUpMission(s, s.path_source == sim::PathSource::kWaypoints ? sim::waypointPath(s)
                                                                                          : sim::SimPath{},
                                           *m_);
    if (refused) {
      throw py::value_error(refused->key + ": " + refused->what);
    }
  }
  void setParams(const ScenarioHandle& h) { require(m_->setParams(h.scenario.mission), "Mission.set_params"); }
  void setPath(const py::object& waypoints, const py::object& speeds, bool keep_control) {
    require(m_->setPath(pathOf(waypoints, speeds), replanOf(keep_control)), "Mission.set_path");
  }
  void setLine(const py::object& origin, double course_rad, double length_m, bool keep_control) {
    require(m_->setLine(toVec3(origin, "origin_ned"), course_rad, length_m, replanOf(keep_control)),
            "Mission.set_line");
  }
  void setOrbit(const py::object& centre, double radius_m, bool clockwise, double length_m, bool keep_control) {
    require(m_->setOrbit(toVec3(centre, "centre_ned"), radius_m,
                         clockwise ? OrbitDirection::kClockwise : OrbitDirection::kCounterClockwise, length_m,
                         replanOf(keep_control)),
            "Mission.set_orbit");
  }
  MissionOutput<double> update(const NavState<double>& nav, double dt_s, bool strict) {
    MissionOutput<double> o = m_->update(nav, dt_s);
    checkOutput(o.status, strict, "Mission.update");
    return o;
  }
  void reset() { m_->reset(); }
  const Tick& core() const { return *m_; }

 private:
  std::unique_ptr<Tick> m_;  // large (the path): on the heap
};

const char* sourceName(PathSourceKind k) {
  switch (k) {
    case PathSourceKind::kNone: return "none";
    case PathSourceKind::kWaypoints: return "waypoints";
    case PathSourceKind::kLineField: return "line_field";
    case PathSourceKind::kOrbitField: return "orbit_field";
  }
  return "unknown";
}

template <class C, class M>
void vecProperty(C& cls, const char* name, M member, const char* doc) {
  cls.def_property(
      name, [member](const typename C::type& o) { return toArray(o.*member); },
      [member, name](typename C::type& o, const py::object& v) { o.*member = toVec3(v, name); }, doc);
}

}  // namespace

void bindCore(py::module_& m) {
  auto status_names = py::list();
  for (int s = 0; s <= static_cast<int>(Status::kFeatureNotBuilt); ++s) {
    status_names.append(toString(static_cast<Status>(s)));
  }
  m.attr("STATUS_NAMES") = status_names;

  py::class_<NavState<double>> nav(m, "NavState", R"doc(
The navigation state one tick needs: position NED [m], attitude [rad] (theta > 0 nose up, psi 0
north, clockwise from above), surge and sway over ground [m/s], pitch and yaw rates [rad/s].)doc");
  nav.def(py::init([](const py::object& pos_ned, double roll_rad, double pitch_rad, double heading_rad,
                      double surge_mps, double sway_mps, double pitch_rate_radps, double yaw_rate_radps) {
             NavState<double> n;
             n.pos_ned = toVec3(pos_ned, "pos_ned");
             n.roll_rad = roll_rad;
             n.pitch_rad = pitch_rad;
             n.heading_rad = heading_rad;
             n.surge_mps = surge_mps;
             n.sway_mps = sway_mps;
             n.pitch_rate_radps = pitch_rate_radps;
             n.yaw_rate_radps = yaw_rate_radps;
             return n;
           }),
           py::arg("pos_ned") = py::make_tuple(0.0, 0.0, 0.0), py::arg("roll_rad") = 0.0, py::arg("pitch_rad") = 0.0,
           py::arg("heading_rad") = 0.0, py::arg("surge_mps") = 0.0, py::arg("sway_mps") = 0.0,
           py::arg("pitch_rate_radps") = 0.0,
           py::arg("yaw_rate_radps") = 0.0)
      .def_static("from_plant", [](const py::object& eta, const py::object& nu) {
            const auto e = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(eta);
            const auto v = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(nu);
            if (!e || !v || e.ndim() != 1 || v.ndim() != 1 || e.shape(0) != 6 || v.shape(0) != 6) {
              throw py::value_error("from_plant: eta and nu must be 6 numbers each");
            }
            NavState<double> n;
            n.pos_ned = Vec3<double>(e.at(0), e.at(1), e.at(2));
            n.roll_rad = e.at(3);
            n.pitch_rad = e.at(4);
            n.heading_rad = e.at(5);
            n.surge_mps = v.at(0);
            n.sway_mps = v.at(1);
            n.pitch_rate_radps = v.at(4);
            n.yaw_rate_radps = v.at(5);
            return n;
          }, py::arg("eta"), py::arg("nu"),
          "From a plant state: eta [x, y, z, phi, theta, psi], nu [u, v, w, p, q, r] (what auvsim feeds the tick).")
      .def_readwrite("roll_rad", &NavState<double>::roll_rad)
      .def_readwrite("pitch_rad", &NavState<double>::pitch_rad)
      .def_readwrite("heading_rad", &NavState<double>::heading_rad)
      .def_readwrite("surge_mps", &NavState<double>::surge_mps)
      .def_readwrite("sway_mps", &NavState<double>::sway_mps, "v, > 0 to starboard [m/s]")
      .def_readwrite("pitch_rate_radps", &NavState<double>::pitch_rate_radps)
      .def_readwrite("yaw_rate_radps", &NavState<double>::yaw_rate_radps);
  vecProperty(nav, "pos_ned", &NavState<double>::pos_ned, "position NED [m], shape (3,)");

  py::class_<AttitudeReference<double>>(m, "AttitudeReference", "What the autopilot tracks this tick.")
      .def(py::init([](double heading_rad, double pitch_rad, double depth_m, double speed_mps) {
             return AttitudeReference<double>{heading_rad, pitch_rad, depth_m, speed_mps};
           }),
           py::arg("heading_rad") = 0.0, py::arg("pitch_rad") = 0.0, py::arg("depth_m") = 0.0,
           py::arg("speed_mps") = 0.0)
      .def_readwrite("heading_rad", &AttitudeReference<double>::heading_rad, "psi_d [rad]")
      .def_readwrite("pitch_rad", &AttitudeReference<double>::pitch_rad, "theta_d, > 0 nose up [rad] (pitch mode)")
      .def_readwrite("depth_m", &AttitudeReference<double>::depth_m, "z_d, > 0 down [m] (depth-hold mode)")
      .def_readwrite("speed_mps", &AttitudeReference<double>::speed_mps, "u_d [m/s]");

  using Cmd = ActuatorCommand<double>;
  py::class_<Cmd>(m, "ActuatorCommand", "Saturated actuator commands of one tick.")
      .def_readonly("rudder_rad", &Cmd::rudder_rad, "delta_r,c, > 0 turns to starboard [rad]")
      .def_readonly("stern_plane_rad", &Cmd::stern_plane_rad, "delta_s,c, > 0 pitches the nose down [rad]")
      .def_readonly("rpm", &Cmd::rpm, "n_c, propeller speed [rpm]")
      .def_readonly("pitch_cmd_rad", &Cmd::pitch_cmd_rad, "theta_d the pitch loop tracked [rad]")
      .def_readonly("rudder_saturated", &Cmd::rudder_saturated)
      .def_readonly("stern_plane_saturated", &Cmd::stern_plane_saturated)
      .def_readonly("rpm_saturated", &Cmd::rpm_saturated)
      .def_property_readonly("status", [](const Cmd& c) { return toString(c.status); }, "auvlos::Status name");

  using Los = LosOutput<double>;
  py::class_<Los>(m, "LosOutput", "One LOS guidance update (path-frame errors, commands, switching).")
      .def_readonly("heading_rad", &Los::heading_rad, "psi_d, ssa-wrapped [rad]")
      .def_readonly("pitch_rad", &Los::pitch_rad, "theta_d, > 0 nose up [rad]")
      .def_readonly("speed_mps", &Los::speed_mps, "u_d of the active leg [m/s]")
      .def_readonly("segment", &Los::segment, "active leg k (waypoint k to k+1)")
      .def_readonly("path_azimuth_rad", &Los::path_azimuth_rad, "pi_h [rad]")
      .def_readonly("path_elevation_rad", &Los::path_elevation_rad, "pi_v, > 0 climbing [rad]")
      .def_readonly("along_track_m", &Los::along_track_m, "x_e [m]")
      .def_readonly("cross_track_m", &Los::cross_track_m, "y_e, > 0 to starboard [m]")
      .def_readonly("vertical_track_m", &Los::vertical_track_m, "z_e, > 0 below [m]")
      .def_readonly("along_track_fraction", &Los::along_track_fraction, "p*, 1 at the leg's end plane")
      .def_readonly("lyapunov", &Los::lyapunov, "V_e = (y_e^2 + z_e^2) / 2 [m^2]")
      .def_readonly("lyapunov_rate", &Los::lyapunov_rate, "dV_e/dt on the same leg [m^2/s]")
      .def_readonly("beta_hat_rad", &Los::beta_hat_rad, "ALOS horizontal crab-angle estimate [rad]")
      .def_readonly("alpha_hat_rad", &Los::alpha_hat_rad, "ALOS vertical crab-angle estimate [rad]")
      .def_readonly("integral_h_s", &Los::integral_h_s, "ILOS state y_int [s]")
      .def_readonly("integral_v_s", &Los::integral_v_s, "ILOS state z_int [s]")
      .def_readonly("switched", &Los::switched)
      .def_readonly("finished", &Los::finished)
      .def_readonly("track_error_exceeded", &Los::track_error_exceeded)
      .def_readonly("progress_stalled", &Los::progress_stalled)
      .def_property_readonly("status", [](const Los& o) { return toString(o.status); }, "auvlos::Status name")
      .def("__repr__", [](const Los& o) {
        return "<auvlos.LosOutput " + std::string(toString(o.status)) + " segment=" + std::to_string(o.segment) +
               " psi_d=" + py::repr(py::float_(o.heading_rad)).cast<std::string>() +
               " rad y_e=" + py::repr(py::float_(o.cross_track_m)).cast<std::string>() + " m>";
      });

  using Check = NavCheck<double>;
  py::class_<Check>(m, "NavCheck", "What the navigation-health check found in a sample and what the tick did with it.")
      .def_property_readonly("health", [](const Check& c) { return toString(c.health); },
                             "ok, non_finite, stale, jump or jump_accepted")
      .def_property_readonly("action", [](const Check& c) { return toString(c.action); }, "use, dead_reckon or hold")
      .def_readonly("nav", &Check::nav, "the state fed to the tick (the last good one on hold)")
      .def_readonly("fix_age_s", &Check::fix_age_s, "time since the last accepted new fix [s]")
      .def_property_readonly("status", [](const Check& c) { return toString(c.status); });

  using Out = MissionOutput<double>;
  py::class_<Out>(m, "MissionOutput", "One tick of the Mission.")
      .def_readonly("navigation", &Out::navigation)
      .def_property_readonly("source", [](const Out& o) { return sourceName(o.source); },
                             "path source of the tick: waypoints, line_field, orbit_field or none")
      .def_readonly("guidance", &Out::guidance,
                    "the path stage; for a field: segment 0, along_track_m the distance flown")
      .def_readonly("reference", &Out::reference)
      .def_readonly("command", &Out::command)
      .def_property_readonly("status", [](const Out& o) { return toString(o.status); },
                             "ok, finished, or why the output is held")
      .def("__repr__", [](const Out& o) {
        const auto num = [](double v) { return py::repr(py::float_(v)).cast<std::string>(); };
        return "<auvlos.MissionOutput " + std::string(toString(o.status)) + " segment=" +
               std::to_string(o.guidance.segment) + " rudder=" + num(o.command.rudder_rad) + " rad stern_plane=" +
               num(o.command.stern_plane_rad) + " rad rpm=" + num(o.command.rpm) + ">";
      });

  py::class_<PyGuidance>(m, "LosGuidance", R"doc(
3-D LOS guidance (LOS, ILOS or ALOS per axis) over a waypoint path of up to 256 waypoints,
configured from a scenario's guidance keys; its waypoints too when it has any.)doc")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def("set_path", &PyGuidance::setPath, py::arg("waypoints_ned_m"), py::arg("speeds_mps") = py::none(),
           "Follow a new path (n, 3) NED [m]; optional per-waypoint speeds [m/s] (<= 0: the default).")
      .def("update", &PyGuidance::update, py::arg("pos_ned"), py::arg("dt_s"), py::kw_only(), py::arg("strict") = true,
           "One update from the position NED [m] after dt_s [s].")
      .def("reset", &PyGuidance::reset)
      .def_property_readonly("segment", [](const PyGuidance& g) { return g.core().lastOutput().segment; })
      .def_property_readonly("finished", [](const PyGuidance& g) { return g.core().lastOutput().finished; });

  py::class_<PyAutopilot>(m, "Autopilot", R"doc(
Heading (SMC or LQR), pitch/depth (SMC, depth hold) and speed control, configured from a
scenario's control and vehicle keys: use it alone behind your own guidance.)doc")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def("update", &PyAutopilot::update, py::arg("reference"), py::arg("nav"), py::arg("dt_s"), py::kw_only(),
           py::arg("strict") = true)
      .def("reset", &PyAutopilot::reset);

  py::class_<PyMission>(m, "Mission", R"doc(
The whole guidance-and-control tick, auvlos::Mission: navigation-health check -> LOS guidance
over waypoints (or a line/orbit vector field) -> autopilot -> actuator commands. Configured
and started from a scenario as auvsim starts it (its parameters are the scenario's mission
keys: guidance.*, control.*, navigation.monitor.*, path_field.*); close the loop around any
plant with update(nav, dt_s). Waypoint capacity 256.)doc")
      .def(py::init<const ScenarioHandle&>(), py::arg("scenario"))
      .def("set_params", &PyMission::setParams, py::arg("scenario"),
           "Retune with another scenario's parameters (states kept where the structure is unchanged).")
      .def("set_path", &PyMission::setPath, py::arg("waypoints_ned_m"), py::arg("speeds_mps") = py::none(),
           py::kw_only(), py::arg("keep_control") = false,
           "Fly a waypoint path (n, 3) NED [m] from its first leg; keep_control keeps the controllers' states.")
      .def("set_line", &PyMission::setLine, py::arg("origin_ned"), py::arg("course_rad"), py::arg("length_m"),
           py::kw_only(), py::arg("keep_control") = false,
           "Follow a straight line (a point NED [m], its z the depth; course [rad]) for length_m [m].")
      .def("set_orbit", &PyMission::setOrbit, py::arg("centre_ned"), py::arg("radius_m"), py::arg("clockwise"),
           py::arg("length_m"), py::kw_only(), py::arg("keep_control") = false,
           "Follow a circle (centre NED [m], its z the depth; radius [m]) for length_m [m].")
      .def("update", &PyMission::update, py::arg("nav"), py::arg("dt_s"), py::kw_only(), py::arg("strict") = true,
           "One tick. strict=False returns a held output (non-finite sample, dt <= 0, not configured) "
           "with its status instead of raising StatusError.")
      .def("reset", &PyMission::reset, "Back to the start of the path; parameters and path kept.")
      .def_property_readonly("source", [](const PyMission& p) { return sourceName(p.core().source()); })
      .def_property_readonly("field_distance_flown_m", [](const PyMission& p) { return p.core().fieldDistanceFlown(); },
                             "distance flown on a field mission [m] (0 for waypoints)")
      .def_property_readonly("last_output", [](const PyMission& p) { return p.core().lastOutput(); });
}

}  // namespace auvlos::python
