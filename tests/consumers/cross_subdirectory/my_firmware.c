/* A firmware's control step over the auvlos C API: it must compile against auvlos::c with
 * the library's scalar (auvlos_real_t) under the firmware's own toolchain. */
#include "auvlos/auvlos.h"

static auvlos_state_t g_state;

int my_firmware_start(void) {
  auvlos_params_t p;
  if (auvlos_init(&g_state) != AUVLOS_OK) return -1;
  auvlos_default_params(&p);
  if (auvlos_set_params(&g_state, &p) != AUVLOS_OK) return -2;
  if (auvlos_clear_waypoints(&g_state) != AUVLOS_OK) return -3;
  if (auvlos_add_waypoint(&g_state, 0, 0, 5, 0) != AUVLOS_OK) return -4;
  if (auvlos_add_waypoint(&g_state, 100, 0, 5, 0) != AUVLOS_OK) return -5;
  return auvlos_start(&g_state) == AUVLOS_OK ? 0 : -6;
}

int my_firmware_step(const auvlos_nav_t* nav, auvlos_output_t* out) {
  return auvlos_step(&g_state, nav, (auvlos_real_t)0.1, out) == AUVLOS_OK ? 0 : -1;
}
