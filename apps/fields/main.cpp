/// @file
/// auvfields: sample auvlos's fields on grids and write CSV files for the seed's field
/// figures (Fig. 1-4), drawn by apps/fields/plot_fields.py.
///
/// Every value comes from the library's own field code:
///  - Fig. 1: `attractivePotential` (potential_terms.hpp), quadratic within d*, conic beyond;
///  - Fig. 2: `repulsivePotential` of one obstacle, with the surface distance clamped like
///    `PotentialField::evaluate` does;
///  - Fig. 3: `PotentialField::evaluate` (total U and F) with the two close obstacles of
///    scenarios/local_minimum.yaml, and the streamline of `FieldPlanner::sampleStreamline`
///    that stalls in the local minimum;
///  - Fig. 4: `LandmarkField` (seed eq. 5) of points sampled on a straight line, and the
///    Nelson et al. (2007) straight-line field `LineField` with a few streamlines flown at
///    unit speed along its course command.
///
/// Conventions: NED, x north, y east [m]; the plane z = 0 (all obstacles and goals in it).
/// Output (OUT_DIR): grid_*.csv (one row per node, x outer, y inner), streamline_*.csv and
/// fields.json with the parameters and the points to mark. Exit 0 on success, 2 on a bad
/// command line, 3 for an output that cannot be written, 1 when a field refuses its parameters.
/// Outputs as in every auvlos tool (docs/exit-codes.md): OUT_DIR is created and locked for
/// the run, and each file is written to a unique temporary renamed over it when complete, so
/// a failed or concurrent run never leaves a half-written or interleaved file.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "../common/exit_codes.hpp"
#include "auvlos/field/landmark_field.hpp"
#include "auvlos/field/line_field.hpp"
#include "auvlos/field/potential_field.hpp"
#include "auvlos/field/potential_terms.hpp"
#include "auvlos/planner/field_planner.hpp"
#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/output_dir.hpp"
#include "auvlos/status.hpp"
#include "auvlos/types.hpp"

namespace {

using auvlos::Status;
using Vec3 = auvlos::Vec3<double>;

constexpr int kExitFieldError = 1;  // a field refused its parameters (a bug: they are fixed)
using auvlos::sim::kExitBadInput;
using auvlos::sim::kExitOutputError;

const char* const kHelp = R"(Writes
  OUT_DIR/grid_attractive.csv      x_m,y_m,U_att            (seed Fig. 1)
  OUT_DIR/grid_repulsive.csv       x_m,y_m,U_rep,clearance_m (seed Fig. 2)
  OUT_DIR/grid_local_minimum.csv   x_m,y_m,U,F_x,F_y        (seed Fig. 3)
  OUT_DIR/streamline_local_minimum.csv  x_m,y_m
  OUT_DIR/grid_landmark_field.csv  x_m,y_m,dir_x,dir_y      (seed Fig. 4, eq. 5)
  OUT_DIR/grid_line_field.csv      x_m,y_m,chi_d_rad,e_y_m  (Nelson et al. 2007)
  OUT_DIR/streamlines_line_field.csv  id,x_m,y_m
  OUT_DIR/fields.json              parameters and the points to mark
NED plane z = 0: x north, y east [m]. Then draw them with
  /usr/bin/python3 apps/fields/plot_fields.py OUT_DIR
exit codes: 0 written; 1 a field refused its parameters; 2 bad command line;
3 the output cannot be written.
)";

/// A regular grid over [min, max] in each axis with the given spacing [m].
struct Grid {
  double x_min_m, x_max_m, y_min_m, y_max_m, step_m;
  int nx() const { return static_cast<int>(std::lround((x_max_m - x_min_m) / step_m)) + 1; }
  int ny() const { return static_cast<int>(std::lround((y_max_m - y_min_m) / step_m)) + 1; }
  double x(int i) const { return x_min_m + step_m * i; }
  double y(int j) const { return y_min_m + step_m * j; }
};

/// Seed Fig. 1: a goal at the origin; quadratic bowl within d*, cone beyond.
constexpr double kAttGain = 1.0;         // zeta [1/m^2]
constexpr double kAttSwitchM = 20.0;     // d* [m]
constexpr Grid kAttGrid{-50, 50, -50, 50, 2};

/// Seed Fig. 2: one obstacle at the origin.
constexpr double kRepRadiusM = 5.0;      // obstacle radius [m]
constexpr double kRepGain = 100.0;       // eta [m^2]
constexpr double kRepInfluenceM = 20.0;  // rho0 [m]
constexpr Grid kRepGrid{-30, 30, -30, 30, 0.5};

/// Seed Fig. 3: the field of scenarios/local_minimum.yaml (two obstacles side by side).
const Vec3 kMinStart{0, 0, 0};
const Vec3 kMinGoal{300, 0, 0};
const std::array<Vec3, 2> kMinObstacles{Vec3{150, 14, 0}, Vec3{150, -14, 0}};
constexpr double kMinObstacleRadiusM = 10.0;
constexpr double kMinAttGain = 1.0;         // zeta [1/m^2]
constexpr double kMinAttSwitchM = 50.0;     // d* [m]
constexpr double kMinRepGain = 20000.0;     // eta [m^2]
constexpr double kMinRepInfluenceM = 40.0;  // rho0 [m]
constexpr Grid kMinGrid{-20, 320, -120, 120, 2};
constexpr double kMinRefineStepM = 0.05;       // downhill walk step from the stalled point [m]
constexpr int kMinRefineMaxSteps = 2000;       // at most 100 m of walking

/// Seed Fig. 4 and the Nelson line field: a line through the origin, course 45 deg.
constexpr double kLineCourseRad = auvlos::kPi<double> / 4;
constexpr double kLineHalfLengthM = 100.0;     // landmarks from -100 m to 100 m along it
constexpr double kLandmarkSpacingM = 10.0;
constexpr double kLineApproachRad = auvlos::kPi<double> / 3;  // chi_inf = 60 deg
constexpr double kLineGainPerM = 0.05;         // k [1/m]
constexpr Grid kLineGrid{-100, 100, -100, 100, 10};
constexpr double kStreamStepM = 1.0;           // streamline step at unit speed [m]
constexpr int kStreamSteps = 320;
const std::array<Vec3, 4> kStreamStarts{Vec3{20, -95, 0}, Vec3{-40, -95, 0}, Vec3{-95, 15, 0}, Vec3{-95, 75, 0}};

/// "%.9g" of a finite value; "nan" otherwise.
std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", std::isfinite(v) ? v : std::nan(""));
  return buf;
}

/// A CSV file, complete at close() or not at all; throws sim::OutputError when it cannot be
/// written.
class Csv {
 public:
  Csv(const std::string& path, const std::string& header) : file_(path) { file_.stream() << header << '\n'; }
  void row(std::initializer_list<double> values) {
    bool first = true;
    for (const double v : values) {
      file_.stream() << (first ? "" : ",") << num(v);
      first = false;
    }
    file_.stream() << '\n';
  }
  void close() { file_.commit(); }

 private:
  auvlos::sim::AtomicFile file_;
};

void expectOk(Status st, const char* what) {
  if (st != Status::kOk) {
    throw std::logic_error(std::string(what) + ": " + auvlos::toString(st));
  }
}

void writeAttractive(const std::string& dir) {
  Csv csv(dir + "/grid_attractive.csv", "x_m,y_m,U_att");
  for (int i = 0; i < kAttGrid.nx(); ++i) {
    for (int j = 0; j < kAttGrid.ny(); ++j) {
      const Vec3 q{kAttGrid.x(i), kAttGrid.y(j), 0};
      csv.row({q.x(), q.y(), auvlos::attractivePotential(q.norm(), kAttGain, kAttSwitchM)});
    }
  }
  csv.close();
}

void writeRepulsive(const std::string& dir) {
  using Field = auvlos::PotentialField<double, 1>;
  Csv csv(dir + "/grid_repulsive.csv", "x_m,y_m,U_rep,clearance_m");
  for (int i = 0; i < kRepGrid.nx(); ++i) {
    for (int j = 0; j < kRepGrid.ny(); ++j) {
      const Vec3 q{kRepGrid.x(i), kRepGrid.y(j), 0};
      const double rho = auvlos::surfaceDistance(q, kRepRadiusM);
      const double rho_clamped = rho > Field::kMinSurfaceDistance ? rho : Field::kMinSurfaceDistance;
      csv.row({q.x(), q.y(), auvlos::repulsivePotential(rho_clamped, kRepGain, kRepInfluenceM), rho});
    }
  }
  csv.close();
}

struct LocalMinimum {
  auvlos::FieldPlanResult<double> streamline;  ///< the sampled streamline's outcome
  Vec3 minimum_ned{Vec3::Zero()};              ///< smallest U near where it stalled [m]
  double minimum_potential{0.0};               ///< U there [-]
  double minimum_force{0.0};                   ///< |F| there [1/m]
};

LocalMinimum writeLocalMinimum(const std::string& dir) {
  using Field = auvlos::PotentialField<double, 2>;
  constexpr std::size_t kMaxSamples = 6000;
  Field field;
  auvlos::PotentialFieldParams<double> p;
  p.attractive_gain = kMinAttGain;
  p.switch_distance_m = kMinAttSwitchM;
  p.repulsive_gain = kMinRepGain;
  p.influence_distance_m = kMinRepInfluenceM;
  expectOk(field.setParams(p), "local-minimum field parameters");
  expectOk(field.setGoal(kMinGoal), "local-minimum goal");
  for (const Vec3& c : kMinObstacles) {
    expectOk(field.addObstacle(c, kMinObstacleRadiusM), "local-minimum obstacle");
  }

  Csv grid(dir + "/grid_local_minimum.csv", "x_m,y_m,U,F_x,F_y");
  for (int i = 0; i < kMinGrid.nx(); ++i) {
    for (int j = 0; j < kMinGrid.ny(); ++j) {
      const Vec3 q{kMinGrid.x(i), kMinGrid.y(j), 0};
      const auto s = field.evaluate(q);
      grid.row({q.x(), q.y(), s.potential, s.force_ned.x(), s.force_ned.y()});
    }
  }
  grid.close();

  auvlos::FieldPlanner<double> planner;
  auvlos::FieldPlannerParams<double> pp;
  pp.step_m = 1.0;
  pp.max_steps = kMaxSamples;
  expectOk(planner.setParams(pp), "planner parameters");
  auto samples = std::make_unique<std::array<Vec3, kMaxSamples>>();
  LocalMinimum out;
  out.streamline = planner.sampleStreamline(field, kMinStart, *samples);
  Csv line(dir + "/streamline_local_minimum.csv", "x_m,y_m");
  for (std::size_t k = 0; k < out.streamline.points; ++k) {
    line.row({(*samples)[k].x(), (*samples)[k].y()});
  }
  line.close();

  // The local minimum itself: from where the streamline stalled, walk downhill on U over the
  // 8 neighbours at kMinRefineStepM until none is lower (a discrete local minimum of U).
  out.minimum_ned = out.streamline.final_pos_ned;
  out.minimum_potential = field.evaluate(out.minimum_ned).potential;
  for (int iter = 0; iter < kMinRefineMaxSteps; ++iter) {
    Vec3 best = out.minimum_ned;
    for (int di = -1; di <= 1; ++di) {
      for (int dj = -1; dj <= 1; ++dj) {
        const Vec3 q = out.minimum_ned + kMinRefineStepM * Vec3{double(di), double(dj), 0};
        const auto s = field.evaluate(q);
        if (s.clearance_m > 0 && s.potential < out.minimum_potential) {
          out.minimum_potential = s.potential;
          best = q;
        }
      }
    }
    if (best == out.minimum_ned) {
      break;
    }
    out.minimum_ned = best;
  }
  out.minimum_force = field.evaluate(out.minimum_ned).force_ned.norm();
  return out;
}

/// A point of the line at along-line distance s [m].
Vec3 linePoint(double s_m) { return Vec3{std::cos(kLineCourseRad) * s_m, std::sin(kLineCourseRad) * s_m, 0}; }

void writeLandmarkField(const std::string& dir) {
  constexpr std::size_t kMaxLandmarks = 64;
  auvlos::LandmarkField<double, kMaxLandmarks> field;
  for (double s = -kLineHalfLengthM; s <= kLineHalfLengthM + 1e-9; s += kLandmarkSpacingM) {
    expectOk(field.add(linePoint(s)), "landmark");
  }
  Csv csv(dir + "/grid_landmark_field.csv", "x_m,y_m,dir_x,dir_y");
  // Half a grid step off the line grid, so that no node sits on a landmark.
  const double offset = kLineGrid.step_m / 2;
  for (int i = 0; i < kLineGrid.nx(); ++i) {
    for (int j = 0; j < kLineGrid.ny(); ++j) {
      const Vec3 q{kLineGrid.x(i) + offset, kLineGrid.y(j) + offset, 0};
      const auto s = field.evaluate(q);
      csv.row({q.x(), q.y(), s.direction_ned.x(), s.direction_ned.y()});
    }
  }
  csv.close();
}

void writeLineField(const std::string& dir) {
  auvlos::LineField<double> field;
  auvlos::LineFieldParams<double> p;
  p.approach_angle_rad = kLineApproachRad;
  p.gain_per_m = kLineGainPerM;
  expectOk(field.setParams(p), "line field parameters");
  expectOk(field.setLine(Vec3::Zero(), kLineCourseRad), "line");

  Csv grid(dir + "/grid_line_field.csv", "x_m,y_m,chi_d_rad,e_y_m");
  for (int i = 0; i < kLineGrid.nx(); ++i) {
    for (int j = 0; j < kLineGrid.ny(); ++j) {
      const Vec3 q{kLineGrid.x(i), kLineGrid.y(j), 0};
      const auto out = field.compute(q);
      expectOk(out.status, "line field");
      grid.row({q.x(), q.y(), out.course_rad, out.cross_track_m});
    }
  }
  grid.close();

  Csv lines(dir + "/streamlines_line_field.csv", "id,x_m,y_m");
  for (std::size_t id = 0; id < kStreamStarts.size(); ++id) {
    Vec3 q = kStreamStarts[id];
    for (int k = 0; k <= kStreamSteps; ++k) {
      lines.row({static_cast<double>(id), q.x(), q.y()});
      const auto out = field.compute(q);
      expectOk(out.status, "line field");
      q += kStreamStepM * Vec3{std::cos(out.course_rad), std::sin(out.course_rad), 0};
    }
  }
  lines.close();
}

/// A number for fields.json: null when it is not finite (JSON has no NaN).
nlohmann::ordered_json jsonNum(double v) {
  if (!std::isfinite(v)) {
    return nullptr;
  }
  return std::strtod(num(v).c_str(), nullptr);  // the 9 digits the CSV files keep
}

nlohmann::ordered_json jsonVec2(const Vec3& v) { return {jsonNum(v.x()), jsonNum(v.y())}; }

void writeMetadata(const std::string& dir, const LocalMinimum& lm) {
  using Json = nlohmann::ordered_json;
  Json j;
  j["attractive"] = {{"goal_ned_m", {0, 0}}, {"attractive_gain", jsonNum(kAttGain)},
                     {"switch_distance_m", jsonNum(kAttSwitchM)}};
  j["repulsive"] = {{"center_ned_m", {0, 0}}, {"radius_m", jsonNum(kRepRadiusM)},
                    {"repulsive_gain", jsonNum(kRepGain)}, {"influence_distance_m", jsonNum(kRepInfluenceM)}};
  Json obstacles = Json::array();
  for (const Vec3& c : kMinObstacles) {
    obstacles.push_back({{"center_ned_m", jsonVec2(c)}, {"radius_m", jsonNum(kMinObstacleRadiusM)}});
  }
  Json& m = j["local_minimum"];
  m["start_ned_m"] = jsonVec2(kMinStart);
  m["goal_ned_m"] = jsonVec2(kMinGoal);
  m["obstacles"] = obstacles;
  m["attractive_gain"] = jsonNum(kMinAttGain);
  m["switch_distance_m"] = jsonNum(kMinAttSwitchM);
  m["repulsive_gain"] = jsonNum(kMinRepGain);
  m["influence_distance_m"] = jsonNum(kMinRepInfluenceM);
  m["streamline_status"] = auvlos::toString(lm.streamline.status);
  m["streamline_steps"] = lm.streamline.steps;
  m["stall_ned_m"] = jsonVec2(lm.streamline.final_pos_ned);
  m["minimum_ned_m"] = jsonVec2(lm.minimum_ned);
  m["minimum_potential"] = jsonNum(lm.minimum_potential);
  m["minimum_force"] = jsonNum(lm.minimum_force);
  m["minimum_distance_to_goal_m"] = jsonNum((lm.minimum_ned - kMinGoal).norm());
  j["line"] = {{"origin_ned_m", {0, 0}},
               {"course_rad", jsonNum(kLineCourseRad)},
               {"half_length_m", jsonNum(kLineHalfLengthM)},
               {"landmark_spacing_m", jsonNum(kLandmarkSpacingM)},
               {"approach_angle_rad", jsonNum(kLineApproachRad)},
               {"gain_per_m", jsonNum(kLineGainPerM)}};
  auvlos::sim::AtomicFile out(dir + "/fields.json");
  out.stream() << j.dump(2) << '\n';
  out.commit();
}

int run(int argc, char** argv) {
  std::string dir;
  CLI::App app{"Sample the potential fields and vector fields of auvlos on grids.", "auvfields"};
  app.add_option("OUT_DIR", dir, "output folder (created with its parents, locked for the run)")->required();
  app.footer(kHelp);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) {  // --help
      return app.exit(e);
    }
    std::cerr << "auvfields: " << e.what() << " (see --help)\n";
    return kExitBadInput;
  }
  if (dir.find_first_of(std::string("\0\n\r\t", 4)) != std::string::npos) {
    std::cerr << "auvfields: OUT_DIR must not contain control characters (see --help)\n";
    return kExitBadInput;
  }
  try {
    const auvlos::sim::OutputLock lock(dir);  // held until every file is written
    writeAttractive(dir);
    writeRepulsive(dir);
    const LocalMinimum lm = writeLocalMinimum(dir);
    writeLandmarkField(dir);
    writeLineField(dir);
    writeMetadata(dir, lm);
    std::cout << "auvfields: wrote the field grids to " << dir << "/ (local minimum: streamline "
              << auvlos::toString(lm.streamline.status) << " after " << lm.streamline.steps << " steps, U minimum at ["
              << num(lm.minimum_ned.x()) << ", " << num(lm.minimum_ned.y()) << "] m)\n";
    return 0;
  } catch (const std::logic_error& e) {
    std::cerr << "auvfields: " << e.what() << '\n';
    return kExitFieldError;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // the output could not be written (or memory ran out)
    std::cerr << "auvfields: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "auvfields: unexpected error\n";
  }
  return kExitOutputError;
}
