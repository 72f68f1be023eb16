// Tests of the torpedo equations of motion: the published reference rows of the default hull
// and of two other hulls, the derived constants, the allocation against REMUS 100, and the
// decisions on the published model's quirks (rpm state unclipped, fins held within limits,
// the corrected fin-speed option, the propeller roll-torque factor).
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "auvlos/sim/plant/torpedo.hpp"
#include "reference_rows.hpp"

namespace {

using auvlos::Vec6;
using auvlos::sim::ActuatorCommand;
using auvlos::sim::allocate;
using auvlos::sim::Current;
using auvlos::sim::FinSpeed;
using auvlos::sim::kTorpedoFins;
using auvlos::sim::makeRemus100;
using auvlos::sim::makeTorpedo;
using auvlos::sim::PlantState;
using auvlos::sim::stateDerivative;
using auvlos::sim::TorpedoCommand;
using auvlos::sim::TorpedoModel;
using auvlos::sim::TorpedoParams;
using auvlos::sim::TorpedoState;
using auvlos::sim::test::readReferenceRows;
using auvlos::sim::test::Row;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kDegToRad = 3.141592653589793 / 180.0;

// |got − want| <= max(1e-9 |want|, 1e-12): the rows' stated tolerance.
void checkClose(double got, double want) {
  const double tol = std::max(1e-9 * std::abs(want), 1e-12);
  CHECK_THAT(got, WithinAbs(want, tol));
}

std::string finColumn(int k, const char* suffix) { return "delta_" + std::to_string(k + 1) + suffix; }

TorpedoState stateOf(const Row& row) {
  TorpedoState s;
  s.eta << row.at("x"), row.at("y"), row.at("z"), row.at("phi"), row.at("theta"), row.at("psi");
  s.nu << row.at("u"), row.at("v"), row.at("w"), row.at("p"), row.at("q"), row.at("r");
  for (int k = 0; k < kTorpedoFins; ++k) {
    s.fin_rad[static_cast<std::size_t>(k)] = row.at(finColumn(k, ""));
  }
  s.rpm = row.at("n");
  return s;
}

TorpedoCommand commandOf(const Row& row) {
  TorpedoCommand c;
  for (int k = 0; k < kTorpedoFins; ++k) {
    c.fin_rad[static_cast<std::size_t>(k)] = row.at(finColumn(k, "_c"));
  }
  c.rpm = row.at("n_c");
  return c;
}

TorpedoModel modelFor(double length_m, double diameter_m) {
  TorpedoParams p;
  p.hull.length_m = length_m;
  p.hull.diameter_m = diameter_m;
  return makeTorpedo(p);
}

// Every rate of every row: ν̇, the actuator rates and η̇ = J(η) ν (formed exactly by the
// reference, not by differencing).
void checkRows(const std::vector<Row>& rows) {
  const char* const nu_dot[6] = {"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"};
  const char* const eta_dot[6] = {"x_dot", "y_dot", "z_dot", "phi_dot", "theta_dot", "psi_dot"};
  for (const Row& row : rows) {
    INFO("row id " << row.at("id"));
    const TorpedoModel model = modelFor(row.at("L"), row.at("diam"));
    const TorpedoState rate =
        stateDerivative(model, stateOf(row), commandOf(row), Current{row.at("V_c"), row.at("beta_c_rad")});
    for (int i = 0; i < 6; ++i) {
      INFO(nu_dot[i] << " and " << eta_dot[i]);
      checkClose(rate.nu(i), row.at(nu_dot[i]));
      checkClose(rate.eta(i), row.at(eta_dot[i]));
    }
    for (int k = 0; k < kTorpedoFins; ++k) {
      checkClose(rate.fin_rad[static_cast<std::size_t>(k)], row.at(finColumn(k, "_dot")));
    }
    checkClose(rate.rpm, row.at("n_dot"));
  }
}

// A level state at 10 m with surge u and the propeller at rpm.
TorpedoState cruising(double u, double rpm) {
  TorpedoState s;
  s.eta << 0.0, 0.0, 10.0, 0.0, 0.0, 0.0;
  s.nu << u, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.rpm = rpm;
  return s;
}

}  // namespace

TEST_CASE("the torpedo reproduces every rate of the default-hull reference rows", "[plant][torpedo]") {
  const std::vector<Row> rows = readReferenceRows("torpedo-dynamics-sample.csv");
  REQUIRE(rows.size() == 100);
  // What the rows exercise (the published torpedo's reference rows): currents, braking, n at its limit, independent fins.
  int braking = 0;
  int at_rpm_limit = 0;
  int current = 0;
  for (const Row& row : rows) {
    braking += row.at("n") < 0.0 ? 1 : 0;
    at_rpm_limit += row.at("n") == 1525.0 ? 1 : 0;
    current += row.at("V_c") > 0.0 ? 1 : 0;
    CHECK(row.at("L") == 1.6);
    CHECK(row.at("diam") == 0.19);
  }
  CHECK(braking >= 10);
  CHECK(at_rpm_limit >= 4);
  CHECK(current >= 40);
  checkRows(rows);
}

TEST_CASE("the torpedo reproduces every rate of the two other hulls' reference rows", "[plant][torpedo]") {
  const std::vector<Row> rows = readReferenceRows("torpedo-dynamics-geometry-sample.csv");
  REQUIRE(rows.size() == 20);
  int long_hull = 0;
  for (const Row& row : rows) {
    long_hull += row.at("L") == 2.5 ? 1 : 0;
  }
  CHECK(long_hull == 10);
  checkRows(rows);
}

TEST_CASE("the torpedo's derived constants match the published table for three hulls", "[plant][torpedo]") {
  struct Hull {
    double length_m, diameter_m, mass_kg;
    std::array<double, 6> diag;
    double w_roll, w_pitch;
  };
  const Hull hulls[] = {
      {1.6, 0.19, 31.029384975800244, {31.868294, 60.467022, 60.467022, 0.158033, 7.466391, 7.453979}, 6.206727,
       0.902985},
      {2.5, 0.3, 120.8727773468673, {124.19379, 235.44950, 235.44950, 1.462561, 70.87313, 70.82478}, 4.026770,
       0.578459},
      {1.2, 0.15, 14.504733281624073, {14.929037, 28.207763, 28.207763, 0.0482282, 1.956772, 1.950970}, 7.681635,
       1.205964},
  };
  for (const Hull& h : hulls) {
    INFO("L = " << h.length_m);
    const TorpedoModel model = modelFor(h.length_m, h.diameter_m);
    CHECK_THAT(model.hull.mass_kg, WithinRel(h.mass_kg, 1e-14));
    for (int i = 0; i < 6; ++i) {
      CHECK_THAT(model.hull.mass(i, i), WithinRel(h.diag[static_cast<std::size_t>(i)], 5e-6));  // table: 7 digits
    }
    CHECK_THAT(model.hull.mass(0, 4), WithinRel(h.mass_kg * 0.02, 1e-14));  // M15 = m z_g
    // ω back from D44 = 2 ζ ω M44 and D55 = 2 ζ ω M55.
    CHECK_THAT(model.hull.linear_damping(3) / (2.0 * 0.3 * model.hull.mass(3, 3)), WithinRel(h.w_roll, 1e-6));
    CHECK_THAT(model.hull.linear_damping(4) / (2.0 * 0.8 * model.hull.mass(4, 4)), WithinRel(h.w_pitch, 1e-6));
    // The fins sit at the tail, x_k = −L/2: their yaw and pitch arms.
    CHECK_THAT(model.fin_force_per_lift[0](5), WithinAbs(0.5 * h.length_m, 1e-15));   // fin 1: x sin 270°
    CHECK_THAT(model.fin_force_per_lift[3](4), WithinAbs(-0.5 * h.length_m, 1e-15));  // fin 4: x cos 0°
  }
  CHECK(TorpedoParams{}.hull.propeller_time_constant_s == 0.1);
}

TEST_CASE("the torpedo allocation on the published fins is REMUS's rudder and stern plane", "[plant][torpedo]") {
  const TorpedoModel torpedo = makeTorpedo();
  const double dr = 7.0 * kDegToRad;
  const double ds = -4.0 * kDegToRad;
  const TorpedoCommand cmd = allocate(torpedo, ActuatorCommand{dr, ds, 900.0});
  CHECK(cmd.fin_rad[0] == dr);
  CHECK(cmd.fin_rad[1] == -dr);
  CHECK(cmd.fin_rad[2] == -ds);
  CHECK(cmd.fin_rad[3] == ds);
  CHECK(cmd.rpm == 900.0);
  // Beyond a fin's limit the fin command saturates.
  CHECK(allocate(torpedo, ActuatorCommand{1.0, 0.0, 0.0}).fin_rad[1] == -torpedo.params.fins[1].limit_rad);

  // With these fin states the forces are REMUS's except X, which lacks REMUS's fin drag
  // X_r + X_s = −½ρ U_rh² A_r CL_r δ_r² − ½ρ U_rv² A_s CL_s δ_s² (the REMUS 100's fin forces, remus100.hpp [2]):
  // ν̇_torpedo − ν̇_remus = −M⁻¹ e_1 (X_r + X_s), and the roll moments cancel.
  TorpedoState t = cruising(1.5, 1000.0);
  t.nu << 1.5, 0.05, -0.03, 0.01, 0.02, -0.04;
  t.fin_rad = cmd.fin_rad;
  PlantState r;
  r.eta = t.eta;
  r.nu = t.nu;
  r.rudder_rad = dr;
  r.stern_plane_rad = ds;
  r.rpm = t.rpm;
  const auvlos::sim::Remus100Model remus = makeRemus100();
  const Current still{};
  const Vec6<double> diff = stateDerivative(torpedo, t, TorpedoCommand{}, still).nu -
                            stateDerivative(remus, r, ActuatorCommand{}, still).nu;
  const double u = 1.5;
  const double a = 2.0 * 0.00665;
  const double x_r = -0.5 * 1026.0 * (u * u + 0.05 * 0.05) * a * 0.5 * dr * dr;
  const double x_s = -0.5 * 1026.0 * (u * u + 0.03 * 0.03) * a * 0.7 * ds * ds;
  const Vec6<double> want = -remus.mass_inverse.col(0) * (x_r + x_s);
  for (int i = 0; i < 6; ++i) {
    CHECK_THAT(diff(i), WithinAbs(want(i), 1e-12 + 1e-9 * std::abs(want(i))));
  }
  double roll = 0.0;
  for (std::size_t k = 0; k < 4; ++k) {
    roll += torpedo.fin_force_per_lift[k](3) * torpedo.fin_lift_gain[k] * t.fin_rad[k];
  }
  CHECK(std::abs(roll) < 1e-15);
}

TEST_CASE("the torpedo's rpm state is not clipped, its thrust is", "[plant][torpedo]") {
  const TorpedoModel model = makeTorpedo();
  TorpedoState s = cruising(2.5, 1525.0);
  TorpedoCommand c;
  c.rpm = 2000.0;
  const TorpedoState at_limit = stateDerivative(model, s, c, Current{});
  CHECK_THAT(at_limit.rpm, WithinRel((2000.0 - 1525.0) / 0.1, 1e-15));  // ṅ = (n_c − n)/T_n, T_n = 0.1 s
  s.rpm = 1600.0;  // past the limit: the same thrust and torque as at 1525 rpm
  const TorpedoState beyond = stateDerivative(model, s, c, Current{});
  for (int i = 0; i < 6; ++i) {
    CHECK(beyond.nu(i) == at_limit.nu(i));
  }
  CHECK_THAT(beyond.rpm, WithinRel((2000.0 - 1600.0) / 0.1, 1e-15));
}

TEST_CASE("a torpedo fin lags towards its command clipped to its limit", "[plant][torpedo]") {
  const TorpedoModel model = makeTorpedo();
  const double limit = model.params.fins[0].limit_rad;
  TorpedoState s = cruising(1.3, 777.0);
  TorpedoCommand c;
  c.fin_rad = {2.0 * limit, -2.0 * limit, 0.5 * limit, 0.0};
  s.fin_rad = {limit, 0.0, 0.0, 0.0};
  const TorpedoState rate = stateDerivative(model, s, c, Current{});
  CHECK(rate.fin_rad[0] == 0.0);                                    // held at its limit
  CHECK_THAT(rate.fin_rad[1], WithinRel(-limit / 0.1, 1e-15));      // towards −limit, not −2 limit
  CHECK_THAT(rate.fin_rad[2], WithinRel(0.5 * limit / 0.1, 1e-15)); // within limits: as published
}

TEST_CASE("the corrected fin speed differs from the published one only off the 90-degree mounts",
          "[plant][torpedo]") {
  TorpedoParams published;
  TorpedoParams projected;
  projected.fin_speed = FinSpeed::kProjected;
  TorpedoState s = cruising(1.2, 0.0);
  s.nu(1) = 0.3;   // v_r
  s.nu(2) = -0.2;  // w_r
  s.fin_rad = {0.1, -0.05, 0.08, -0.12};
  const auto rates = [&s](const TorpedoParams& p) { return stateDerivative(makeTorpedo(p), s, TorpedoCommand{}, Current{}); };
  // Cross tail: sin φ or cos φ is 0 on every fin, so both forms give the same speed.
  const Vec6<double> cross_diff = rates(published).nu - rates(projected).nu;
  CHECK(cross_diff.norm() < 1e-12);
  // X tail, one fin at 45° deflected: the fin's lift scales with its U_k², so the change of ν̇
  // from that fin has the ratio of the two speeds (u² + (v s)² + (w c)²) / (u² + (v s − w c)²).
  for (TorpedoParams* p : {&published, &projected}) {
    for (std::size_t k = 0; k < 4; ++k) {
      p->fins[k].mount_angle_rad = (45.0 + 90.0 * static_cast<double>(k)) * kDegToRad;
    }
  }
  s.fin_rad = {0.1, 0.0, 0.0, 0.0};
  const Vec6<double> with_published = rates(published).nu;
  const Vec6<double> with_projected = rates(projected).nu;
  s.fin_rad = {0.0, 0.0, 0.0, 0.0};
  const Vec6<double> bare = rates(published).nu;
  const double h = std::sqrt(0.5);
  const double sum_sq = 1.2 * 1.2 + (0.3 * h) * (0.3 * h) + (-0.2 * h) * (-0.2 * h);
  const double proj = 1.2 * 1.2 + (0.3 * h + 0.2 * h) * (0.3 * h + 0.2 * h);
  REQUIRE(std::abs(sum_sq / proj - 1.0) > 0.01);  // the state tells the two apart
  for (int i = 0; i < 6; ++i) {
    const double dp = with_published(i) - bare(i);
    const double dq = with_projected(i) - bare(i);
    CHECK_THAT(dp * proj, WithinAbs(dq * sum_sq, 1e-12 * std::abs(dp) + 1e-15));
  }
}

TEST_CASE("the propeller roll-torque factor scales the propeller's roll moment", "[plant][torpedo]") {
  // At rest (U = 0) the torque is K_p = ρ D_p⁵ KQ0 n_rps² ([3]); the roll moment is factor · K_p.
  TorpedoParams p;
  const TorpedoState s = cruising(0.0, 600.0);
  const double n_rps = 10.0;
  const double k_p = 1026.0 * std::pow(0.14, 5) * 0.0700 * n_rps * n_rps;
  const Vec6<double> base = stateDerivative(makeTorpedo(p), s, TorpedoCommand{}, Current{}).nu;
  p.propeller_roll_torque_factor = 0.3;
  const TorpedoModel model = makeTorpedo(p);
  const Vec6<double> more = stateDerivative(model, s, TorpedoCommand{}, Current{}).nu;
  const Vec6<double> want = model.hull.mass_inverse.col(3) * (0.2 * k_p);
  for (int i = 0; i < 6; ++i) {
    CHECK_THAT(more(i) - base(i), WithinAbs(want(i), 1e-12 + 1e-9 * std::abs(want(i))));
  }
  CHECK(want(3) > 0.0);  // K_p > 0 at n > 0
}

TEST_CASE("invalid torpedo parameters are rejected with the field name", "[plant][torpedo]") {
  TorpedoParams p;
  p.fins[2].area_m2 = 0.0;
  CHECK_THROWS_WITH(makeTorpedo(p), Contains("fins[2].area_m2"));
  p = TorpedoParams{};
  p.fins[0].limit_rad = 2.0;
  CHECK_THROWS_WITH(makeTorpedo(p), Contains("fins[0].limit_rad"));
  p = TorpedoParams{};
  p.fins[3].x_from_tail_m = 2.0;  // forward of the nose of a 1.6 m hull
  CHECK_THROWS_WITH(makeTorpedo(p), Contains("fins[3].x_from_tail_m"));
  p = TorpedoParams{};
  p.hull.length_m = -1.0;
  CHECK_THROWS_WITH(makeTorpedo(p), Contains("length_m"));
  p = TorpedoParams{};
  p.propeller_roll_torque_factor = std::nan("");
  CHECK_THROWS_WITH(makeTorpedo(p), Contains("propeller_roll_torque_factor"));
  CHECK_NOTHROW(makeTorpedo());
}
