/// @file
/// The end-of-run summary of `auvsim`: printed, and written as JSON (keys documented in
/// docs/scenario-format.md, "Summary").
///
/// Capture: the run is captured at the first tick where |y_e| < guidance.capture_m and
/// |z_e| < guidance.capture_m (path-frame errors of the active segment). Capture is re-armed
/// at every waypoint switch; the track statistics cover each leg's ticks from its capture to
/// its end (an uncaptured run reports them as null).
#pragma once

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace auvlos::sim {

/// RMS and maximum of |error| over the ticks it is given.
class TrackStats {
 public:
  void add(double error_m) {
    sum_sq_ += error_m * error_m;
    max_ = std::fabs(error_m) > max_ ? std::fabs(error_m) : max_;
    ++count_;
  }
  std::size_t count() const { return count_; }
  /// RMS [m]; NaN without samples.
  double rms() const { return count_ == 0 ? std::nan("") : std::sqrt(sum_sq_ / static_cast<double>(count_)); }
  /// Largest |error| [m]; NaN without samples.
  double max() const { return count_ == 0 ? std::nan("") : max_; }

 private:
  double sum_sq_{0.0};    ///< sum of squares [m^2]
  double max_{0.0};       ///< largest |error| [m]
  std::size_t count_{0};  ///< samples
};

/// How a waypoint was left behind.
///
/// A waypoint is *reached* when the vehicle came within the acceptance radius
/// (guidance.acceptance_radius_m) of it in 3-D while it was the active target; otherwise it was
/// *passed*: the switching rule (end plane, along-track distance) moved on without it.
struct WaypointRecord {
  int index{0};                 ///< waypoint index in the path (1 = end of the first leg)
  double time_s{0.0};           ///< time the guidance moved on from it (or the run ended) [s]
  double closest_m{0.0};        ///< closest 3-D approach while it was the target [m]
  bool reached{false};          ///< closest_m <= acceptance radius
};

/// One event on the firmware-in-the-loop link (an injected fault, a held tick, a reset).
struct FirmwareEvent {
  double t_s{0.0};    ///< simulated time [s]
  long tick{0};       ///< control tick
  std::string event;  ///< dropped, late, corrupted, stuck, reset, held, unexpected_reset
};

/// Most link events a summary lists (the count goes on).
inline constexpr std::size_t kMaxFirmwareEvents = 1000;

/// What a firmware-in-the-loop run (`auvsim --firmware`) adds: the object "firmware" of
/// summary.json (docs/firmware-in-the-loop.md, "Summary").
struct FirmwareSummary {
  std::string image;                     ///< the ELF file flown
  std::string name;                      ///< the image's name (its HELLO)
  std::string machine;                   ///< QEMU machine
  std::string cpu;                       ///< QEMU CPU
  std::string link;                      ///< ethernet or uart
  std::string scalar;                    ///< float or double: what the image computes in
  long boot_count{0};                    ///< the image's boots since QEMU started (its last HELLO)
  long ticks{0};                         ///< ticks the image ran (a COMMAND came back)
  long commands_applied{0};              ///< of them, commands the plant flew
  long held_ticks{0};                    ///< ticks the plant flew the previous command instead
  double instructions_mean{std::nan("")};  ///< instructions per tick of the image, mean
  long instructions_max{0};              ///< ... largest
  long instructions_min{0};              ///< ... smallest
  long instruction_resolution{0};        ///< instructions per count of the image's cost counter
  double budget_instructions{0.0};       ///< a tick over this is counted in over_budget_ticks
  long over_budget_ticks{0};
  long command_ulps_max{0};              ///< largest distance of a command from the host core's on the same samples [ULP of the image's scalar]
  long command_rpm_ulps_max{0};          ///< ... of the propeller command alone
  double command_max_diff_rudder_rad{0.0};       ///< largest |rudder - host's| [rad]
  double command_max_diff_stern_plane_rad{0.0};  ///< largest |stern plane - host's| [rad]
  double command_max_diff_rpm{0.0};              ///< largest |propeller - host's| [rpm]
  long dropped{0};                       ///< injected faults: NAV frames dropped
  long late{0};                          ///< ... NAV frames delivered after their tick
  long corrupted{0};                     ///< ... NAV frames with a corrupted byte
  long stuck_ticks{0};                   ///< ... ticks the bus carried nothing
  long resets{0};                        ///< ... watchdog resets (and unexpected ones)
  long crc_errors{0};                    ///< the image's counts (over its boots): frames refused by the CRC
  long header_errors{0};                 ///< ... by their type or length
  long late_samples{0};                  ///< ... NAV frames that came after their tick
  long skipped_bytes{0};                 ///< ... bytes skipped to resynchronise
  long events_total{0};                  ///< link events, all of them
  std::vector<FirmwareEvent> events;     ///< the first kMaxFirmwareEvents
};

struct Summary {
  std::string scenario;                 ///< scenario name
  std::string vehicle;                  ///< the vehicle model flown (`vehicle.model`: remus100, torpedo)
  std::string status;                   ///< mission status (see MissionStatus)
  bool reached{false};                  ///< mission completed
  int waypoints_reached{0};             ///< leg end points come within the acceptance radius of
  int waypoints_passed{0};              ///< leg end points switched past outside the acceptance radius
  double worst_miss_m{std::nan("")};    ///< largest closest approach over the waypoints left behind [m]
  int waypoints_total{0};               ///< leg end points (number of waypoints - 1)
  double sim_time_s{0.0};               ///< simulated time [s]
  double path_length_m{0.0};            ///< distance travelled [m]
  bool captured{false};                 ///< the capture condition was met
  double capture_time_s{std::nan("")};  ///< time of capture [s]
  double cross_track_rms_m{std::nan("")};     ///< RMS of y_e after capture [m]
  double cross_track_max_m{std::nan("")};     ///< max |y_e| after capture [m]
  double vertical_track_rms_m{std::nan("")};  ///< RMS of z_e after capture [m]
  double vertical_track_max_m{std::nan("")};  ///< max |z_e| after capture [m]
  double final_position_error_m{std::nan("")};  ///< distance from the end point at the end [m]
  double wall_time_s{0.0};              ///< wall-clock time of the simulation loop [s]
  double real_time_factor{0.0};         ///< sim_time_s / wall_time_s
  int nav_fault_ticks{0};               ///< ticks with a scheduled navigation fault active
  int nav_non_finite_ticks{0};          ///< ticks the health check found a non-finite sample (command held)
  int nav_stale_ticks{0};               ///< ticks reported stale (no new fix for longer than stale_time_s)
  int nav_jump_ticks{0};                ///< ticks with a rejected position jump
  int nav_jumps_accepted{0};            ///< jumped tracks confirmed and taken over
  int nav_dead_reckoned_ticks{0};       ///< ticks flown on a dead-reckoned position
  int nav_held_ticks{0};                ///< ticks whose command was held
  double rudder_saturated_s{0.0};       ///< time the rudder command was at its limit [s]
  double stern_plane_saturated_s{0.0};  ///< time the stern-plane command was at its limit [s]
  double propeller_saturated_s{0.0};    ///< time the speed loop's propeller command was at the rpm limit [s]
  int exit_code{0};                     ///< 0 completed, 1 failed
  std::vector<WaypointRecord> waypoints;  ///< one record per waypoint left behind, in order
  std::optional<FirmwareSummary> firmware;  ///< a firmware-in-the-loop run's own figures
};

/// The summary as a JSON object (RFC 8259; one key per line in the documented order, numbers
/// with 9 significant digits, non-finite numbers as null).
std::string toJson(const Summary& s);
/// The summary as a few human-readable lines.
std::string toText(const Summary& s);

}  // namespace auvlos::sim
