// Tests of the REMUS 100 equations of motion: the published reference rows, the model's
// constants, sign conventions, clipping, the braking branch and W != B.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <Eigen/LU>

#include "auvlos/sim/plant/remus100.hpp"
#include "reference_rows.hpp"

namespace {

using auvlos::sim::ActuatorCommand;
using auvlos::sim::Current;
using auvlos::sim::makeRemus100;
using auvlos::sim::PlantState;
using auvlos::sim::Remus100Model;
using auvlos::sim::Remus100Params;
using auvlos::sim::stateDerivative;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

constexpr double kDegToRad = 3.141592653589793 / 180.0;

using auvlos::sim::test::Row;

std::vector<Row> readSample() { return auvlos::sim::test::readReferenceRows("remus100-dynamics-sample.csv"); }

PlantState stateOf(const Row& row) {
  PlantState s;
  s.eta << row.at("x"), row.at("y"), row.at("z"), row.at("phi"), row.at("theta"), row.at("psi");
  s.nu << row.at("u"), row.at("v"), row.at("w"), row.at("p"), row.at("q"), row.at("r");
  s.rudder_rad = row.at("delta_r");
  s.stern_plane_rad = row.at("delta_s");
  s.rpm = row.at("n");
  return s;
}

// |got − want| <= max(1e-9 |want|, 1e-12): the sample's stated tolerance.
void checkClose(double got, double want) {
  const double tol = std::max(1e-9 * std::abs(want), 1e-12);
  CHECK_THAT(got, WithinAbs(want, tol));
}

// A state cruising at u [m/s] with the propeller at rpm, level, at 10 m depth.
PlantState cruising(double u, double rpm) {
  PlantState s;
  s.eta << 0.0, 0.0, 10.0, 0.0, 0.0, 0.0;
  s.nu << u, 0.0, 0.0, 0.0, 0.0, 0.0;
  s.rpm = rpm;
  return s;
}

}  // namespace

TEST_CASE("the plant reproduces the body accelerations of every reference row", "[plant][remus100]") {
  const Remus100Model model = makeRemus100();
  const std::vector<Row> rows = readSample();
  REQUIRE(rows.size() == 100);
  const char* const names[6] = {"u_dot", "v_dot", "w_dot", "p_dot", "q_dot", "r_dot"};
  int braking_rows = 0;
  int current_rows = 0;
  for (const Row& row : rows) {
    INFO("row id " << row.at("id"));
    braking_rows += row.at("n") < 0.0 ? 1 : 0;
    current_rows += row.at("V_c") > 0.0 ? 1 : 0;
    const ActuatorCommand cmd{row.at("delta_r_c"), row.at("delta_s_c"), row.at("n_c")};
    const Current cur{row.at("V_c"), row.at("beta_c_rad")};
    const PlantState rate = stateDerivative(model, stateOf(row), cmd, cur);
    for (int i = 0; i < 6; ++i) {
      INFO(names[i]);
      checkClose(rate.nu(i), row.at(names[i]));
    }
  }
  // The rows exercise the braking branch and the current (see data/README.md).
  CHECK(braking_rows >= 10);
  CHECK(current_rows >= 40);
}

TEST_CASE("the plant reproduces the actuator rates and kinematics of every reference row",
          "[plant][remus100]") {
  const Remus100Model model = makeRemus100();
  const char* const kin[6] = {"x_dot", "y_dot", "z_dot", "phi_dot", "theta_dot", "psi_dot"};
  for (const Row& row : readSample()) {
    INFO("row id " << row.at("id"));
    const ActuatorCommand cmd{row.at("delta_r_c"), row.at("delta_s_c"), row.at("n_c")};
    const Current cur{row.at("V_c"), row.at("beta_c_rad")};
    const PlantState rate = stateDerivative(model, stateOf(row), cmd, cur);
    checkClose(rate.rudder_rad, row.at("delta_r_dot"));
    checkClose(rate.stern_plane_rad, row.at("delta_s_dot"));
    checkClose(rate.rpm, row.at("n_dot"));
    for (int i = 0; i < 6; ++i) {
      INFO(kin[i]);
      // The reference formed the position rates as a difference: a few ulp of the position.
      const double pos_ulp = i < 3 ? 8.0 * 2.2e-16 * std::abs(row.at(std::string(kin[i]).substr(0, 1))) /
                                         row.at("dt")
                                   : 0.0;
      const double want = row.at(kin[i]);
      CHECK_THAT(rate.eta(i), WithinAbs(want, std::max({1e-9 * std::abs(want), 1e-12, pos_ulp})));
    }
  }
}

TEST_CASE("the derived mass matrix and natural frequencies match the published values",
          "[plant][remus100]") {
  const Remus100Model model = makeRemus100();
  CHECK_THAT(model.mass_kg, WithinRel(31.029384975800244, 1e-14));
  const double diag[6] = {31.868294, 60.467022, 60.467022, 0.158033, 7.466391, 7.453979};
  for (int i = 0; i < 6; ++i) {
    CHECK_THAT(model.mass(i, i), WithinAbs(diag[i], 5e-7));  // table rounded to 6 decimals
  }
  CHECK_THAT(model.mass(0, 4), WithinAbs(0.620588, 5e-7));
  CHECK_THAT(model.mass(4, 0), WithinAbs(0.620588, 5e-7));
  CHECK_THAT(model.mass(1, 3), WithinAbs(-0.620588, 5e-7));
  CHECK_THAT(model.mass(3, 1), WithinAbs(-0.620588, 5e-7));
  CHECK(((model.mass * model.mass_inverse) - auvlos::Mat6<double>::Identity()).norm() < 1e-12);
  // ω = √(W (z_g − z_b) / M_ii) back from the damping D44 = M44 2 ζ ω, D55 = M55 2 ζ ω.
  CHECK_THAT(model.linear_damping(3) / (model.mass(3, 3) * 2.0 * 0.3), WithinRel(6.2067, 1e-4));
  CHECK_THAT(model.linear_damping(4) / (model.mass(4, 4) * 2.0 * 0.8), WithinRel(0.90299, 1e-4));
  CHECK_THAT(model.weight_n, WithinRel(model.buoyancy_n, 1e-15));
}

TEST_CASE("invalid parameters are rejected with the field name", "[plant][remus100]") {
  Remus100Params p;
  p.length_m = 0.0;
  CHECK_THROWS_WITH(makeRemus100(p), Catch::Contains("length_m"));
  p = Remus100Params{};
  p.diameter_m = -0.19;
  CHECK_THROWS_WITH(makeRemus100(p), Catch::Contains("diameter_m"));
  p = Remus100Params{};
  p.fin_time_constant_s = 0.0;
  CHECK_THROWS_WITH(makeRemus100(p), Catch::Contains("fin_time_constant_s"));
  p = Remus100Params{};
  p.cg_body_m.z() = -0.01;  // CG above CB: no roll/pitch stiffness
  CHECK_THROWS_WITH(makeRemus100(p), Catch::Contains("cg_body_m"));
  p = Remus100Params{};
  p.density_kgpm3 = std::nan("");
  CHECK_THROWS_AS(makeRemus100(p), std::invalid_argument);
  CHECK_NOTHROW(makeRemus100(Remus100Params{}));
}

TEST_CASE("positive rudder yaws to starboard and positive stern plane pitches the nose down",
          "[plant][remus100]") {
  const Remus100Model model = makeRemus100();
  const ActuatorCommand hold{};
  const Current still{};
  PlantState s = cruising(1.3, 777.0);
  s.rudder_rad = 10.0 * kDegToRad;
  CHECK(stateDerivative(model, s, hold, still).nu(5) > 0.0);  // r_dot > 0: starboard turn
  s.rudder_rad = -10.0 * kDegToRad;
  CHECK(stateDerivative(model, s, hold, still).nu(5) < 0.0);
  s.rudder_rad = 0.0;
  s.stern_plane_rad = 10.0 * kDegToRad;
  CHECK(stateDerivative(model, s, hold, still).nu(4) < 0.0);  // q_dot < 0: nose down
  s.stern_plane_rad = -10.0 * kDegToRad;
  CHECK(stateDerivative(model, s, hold, still).nu(4) > 0.0);
}

TEST_CASE("actuator states beyond their limits act as at the limits", "[plant][remus100]") {
  const Remus100Model model = makeRemus100();
  const Remus100Params& p = model.params;
  const ActuatorCommand cmd{0.05, -0.05, 900.0};
  const Current cur{0.3, 1.0};
  PlantState at_limit = cruising(1.5, p.rpm_limit);
  at_limit.nu << 1.5, 0.1, -0.05, 0.02, 0.03, -0.04;
  at_limit.eta << 3.0, 4.0, 12.0, 0.05, 0.1, 0.7;
  at_limit.rudder_rad = p.rudder_limit_rad;
  at_limit.stern_plane_rad = -p.stern_plane_limit_rad;
  PlantState beyond = at_limit;
  beyond.rudder_rad = 2.0 * p.rudder_limit_rad;
  beyond.stern_plane_rad = -3.0 * p.stern_plane_limit_rad;
  beyond.rpm = 2.0 * p.rpm_limit;
  const auto vec = [](const PlantState& r) { return auvlos::sim::toVector(r); };
  const auto rate_limit = vec(stateDerivative(model, at_limit, cmd, cur));
  const auto rate_beyond = vec(stateDerivative(model, beyond, cmd, cur));
  CHECK((rate_limit - rate_beyond).cwiseAbs().maxCoeff() == 0.0);
  // A command beyond the limit drives the state to the limit and no further.
  const ActuatorCommand wild{1.0, -1.0, 5000.0};
  const PlantState rate_wild = stateDerivative(model, at_limit, wild, cur);
  CHECK(rate_wild.rudder_rad == 0.0);
  CHECK(rate_wild.stern_plane_rad == 0.0);
  CHECK(rate_wild.rpm == 0.0);
}

TEST_CASE("reverse rpm brakes with the bollard thrust coefficient only", "[plant][remus100]") {
  const Remus100Model model = makeRemus100();
  const Remus100Params& p = model.params;
  const double u = 1.2;
  const double n = -600.0;
  const PlantState coasting = cruising(u, 0.0);
  const PlantState braking = cruising(u, n);
  const auto rate0 = stateDerivative(model, coasting, ActuatorCommand{}, Current{});
  const auto rate1 = stateDerivative(model, braking, ActuatorCommand{0.0, 0.0, n}, Current{});
  // Hand-worked: only τ_X = (1 − t) ρ D⁴ KT0 |n| n and τ_K = ρ D⁵ KQ0 |n| n / 10 change
  // (n/60 in rev/s), mapped through M⁻¹ of the published mass matrix (values rounded to 6 decimals).
  const double n_rps = n / 60.0;
  const double d = p.propeller_diameter_m;
  Eigen::Matrix<double, 6, 1> dtau = Eigen::Matrix<double, 6, 1>::Zero();
  dtau(0) = (1.0 - 0.1) * 1026.0 * std::pow(d, 4) * 0.4566 * std::abs(n_rps) * n_rps;
  dtau(3) = 1026.0 * std::pow(d, 5) * 0.0700 * std::abs(n_rps) * n_rps / 10.0;
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m.diagonal() << 31.868294, 60.467022, 60.467022, 0.158033, 7.466391, 7.453979;
  m(0, 4) = m(4, 0) = 0.620588;
  m(1, 3) = m(3, 1) = -0.620588;
  const Eigen::Matrix<double, 6, 1> want = m.inverse() * dtau;
  const Eigen::Matrix<double, 6, 1> got = rate1.nu - rate0.nu;
  CHECK(want(0) < 0.0);
  for (int i = 0; i < 6; ++i) {
    CHECK_THAT(got(i), WithinAbs(want(i), 2e-5 * want.cwiseAbs().maxCoeff()));
  }
  // The forward branch at the same |n| adds the advance term: a different thrust.
  const auto rate2 = stateDerivative(model, cruising(u, -n), ActuatorCommand{0.0, 0.0, -n}, Current{});
  CHECK(std::abs(rate2.nu(0) - rate0.nu(0)) != Approx(std::abs(got(0))).epsilon(1e-3));
}

TEST_CASE("a positively buoyant vehicle accelerates upward and a heavy one downward",
          "[plant][remus100]") {
  Remus100Params p;
  p.net_buoyancy_n = 5.0;  // B − W > 0
  const Remus100Model light = makeRemus100(p);
  p.net_buoyancy_n = -5.0;
  const Remus100Model heavy = makeRemus100(p);
  const PlantState rest = cruising(0.0, 0.0);
  const auto up = stateDerivative(light, rest, ActuatorCommand{}, Current{});
  const auto down = stateDerivative(heavy, rest, ActuatorCommand{}, Current{});
  // At rest, level: only g changes, τ_Z = B − W enters through M⁻¹ (w_dot ≈ 5 / M33).
  CHECK(up.nu(2) < 0.0);
  CHECK(down.nu(2) > 0.0);
  CHECK_THAT(up.nu(2), WithinRel(-5.0 / 60.467022, 1e-6));
  CHECK_THAT(up.nu(2), WithinRel(-down.nu(2), 1e-12));
  // Neutral: no acceleration at all.
  const auto neutral = stateDerivative(makeRemus100(), rest, ActuatorCommand{}, Current{});
  CHECK(neutral.nu.cwiseAbs().maxCoeff() < 1e-15);
}

TEST_CASE("a CG offset forward makes a nose-down pitch moment at rest", "[plant][remus100]") {
  Remus100Params p;
  p.cg_body_m.x() = 0.01;  // x_g W > 0 → g5 > 0 → q_dot < 0
  const Remus100Model model = makeRemus100(p);
  const auto rate = stateDerivative(model, cruising(0.0, 0.0), ActuatorCommand{}, Current{});
  CHECK(rate.nu(4) < 0.0);
}

TEST_CASE("the cross-flow drag equals the strip sum wherever the cross-flow changes sign",
          "[plant][remus100]") {
  // The drag is linear in the cross-flow coefficient, so M (ν̇ − ν̇ without it) is the drag
  // [0, Y, 0, 0, 0, N]. Strip theory (Fossen's remus100 model): 21 strips x_i = −L/2 + i L/20,
  // each −½ ρ d C_d Δx |v_i| v_i with v_i = v + x_i r (and times x_i for the yaw moment).
  Remus100Params p;
  const Remus100Model model = makeRemus100(p);
  p.crossflow_drag_coefficient = 0.0;
  const Remus100Model without = makeRemus100(p);
  const double len = model.params.length_m;
  const double dx = len / 20.0;
  const double coeff = 0.5 * model.params.density_kgpm3 * model.params.diameter_m *
                       model.params.crossflow_drag_coefficient * dx;
  int checked = 0;
  for (const double r : {0.3, -0.3, 0.0, 1e-9}) {
    for (int k = -2; k <= 42; ++k) {  // the zero of v_i at every strip and halfway between
      const double x_zero = -0.5 * len + 0.5 * double(k) * dx;
      const double v = r != 0.0 ? -x_zero * r : 0.01 * double(k - 20);
      PlantState s = cruising(1.0, 0.0);
      s.nu(1) = v;
      s.nu(5) = r;
      double y = 0.0;
      double n = 0.0;
      for (int i = 0; i <= 20; ++i) {
        const double x = -0.5 * len + double(i) * dx;
        const double v_i = v + x * r;
        y -= coeff * std::abs(v_i) * v_i;
        n -= coeff * x * std::abs(v_i) * v_i;
      }
      const auto with_rate = stateDerivative(model, s, ActuatorCommand{}, Current{});
      const auto without_rate = stateDerivative(without, s, ActuatorCommand{}, Current{});
      const auvlos::Vec6<double> drag = model.mass * (with_rate.nu - without_rate.nu);
      INFO("r " << r << " v " << v);
      const double scale = 1e-9 * (std::abs(y) + std::abs(n)) + 1e-12;
      CHECK_THAT(drag(1), WithinAbs(y, scale));
      CHECK_THAT(drag(5), WithinAbs(n, scale));
      CHECK_THAT(drag(0), WithinAbs(0.0, scale));
      CHECK_THAT(drag(3), WithinAbs(0.0, scale));
      ++checked;
    }
  }
  CHECK(checked == 4 * 45);
}

TEST_CASE("the attitude trigonometry carried to a nearby pose is libm's within rounding", "[plant][remus100]") {
  using auvlos::sim::attitudeTrig;
  using auvlos::sim::attitudeTrigNear;
  using auvlos::sim::AttitudeTrig;
  using auvlos::sim::kNearAngleRad;
  std::srand(13);
  const auto uniform = [](double lo, double hi) { return lo + (hi - lo) * double(std::rand()) / RAND_MAX; };
  for (int k = 0; k < 10000; ++k) {
    auvlos::Vec6<double> base = auvlos::Vec6<double>::Zero();
    base.tail<3>() << uniform(-3.2, 3.2), uniform(-1.4, 1.4), uniform(-7.0, 7.0);
    // Changes up to the series' limit, and some beyond it (libm then).
    const double reach = k % 10 == 0 ? 4.0 * kNearAngleRad : kNearAngleRad;
    auvlos::Vec6<double> eta = base;
    eta.tail<3>() += auvlos::Vec3<double>(uniform(-reach, reach), uniform(-reach, reach), uniform(-reach, reach));
    const AttitudeTrig got = attitudeTrigNear(attitudeTrig(base), base, eta);
    const AttitudeTrig want = attitudeTrig(eta);
    INFO("base " << base.tail<3>().transpose() << ", pose " << eta.tail<3>().transpose());
    const double tol = 4e-16;  // a few ulp of a value in [-1, 1]
    CHECK_THAT(got.sin_roll, WithinAbs(want.sin_roll, tol));
    CHECK_THAT(got.cos_roll, WithinAbs(want.cos_roll, tol));
    CHECK_THAT(got.sin_pitch, WithinAbs(want.sin_pitch, tol));
    CHECK_THAT(got.cos_pitch, WithinAbs(want.cos_pitch, tol));
    CHECK_THAT(got.sin_yaw, WithinAbs(want.sin_yaw, tol));
    CHECK_THAT(got.cos_yaw, WithinAbs(want.cos_yaw, tol));
  }
}
