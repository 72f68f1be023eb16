/* The guidance side of the auvlos link (include/auvlos/link/link.h), shared by the
 * firmware-in-the-loop images: it serves the link on every port of the board (board.h),
 * answers HELLO, collects the parameters and the waypoints, starts the mission and runs one
 * control tick per TICK frame on the newest navigation sample, answering with a COMMAND.
 * What the mission is (the C++ core's Mission, or the C API) is the image's: it hands in its
 * operations. No heap; static storage only. */
#ifndef AUVLOS_FW_FIL_LINK_SERVER_H
#define AUVLOS_FW_FIL_LINK_SERVER_H

#include <stdint.h>

#include "auvlos/link/link.h"

#ifdef __cplusplus
extern "C" {
#endif

/** Most waypoints the server keeps for a START (an image may take fewer: max_waypoints). */
#define FIL_SERVER_MAX_WAYPOINTS 16u

/** What an image's mission does for the server. */
typedef struct fil_mission_ops {
  const char* name;        /**< image name, in HELLO (at most 19 characters kept) */
  uint8_t scalar_bytes;    /**< 4: float, 8: double */
  uint16_t max_waypoints;  /**< path capacity, <= FIL_SERVER_MAX_WAYPOINTS */
  /** Store one parameter for the next START. @return an auvlos_link_param_result */
  uint8_t (*set_param)(uint16_t id, double value);
  /** Forget the stored parameters (back to the image's defaults): a new set-up begins. */
  void (*reset_params)(void);
  /** Take the stored parameters and the path; `ack` gets the core's status and the stage. */
  void (*start)(const auvlos_link_waypoint_t* waypoints, uint16_t count, double period_s,
                auvlos_link_start_ack_t* ack);
  /** One control tick: `nav` is the newest sample (NULL before the first), `gap_ticks` the
   *  control periods since the previous tick (1 unless ticks were skipped). Fills the
   *  mission's part of `out`: commands, diagnostics, statuses, cost_instructions. */
  void (*tick)(const auvlos_link_nav_t* nav, uint32_t gap_ticks, auvlos_link_command_t* out);
} fil_mission_ops_t;

/** Serve the link for ever (the board must be initialised). */
void fil_serve(const fil_mission_ops_t* ops);

#ifdef __cplusplus
}
#endif

#endif /* AUVLOS_FW_FIL_LINK_SERVER_H */
