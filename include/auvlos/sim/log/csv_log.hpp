/// @file
/// The CSV log of a run: header with units in the column names, one row per logged tick,
/// numbers formatted deterministically (`std::to_chars`, 9 significant digits, C locale
/// independent), so the same scenario and seed give a byte-identical file. Written through
/// `AtomicFile`: the log exists only once the run is complete.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "auvlos/sim/log/atomic_file.hpp"
#include "auvlos/sim/log/sample.hpp"

namespace auvlos::sim {

/// The column names, in order.
/// Columns are only ever appended at the end, so readers by position keep working.
inline constexpr std::array<const char*, 52> kCsvColumns{
    "t_s",         "x_m",         "y_m",          "z_m",          "phi_rad",         "theta_rad",
    "psi_rad",     "u_mps",       "v_mps",        "w_mps",        "p_radps",         "q_radps",
    "r_radps",     "delta_r_rad", "delta_s_rad",  "n_rpm",        "delta_r_cmd_rad", "delta_s_cmd_rad",
    "n_cmd_rpm",   "psi_d_rad",   "theta_d_rad",  "u_d_mps",      "segment",         "x_e_m",
    "y_e_m",       "z_e_m",       "V_e_m2",       "status",       "nav_health",      "nav_action",
    "nav_fix_age_s",
    // The navigation sample the tick was given (noise and faults included), printed so that it
    // reads back to the same double: auvreplay feeds these to the Mission bit for bit.
    "nav_x_m",     "nav_y_m",     "nav_z_m",      "nav_phi_rad",  "nav_theta_rad",   "nav_psi_rad",
    "nav_u_mps",   "nav_v_mps",   "nav_q_radps",  "nav_r_radps",
    // 1 while the loop's command was at its actuator limit over the tick (the speed loop's
    // actuator is the propeller), else 0; the summary's *_saturated_s add these up.
    "rudder_saturated", "stern_plane_saturated", "propeller_saturated",
    // Each tail fin's state and allocated command (torpedo per-fin convention, vehicle.hpp).
    "delta_1_rad", "delta_2_rad", "delta_3_rad",  "delta_4_rad",
    "delta_1_cmd_rad", "delta_2_cmd_rad", "delta_3_cmd_rad", "delta_4_cmd_rad"};

/// Append `value` with 9 significant digits ("%.9g"-like, shortest of fixed/scientific).
void appendNumber(std::string& out, double value);
/// Append `value` in the shortest form that reads back to the same double (nan, inf spelled so).
void appendExactNumber(std::string& out, double value);

class CsvLog {
 public:
  /// Start a temporary beside `path` (AtomicFile) and write the header: kCsvColumns, then
  /// `extra_columns` (a firmware-in-the-loop run's, docs/firmware-in-the-loop.md).
  explicit CsvLog(const std::string& path, const std::vector<std::string>& extra_columns = {});
  /// One row; `extra_values` are the extra columns' values, comma-separated.
  void write(const TickSample& s, const std::string& extra_values = {});
  /// Complete the log: rename it over `path`.
  void commit() { file_.commit(); }
  /// Drop the partial log (also what the destructor does without `commit()`).
  void discard() noexcept { file_.discard(); }
  const std::string& path() const { return file_.path(); }
  /// The temporary the rows go to until `commit()`.
  const std::string& tempPath() const { return file_.tempPath(); }

 private:
  AtomicFile file_;
  bool extra_{false};  ///< extra columns follow kCsvColumns
  std::string line_;   ///< reused row buffer
};

}  // namespace auvlos::sim
