/// @file
/// The `vehicle:` keys of the scenario format (the key table's vehicle section; keys.cpp has
/// the rest). A key both models have sets both (only the chosen one flies).
#include <cstddef>
#include <vector>

#include "auvlos/sim/plant/torpedo.hpp"
#include "schema.hpp"

namespace auvlos::sim::loader {

namespace {

/// A member of some of the torpedo's fins.
Refs<double> finRefs(const std::vector<std::size_t>& fins, double TorpedoFin::*m) {
  Refs<double> out;
  for (const std::size_t k : fins) {
    out.push_back([k, m](Scenario& s) -> double& { return s.vehicle.torpedo.fins[k].*m; });
  }
  return out;
}

Refs<double> joined(Refs<double> a, const Refs<double>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

/// The `vehicle:` keys. A key both models have sets both (only the chosen one flies); the
/// torpedo's rudders are its fins 1 and 2, its stern planes fins 3 and 4.
void vehicleKeys(std::vector<Entry>& t) {
  const std::vector<std::size_t> kAll{0, 1, 2, 3};
  const std::vector<std::size_t> kRudders{0, 1};
  const std::vector<std::size_t> kSternPlanes{2, 3};
  // An actuator limit is the plant's and the saturation of the controllers driving it.
  t.push_back(degrees("vehicle.rudder_limit_deg", openClosed(0, 45),
                      joined({AUVLOS_REF(vehicle.params.rudder_limit_rad), AUVLOS_REF(mission.control.heading_smc.rudder_limit_rad),
                              AUVLOS_REF(mission.control.heading_lqr.rudder_limit_rad)},
                             finRefs(kRudders, &TorpedoFin::limit_rad)),
                      "rudder deflection limit |delta_r| (plant and heading controller; torpedo: fins 1 and 2)"));
  t.push_back(degrees("vehicle.stern_plane_limit_deg", openClosed(0, 45),
                      joined({AUVLOS_REF(vehicle.params.stern_plane_limit_rad),
                              AUVLOS_REF(mission.control.pitch.stern_plane_limit_rad)},
                             finRefs(kSternPlanes, &TorpedoFin::limit_rad)),
                      "stern-plane deflection limit |delta_s| (plant and pitch controller; torpedo: fins 3 and 4)"));
  t.push_back(number("vehicle.rpm_limit", "rpm", openClosed(0, 3000),
                     {AUVLOS_REF(vehicle.params.rpm_limit), AUVLOS_REF(vehicle.torpedo.hull.rpm_limit),
                      AUVLOS_REF(mission.control.speed.rpm_limit)},
                     "propeller speed limit |n| (plant and speed controller; the torpedo's thrust saturates there)"));
  t.push_back(number("vehicle.net_buoyancy_n", "N", closed(-50, 50),
                     {AUVLOS_REF(vehicle.params.net_buoyancy_n), AUVLOS_REF(vehicle.torpedo.hull.net_buoyancy_n)},
                     "B - W (> 0 floats up)"));
  // Geometry: mass, inertia, added mass, damping and hull lift/drag are derived from it.
  t.push_back(number("vehicle.length_m", "m", closed(0.5, 10),
                     {AUVLOS_REF(vehicle.params.length_m), AUVLOS_REF(vehicle.torpedo.hull.length_m)},
                     "hull length L (spheroid hull: mass, inertia, added mass, damping derived; fins at -L/2)"));
  t.push_back(number("vehicle.diameter_m", "m", closed(0.05, 1),
                     {AUVLOS_REF(vehicle.params.diameter_m), AUVLOS_REF(vehicle.torpedo.hull.diameter_m)},
                     "hull diameter d, at most L/4"));
  t.push_back(number("vehicle.cg_z_m", "m", openClosed(0, 0.5),
                     {AUVLOS_REF(vehicle.params.cg_body_m.z()), AUVLOS_REF(vehicle.torpedo.hull.cg_body_m.z())},
                     "centre of gravity below the centre of buoyancy z_g (roll and pitch stiffness)"));
  t.push_back(number("vehicle.fin_area_m2", "m^2", openClosed(0, 0.2),
                     joined({AUVLOS_REF(vehicle.params.fin_area_m2)}, finRefs(kAll, &TorpedoFin::area_m2)),
                     "area of one fin"));
  t.push_back(number("vehicle.rudder_lift_slope", "1/rad", openClosed(0, 5),
                     joined({AUVLOS_REF(vehicle.params.rudder_lift_slope)}, finRefs(kRudders, &TorpedoFin::lift_slope)),
                     "rudder lift slope CL_delta_r (torpedo: fins 1 and 2)"));
  t.push_back(number("vehicle.stern_plane_lift_slope", "1/rad", openClosed(0, 5),
                     joined({AUVLOS_REF(vehicle.params.stern_plane_lift_slope)},
                            finRefs(kSternPlanes, &TorpedoFin::lift_slope)),
                     "stern-plane lift slope CL_delta_s (torpedo: fins 3 and 4)"));
  t.push_back(number("vehicle.fin_time_constant_s", "s", openClosed(0, 5),
                     joined({AUVLOS_REF(vehicle.params.fin_time_constant_s)}, finRefs(kAll, &TorpedoFin::time_constant_s)),
                     "first-order lag T_delta of every fin"));
  t.push_back(number("vehicle.propeller_diameter_m", "m", openClosed(0, 1),
                     {AUVLOS_REF(vehicle.params.propeller_diameter_m), AUVLOS_REF(vehicle.torpedo.hull.propeller_diameter_m)},
                     "propeller diameter D_p"));
  t.push_back(number("vehicle.remus100.propeller_time_constant_s", "s", openClosed(0, 10),
                     AUVLOS_REF(vehicle.params.propeller_time_constant_s), "REMUS 100 propeller lag T_n"));
  t.push_back(number("vehicle.torpedo.propeller_time_constant_s", "s", openClosed(0, 10),
                     AUVLOS_REF(vehicle.torpedo.hull.propeller_time_constant_s),
                     "torpedo propeller lag T_n (the published torpedo's 0.1 s)"));
  t.push_back(number("vehicle.torpedo.fin_radius_m", "m", closed(0, 1), finRefs(kAll, &TorpedoFin::radius_m),
                     "distance c of each fin's centre of pressure from the hull axis"));
  t.push_back(number("vehicle.torpedo.fin_x_from_tail_m", "m", closed(0, 10), finRefs(kAll, &TorpedoFin::x_from_tail_m),
                     "fins' centre of pressure forward of the tail (x = -L/2 + this), less than length_m"));
  t.push_back(number("vehicle.torpedo.propeller_roll_torque_factor", "-", closed(0, 1),
                     AUVLOS_REF(vehicle.torpedo.propeller_roll_torque_factor),
                     "roll moment per propeller torque (the published 1/10)"));
  t.push_back(choice<FinSpeed>("vehicle.torpedo.fin_speed", AUVLOS_REF(vehicle.torpedo.fin_speed),
                               "fin in-plane speed: published sum of squares, or projected (corrected; differs "
                               "only off the 90-degree mounts)"));
  // The tail's roll: every fin's mount angle turned by the same angle (0 = cross, 45 = X tail).
  t.push_back({{"vehicle.torpedo.tail_roll_deg", "number", "deg", "0", "[-90, 90]",
                "fin mount angles turned about x: 0 = cross tail (fins at 270, 90, 180, 0 deg), 45 = X tail"},
               false,
               [](const Node& n, const std::string& k, Scenario& s, Context& c) {
                 const double roll = degToRad(parseNumber(n, k, c, closed(-90, 90)));
                 const auto fins = torpedoDefaultFins();
                 for (std::size_t i = 0; i < fins.size(); ++i) {
                   s.vehicle.torpedo.fins[i].mount_angle_rad = fins[i].mount_angle_rad + roll;
                 }
               },
               [](Scenario& s) { return Json(degreesOf(s.vehicle.torpedo.fins[3].mount_angle_rad)); }});
}

}  // namespace auvlos::sim::loader
