// CSV log: header, deterministic number formatting, atomic replacement of an earlier log.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <limits>
#include <string>
#include <unistd.h>

#include <limits>

#include <nlohmann/json.hpp>

#include "auvlos/sim/log/csv_log.hpp"
#include "auvlos/sim/log/summary.hpp"
#include "sim/sim_test_support.hpp"

using auvlos::sim::CsvLog;
using auvlos::sim::TickSample;

namespace {

using sim_test::readAll;

bool exists(const std::string& path) { return std::ifstream(path).good(); }

/// Files beside `path` named like its temporaries (`<path>.tmp.XXXXXX`).
int temporariesOf(const std::string& path) {
  const std::filesystem::path p(path);
  int n = 0;
  for (const auto& entry : std::filesystem::directory_iterator(p.parent_path())) {
    n += entry.path().filename().string().rfind(p.filename().string() + ".tmp", 0) == 0 ? 1 : 0;
  }
  return n;
}

std::string tempName(const char* stem) {
  return std::string("/tmp/auvlos_") + stem + "_" + std::to_string(::getpid()) + ".csv";
}

}  // namespace

TEST_CASE("numbers are written with nine significant digits independent of locale", "[log]") {
  const auto fmt = [](double v) {
    std::string s;
    auvlos::sim::appendNumber(s, v);
    return s;
  };
  CHECK(fmt(0.0) == "0");
  CHECK(fmt(-0.0) == "0");
  CHECK(fmt(1.3) == "1.3");
  CHECK(fmt(-2.5) == "-2.5");
  CHECK(fmt(3.14159265358979) == "3.14159265");
  CHECK(fmt(123456789012.0) == "1.23456789e+11");
  CHECK(fmt(1e-7) == "1e-07");
}

TEST_CASE("the log header names every column with its unit in the documented order", "[log]") {
  const std::string path = tempName("header");
  {
    CsvLog log(path);
    TickSample s;
    s.t_s = 0.5;
    s.eta << 1, 2, 3, 0.1, 0.2, 0.3;
    s.segment = 2;
    s.status = "finished";
    s.nav.pos_ned << 1.0 / 3.0, -2.5, 1e-300;  // printed to read back exactly
    s.nav.sway_mps = std::numeric_limits<double>::quiet_NaN();
    s.stern_plane_saturated = true;
    s.fins_rad = {0.25, -0.25, 0.0, 0.0};
    s.fin_commands_rad = {0.0, 0.0, -0.125, 0.125};
    log.write(s);
    log.commit();
  }
  const std::string text = readAll(path);
  const std::string header = text.substr(0, text.find('\n'));
  CHECK(header ==
        "t_s,x_m,y_m,z_m,phi_rad,theta_rad,psi_rad,u_mps,v_mps,w_mps,p_radps,q_radps,r_radps,"
        "delta_r_rad,delta_s_rad,n_rpm,delta_r_cmd_rad,delta_s_cmd_rad,n_cmd_rpm,psi_d_rad,theta_d_rad,"
        "u_d_mps,segment,x_e_m,y_e_m,z_e_m,V_e_m2,status,nav_health,nav_action,nav_fix_age_s,"
        "nav_x_m,nav_y_m,nav_z_m,nav_phi_rad,nav_theta_rad,nav_psi_rad,nav_u_mps,nav_v_mps,nav_q_radps,nav_r_radps,"
        "rudder_saturated,stern_plane_saturated,propeller_saturated,"
        "delta_1_rad,delta_2_rad,delta_3_rad,delta_4_rad,"
        "delta_1_cmd_rad,delta_2_cmd_rad,delta_3_cmd_rad,delta_4_cmd_rad");
  CHECK(text.substr(header.size() + 1) ==
        "0.5,1,2,3,0.1,0.2,0.3,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,2,0,0,0,0,finished,ok,use,0,"
        "0.3333333333333333,-2.5,1e-300,0,0,0,0,nan,0,0,0,1,0,0.25,-0.25,0,0,0,0,-0.125,0.125\n");
  // The shortest round-trip form: 1/3 comes back as the same double.
  CHECK(std::stod("0.3333333333333333") == 1.0 / 3.0);
  std::remove(path.c_str());
}

TEST_CASE("a run that fails mid-way leaves the earlier log intact and no temporary", "[log]") {
  const std::string path = tempName("atomic");
  {
    std::ofstream earlier(path);
    earlier << "earlier run\n";
  }
  const auto failing_run = [&path] {
    CsvLog log(path);
    TickSample s;
    for (int i = 0; i < 1000; ++i) {
      s.t_s = i * 0.1;
      log.write(s);
    }
    REQUIRE(exists(log.tempPath()));  // the rows go to the temporary
    CHECK(log.tempPath().rfind(path + ".tmp.", 0) == 0);
    throw std::runtime_error("plant failed");
  };
  CHECK_THROWS_AS(failing_run(), std::runtime_error);
  CHECK(readAll(path) == "earlier run\n");
  CHECK(temporariesOf(path) == 0);

  // A completed run replaces it.
  {
    CsvLog log(path);
    log.write(TickSample{});
    CHECK(readAll(path) == "earlier run\n");  // not clobbered before the commit
    log.commit();
  }
  CHECK(readAll(path).rfind("t_s,", 0) == 0);
  CHECK(temporariesOf(path) == 0);
  std::remove(path.c_str());
}

TEST_CASE("a log that cannot be created is an error at once", "[log]") {
  CHECK_THROWS_AS(CsvLog("/nonexistent-dir/for/sure/log.csv"), std::runtime_error);
}

TEST_CASE("the summary JSON has every documented key and null for missing statistics", "[log]") {
  auvlos::sim::Summary s;
  s.scenario = "a \"quoted\" name";
  s.status = "time_limit";
  s.exit_code = 1;
  const std::string json = auvlos::sim::toJson(s);
  for (const char* key :
       {"scenario", "vehicle", "status", "reached", "waypoints_reached", "waypoints_total", "sim_time_s", "path_length_m",
        "captured", "capture_time_s", "cross_track_rms_m", "cross_track_max_m", "vertical_track_rms_m",
        "vertical_track_max_m", "final_position_error_m", "wall_time_s", "real_time_factor", "nav_fault_ticks",
        "nav_non_finite_ticks", "nav_stale_ticks", "nav_jump_ticks", "nav_jumps_accepted", "nav_dead_reckoned_ticks",
        "nav_held_ticks", "rudder_saturated_s", "stern_plane_saturated_s", "propeller_saturated_s", "exit_code"}) {
    CAPTURE(key);
    CHECK(json.find(std::string("\"") + key + "\": ") != std::string::npos);
  }
  CHECK(json.find("\"cross_track_rms_m\": null") != std::string::npos);
  CHECK(json.find("\"scenario\": \"a \\\"quoted\\\" name\"") != std::string::npos);
  CHECK(json.find("\"exit_code\": 1\n}") != std::string::npos);
}

TEST_CASE("track statistics are the RMS and the largest magnitude", "[log]") {
  auvlos::sim::TrackStats stats;
  CHECK(std::isnan(stats.rms()));
  stats.add(3.0);
  stats.add(-4.0);
  // rms of {3, -4} = sqrt((9 + 16) / 2)
  CHECK_THAT(stats.rms(), Catch::Matchers::WithinAbs(std::sqrt(12.5), 1e-12));
  CHECK(stats.max() == 4.0);
}

TEST_CASE("the summary JSON stays valid JSON whatever bytes the strings hold", "[log]") {
  auvlos::sim::Summary s;
  s.scenario = std::string("bad \xff\xfe utf-8, a NUL \0 and a\ttab", 31);
  s.status = "\x01\x1f\"\\";
  s.sim_time_s = std::numeric_limits<double>::infinity();
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(auvlos::sim::toJson(s)));  // RFC 8259, else it throws
  CHECK(j.at("status") == "\x01\x1f\"\\");
  CHECK(j.at("sim_time_s").is_null());
  CHECK(j.at("scenario").get<std::string>().find("\xEF\xBF\xBD") != std::string::npos);  // U+FFFD for bad bytes
}
