/// @file
/// Reading a navigation log for `auvreplay`: a CSV of time and position, optionally attitude,
/// surge speed and body rates, one row per navigation fix. Columns are found by header name
/// (any order, unknown columns ignored), with a few common aliases (docs/replay.md, "Input").
///
/// Strict: a missing required column, a duplicate or ambiguous column, a row with the wrong
/// number of cells or a cell that is not a number raises one `NavLogError` whose message reads
/// `FILE:LINE: column 'x_m': not a number (got 'abc')`. A cell spelled `nan` (or `inf`) is a
/// number: it reaches the guidance, which reports it as a status on that row.
#pragma once

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "auvlos/autopilot/autopilot.hpp"

namespace auvlos::sim {

/// Input limits of the reader (docs/input-limits.md): checked while reading, so a huge or
/// endless input fails once it passes them, without being held in memory first.
inline constexpr std::size_t kMaxNavLogRows = 2000000;     ///< data rows (11 h at 50 Hz)
inline constexpr std::size_t kMaxNavLogLineBytes = 4096;   ///< bytes of one line

/// The one error the reader throws; `what()` is the complete, user-facing message.
class NavLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One navigation fix.
struct NavSample {
  double t_s{0.0};           ///< time stamp [s]
  NavState<double> nav{};    ///< position NED [m]; attitude [rad], surge [m/s], rates [rad/s] when logged (else 0)
};

/// One accepted header name of a quantity.
struct NavColumnName {
  const char* name;  ///< header name, e.g. "heading_deg"
  double scale;      ///< multiplies the cell into the canonical unit (1, or pi/180 for degrees)
};

/// A quantity of the navigation log and the header names that give it.
struct NavColumn {
  const char* quantity;              ///< canonical name, e.g. "x_m"
  bool required;                     ///< the log must have it
  std::vector<NavColumnName> names;  ///< accepted header names, canonical first
};

/// The columns the reader knows, in the order of the docs table.
const std::vector<NavColumn>& navColumns();

struct NavLog {
  std::string origin;                  ///< file name used in messages
  std::vector<NavSample> rows;         ///< every data row, in file order
  bool has_roll{false};                ///< phi given
  bool has_heading{false};             ///< psi given (rad or deg)
  bool has_pitch{false};               ///< theta given
  bool has_surge{false};               ///< u given
  bool has_pitch_rate{false};          ///< q given
  bool has_yaw_rate{false};            ///< r given
  /// Heading, pitch, surge, q and r are all given: the controllers can be replayed.
  bool hasControlInputs() const {
    return has_heading && has_pitch && has_surge && has_pitch_rate && has_yaw_rate;
  }
  /// Canonical names of the controller inputs that are missing (empty when none is).
  std::vector<std::string> missingControlInputs() const;
};

/// Read a navigation log file.
/// @throws NavLogError naming file, line and column; or saying the path is a folder, cannot
///         be opened (and why) or cannot be read
NavLog readNavLog(const std::string& path);

/// Same, from a stream (`origin` names it in messages).
NavLog parseNavLog(std::istream& in, const std::string& origin);

}  // namespace auvlos::sim
