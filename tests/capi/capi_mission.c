/* C99 test of the auvlos C API: a kinematic vehicle flies a three-leg mission (it turns and
 * pitches exactly as commanded, at the commanded speed), then the statuses of bad input, the
 * divergence monitor's windows, a line vector field, and the size checks of auvlos_init.
 * Expected values come from the geometry of the mission and from the API's contract, not
 * from the library's own output. Exit status 0 when every check passes. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "auvlos/auvlos.h"

static int g_passed = 0;
static int g_failed = 0;

static void check(int ok, const char* what, int line) {
  if (ok) {
    ++g_passed;
  } else {
    ++g_failed;
    fprintf(stderr, "capi_mission.c:%d: check failed: %s\n", line, what);
  }
}
#define CHECK(cond) check((cond) ? 1 : 0, #cond, __LINE__)

static const auvlos_real_t kDt = (auvlos_real_t)0.1; /* control period [s] */

/* Mission: north at 5 m depth, east while descending to 10 m, west at 1.0 m/s. */
static auvlos_status_t setUpMission(auvlos_state_t* s) {
  auvlos_status_t st = auvlos_clear_waypoints(s);
  if (st == AUVLOS_OK) st = auvlos_add_waypoint(s, 0, 0, 5, 0);
  if (st == AUVLOS_OK) st = auvlos_add_waypoint(s, 60, 0, 5, 0);
  if (st == AUVLOS_OK) st = auvlos_add_waypoint(s, 60, 60, 10, 0);
  if (st == AUVLOS_OK) st = auvlos_add_waypoint(s, 0, 60, 10, (auvlos_real_t)1.0);
  if (st == AUVLOS_OK) st = auvlos_start(s);
  return st;
}

static auvlos_nav_t navAt(double north, double east, double down, double heading) {
  auvlos_nav_t n;
  memset(&n, 0, sizeof n);
  n.north_m = (auvlos_real_t)north;
  n.east_m = (auvlos_real_t)east;
  n.down_m = (auvlos_real_t)down;
  n.heading_rad = (auvlos_real_t)heading;
  n.surge_mps = (auvlos_real_t)1.3;
  return n;
}

static void flyMission(void) {
  auvlos_state_t s;
  auvlos_params_t p;
  auvlos_output_t out;
  auvlos_nav_t nav;
  double x = -5.0, y = 8.0, z = 7.0, psi = 0.0, theta = 0.0;
  unsigned last_segment = 0, switches = 0, k;
  int skipped = 0, ve_increased = 0, finished_at = -1, within_limits = 1;
  double prev_ve = -1.0;

  CHECK(auvlos_init(&s) == AUVLOS_OK);
  auvlos_default_params(&p);
  CHECK(auvlos_set_params(&s, &p) == AUVLOS_OK);
  CHECK(setUpMission(&s) == AUVLOS_OK);

  for (k = 0; k < 4000 && finished_at < 0; ++k) {
    double u;
    auvlos_status_t st;
    nav = navAt(x, y, z, psi);
    nav.pitch_rad = (auvlos_real_t)theta;
    st = auvlos_step(&s, &nav, kDt, &out); /* before reading out: operand order is unspecified */
    CHECK(st == out.status);
    CHECK(out.status == AUVLOS_OK || out.status == AUVLOS_FINISHED);
    if (out.segment != last_segment) {
      skipped |= out.segment != last_segment + 1;
      last_segment = out.segment;
    }
    switches += out.switched;
    /* V_e is non-increasing on a leg for the kinematic vehicle (docs/architecture.md, "Lyapunov and divergence monitors"). */
    if (!out.switched && prev_ve >= 0.0 && (double)out.lyapunov_m2 > prev_ve * (1.0 + 1e-9) + 1e-9) {
      ve_increased = 1;
    }
    prev_ve = (double)out.lyapunov_m2;
    within_limits &= fabs((double)out.rudder_rad) <= (double)p.rudder_limit_rad &&
                     fabs((double)out.stern_plane_rad) <= (double)p.stern_plane_limit_rad &&
                     fabs((double)out.propeller_rpm) <= (double)p.rpm_limit &&
                     fabs((double)out.los_pitch_cmd_rad) <= (double)p.max_pitch_rad + 1e-12;
    if (out.status == AUVLOS_FINISHED) {
      finished_at = (int)k;
      break;
    }
    /* Kinematic vehicle: heading and pitch as commanded, speed as commanded. */
    psi = (double)out.heading_cmd_rad;
    theta = (double)out.los_pitch_cmd_rad;
    u = (double)out.speed_cmd_mps;
    x += u * cos(psi) * cos(theta) * (double)kDt;
    y += u * sin(psi) * cos(theta) * (double)kDt;
    z -= u * sin(theta) * (double)kDt;
  }
  CHECK(finished_at > 0);
  CHECK(!skipped);
  CHECK(last_segment == 2);
  CHECK(switches == 3); /* w1, w2, and the last waypoint */
  CHECK(!ve_increased);
  CHECK(within_limits);
  CHECK(out.finished == 1);
  CHECK(out.diverged == 0);
  /* Finished at the end plane of the last leg (north = 0), on the leg (east 60, 10 m deep). */
  CHECK(fabs(x) < 0.5);
  CHECK(fabs(y - 60.0) < 0.5);
  CHECK(fabs(z - 10.0) < 0.5);
  /* The last leg's own speed, 1.0 m/s, is commanded there. */
  CHECK(fabs((double)out.speed_cmd_mps - 1.0) < 1e-6);
  /* About 5 + 60 + 60.2 m at 1.3 m/s, then 60 m at 1.0 m/s: 96 s + 60 s = 1560 ticks;
   * within 15 % (turns cut corners, the start is off the path). */
  CHECK(finished_at > 1330 && finished_at < 1800);
}

static void badInput(void) {
  auvlos_state_t s, twin, blank;
  auvlos_params_t p;
  auvlos_output_t good, bad, a, b;
  auvlos_nav_t nav = navAt(12, 3, 6, 0.1);
  int i;

  /* Before init: a zeroed state is not initialised; NULL is an invalid parameter. */
  memset(&blank, 0, sizeof blank);
  CHECK(auvlos_step(&blank, &nav, kDt, &a) == AUVLOS_NOT_INITIALIZED);
  CHECK(a.status == AUVLOS_NOT_INITIALIZED);
  CHECK(auvlos_start(&blank) == AUVLOS_NOT_INITIALIZED);
  CHECK(auvlos_init(NULL) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_step(NULL, &nav, kDt, &a) == AUVLOS_INVALID_PARAMETER);

  CHECK(auvlos_init(&s) == AUVLOS_OK);
  CHECK(auvlos_init(&twin) == AUVLOS_OK);
  /* No path yet. */
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_NOT_INITIALIZED);
  CHECK(auvlos_start(&s) == AUVLOS_PATH_TOO_SHORT);
  /* Waypoint set-up errors. */
  CHECK(auvlos_add_waypoint(&s, 0, 0, 5, 0) == AUVLOS_OK);
  CHECK(auvlos_add_waypoint(&s, 0, 0, 5, 0) == AUVLOS_DEGENERATE_SEGMENT);
  CHECK(auvlos_add_waypoint(&s, (auvlos_real_t)NAN, 0, 5, 0) == AUVLOS_NON_FINITE_INPUT);
  CHECK(auvlos_add_waypoint(&s, 10, 0, 5, -1) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_start(&s) == AUVLOS_PATH_TOO_SHORT); /* the rejected ones were not added */
  for (i = 1; i < AUVLOS_MAX_WAYPOINTS; ++i) {
    CHECK(auvlos_add_waypoint(&s, (auvlos_real_t)(10 * i), 0, 5, 0) == AUVLOS_OK);
  }
  CHECK(auvlos_add_waypoint(&s, 1000, 0, 5, 0) == AUVLOS_CAPACITY_EXCEEDED);

  CHECK(setUpMission(&s) == AUVLOS_OK);
  CHECK(setUpMission(&twin) == AUVLOS_OK);

  /* NaN navigation: the previous output is held, with the status. */
  CHECK(auvlos_step(&s, &nav, kDt, &good) == AUVLOS_OK);
  nav.east_m = (auvlos_real_t)NAN;
  CHECK(auvlos_step(&s, &nav, kDt, &bad) == AUVLOS_NON_FINITE_INPUT);
  CHECK(bad.status == AUVLOS_NON_FINITE_INPUT);
  CHECK(bad.rudder_rad == good.rudder_rad && bad.stern_plane_rad == good.stern_plane_rad);
  CHECK(bad.propeller_rpm == good.propeller_rpm && bad.heading_cmd_rad == good.heading_cmd_rad);
  CHECK(bad.cross_track_m == good.cross_track_m && bad.segment == good.segment);
  nav = navAt(12, 3, 6, 0.1);
  CHECK(auvlos_step(&s, &nav, 0, &bad) == AUVLOS_INVALID_PARAMETER); /* dt <= 0 */
  CHECK(bad.rudder_rad == good.rudder_rad);
  CHECK(auvlos_step(&s, NULL, kDt, &bad) == AUVLOS_INVALID_PARAMETER);
  CHECK(bad.heading_cmd_rad == good.heading_cmd_rad);

  /* Invalid parameters are rejected and the previous ones stay in force: after the same
   * inputs the state that saw them gives exactly the twin's output. The same inputs include
   * the held NaN sample: its time is carried over to the next tick. */
  CHECK(auvlos_step(&twin, &nav, kDt, &a) == AUVLOS_OK);
  nav.east_m = (auvlos_real_t)NAN;
  CHECK(auvlos_step(&twin, &nav, kDt, &a) == AUVLOS_NON_FINITE_INPUT);
  auvlos_default_params(&p);
  p.lookahead_h_m = -1;
  CHECK(auvlos_set_params(&s, &p) == AUVLOS_INVALID_PARAMETER);
  auvlos_default_params(&p);
  p.horizontal_law = (auvlos_los_law_t)7;
  CHECK(auvlos_set_params(&s, &p) == AUVLOS_INVALID_PARAMETER);
  auvlos_default_params(&p);
  p.rudder_limit_rad = (auvlos_real_t)NAN;
  CHECK(auvlos_set_params(&s, &p) != AUVLOS_OK);
  auvlos_default_params(&p);
  p.smc_tanh_boundary_layer = 2;
  CHECK(auvlos_set_params(&s, &p) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_set_params(&s, NULL) == AUVLOS_INVALID_PARAMETER);
  nav = navAt(12.1, 3.1, 6, -0.2);
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_OK);
  CHECK(auvlos_step(&twin, &nav, kDt, &b) == AUVLOS_OK);
  CHECK(a.rudder_rad == b.rudder_rad && a.stern_plane_rad == b.stern_plane_rad);
  CHECK(a.heading_cmd_rad == b.heading_cmd_rad && a.propeller_rpm == b.propeller_rpm);

  /* A parameter change changes the output: a longer look-ahead steers less hard.
   * 4 m to port of leg 0: heading +atan(4 / D) towards it. */
  CHECK(auvlos_init(&s) == AUVLOS_OK); /* fresh states: the first fix is taken as it is */
  CHECK(auvlos_init(&twin) == AUVLOS_OK);
  CHECK(setUpMission(&s) == AUVLOS_OK);
  CHECK(setUpMission(&twin) == AUVLOS_OK);
  auvlos_default_params(&p);
  p.lookahead_h_m = 20;
  CHECK(auvlos_set_params(&s, &p) == AUVLOS_OK);
  nav = navAt(30, -4, 5, 0);
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_OK);
  CHECK(auvlos_step(&twin, &nav, kDt, &b) == AUVLOS_OK);
  CHECK(fabs((double)a.heading_cmd_rad - atan(4.0 / 20.0)) < 1e-5);
  CHECK(fabs((double)b.heading_cmd_rad - atan(4.0 / 10.0)) < 1e-5);
  CHECK(fabs((double)a.cross_track_m + 4.0) < 1e-5);

  CHECK(strcmp(auvlos_status_string(AUVLOS_FINISHED), "finished") == 0);
  CHECK(strcmp(auvlos_status_string(AUVLOS_NON_FINITE_INPUT), "non_finite_input") == 0);
  CHECK(strcmp(auvlos_status_string((auvlos_status_t)99), "unknown") == 0);
}

/* The divergence monitor's approach window through the C API: a vehicle that makes no
 * progress 100 m off the first leg (stopped: surge 0, so its unchanging fixes are not stale
 * to the navigation check) is flagged once the progress measure
 * x_e - |e| has not gained min_progress_mps x approach_time_s over approach_time_s: after 20 s
 * (200 ticks) with approach_time_s = 20 s, not within 100 s with the default 150 s. */
static unsigned ticksUntilDiverged(const auvlos_params_t* p, unsigned max_ticks) {
  auvlos_state_t s;
  auvlos_output_t out;
  auvlos_nav_t nav = navAt(30, -100, 5, 0);
  unsigned k;
  nav.surge_mps = 0;
  CHECK(auvlos_init(&s) == AUVLOS_OK);
  CHECK(auvlos_set_params(&s, p) == AUVLOS_OK);
  CHECK(setUpMission(&s) == AUVLOS_OK);
  for (k = 1; k <= max_ticks; ++k) {
    CHECK(auvlos_step(&s, &nav, kDt, &out) == AUVLOS_OK);
    if (out.diverged) {
      return k;
    }
  }
  return 0;
}

static void monitorWindows(void) {
  auvlos_params_t p;
  auvlos_state_t s;
  unsigned k;
  auvlos_default_params(&p);
  CHECK(p.approach_time_s > (auvlos_real_t)100 && p.transient_time_s > (auvlos_real_t)0);
  CHECK(ticksUntilDiverged(&p, 1000) == 0);
  p.approach_time_s = 20;
  k = ticksUntilDiverged(&p, 1000);
  CHECK(k >= 195 && k <= 205);
  CHECK(auvlos_init(&s) == AUVLOS_OK);
  auvlos_default_params(&p);
  p.approach_time_s = -1;
  CHECK(auvlos_set_params(&s, &p) == AUVLOS_INVALID_PARAMETER);
  auvlos_default_params(&p);
  p.transient_time_s = (auvlos_real_t)NAN;
  CHECK(auvlos_set_params(&s, &p) != AUVLOS_OK);
}

/* A line field through the C API: the kinematic vehicle starts 20 m west of a line running
 * north through (0, 20) at 8 m depth and flies its vector field (Nelson et al. 2007): course
 * chi_q - chi_inf (2/pi) atan(k e), 30 deg off the line at the start (chi_inf = 60 deg,
 * k e = 0.05 x 20 = 1), less as it closes. The mission finishes once length_m = 200 m has been
 * flown (the distance between the positions fed, along_track_m): at 0.13 m per 0.1 s tick, on
 * tick 1539. By then it is on the line, at its depth, and north of the start by the 200 m less
 * what the approach cost: a step at angle phi off north gains cos(phi) of its length, losing
 * (1 - cos phi) = tan(phi/2) sin(phi) per metre closed, at most tan(15 deg) x 20 m = 5.4 m for
 * the 20 m across, and at most the 3 m of the descent from 5 m to 8 m. Bad input leaves the
 * field being followed as it was (compared with a twin that never saw it). */
static void flyLine(void) {
  auvlos_state_t s, twin;
  auvlos_output_t out, a, b;
  auvlos_nav_t nav;
  double x = 0.0, y = 0.0, z = 5.0, psi = 0.0, theta = 0.0;
  int finished_at = -1, held_heading = 1;
  unsigned k;
  auvlos_status_t st;

  CHECK(auvlos_start_line(NULL, 0, 20, 8, 0, 200) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_init(&s) == AUVLOS_OK);
  CHECK(auvlos_init(&twin) == AUVLOS_OK);
  CHECK(auvlos_start_line(&s, 0, 20, 8, 0, 200) == AUVLOS_OK);
  CHECK(auvlos_start_line(&twin, 0, 20, 8, 0, 200) == AUVLOS_OK);
  /* Refused: the field of s stays the line above. */
  CHECK(auvlos_start_line(&s, (auvlos_real_t)NAN, 20, 8, 0, 200) == AUVLOS_NON_FINITE_INPUT);
  CHECK(auvlos_start_line(&s, 0, 20, 8, (auvlos_real_t)INFINITY, 200) == AUVLOS_NON_FINITE_INPUT);
  CHECK(auvlos_start_line(&s, 0, 20, 8, 0, 0) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_start_line(&s, 0, 20, 8, 0, -5) == AUVLOS_INVALID_PARAMETER);
  nav = navAt(x, y, z, psi);
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_OK);
  CHECK(auvlos_step(&twin, &nav, kDt, &b) == AUVLOS_OK);
  CHECK(a.heading_cmd_rad == b.heading_cmd_rad && a.rudder_rad == b.rudder_rad && a.depth_cmd_m == b.depth_cmd_m);
  /* 20 m to port of a north-going line: the field steers east, towards it (heading in (0, pi/2]). */
  CHECK(a.heading_cmd_rad > 0 && (double)a.heading_cmd_rad <= 1.5707963267948966 + 1e-6);
  CHECK(fabs((double)a.cross_track_m + 20.0) < 1e-4);

  for (k = 0; k < 4000 && finished_at < 0; ++k) {
    nav = navAt(x, y, z, psi);
    nav.pitch_rad = (auvlos_real_t)theta;
    st = auvlos_step(&s, &nav, kDt, &out);
    CHECK(st == out.status);
    CHECK(out.status == AUVLOS_OK || out.status == AUVLOS_FINISHED);
    held_heading &= isfinite((double)out.heading_cmd_rad);
    if (out.status == AUVLOS_FINISHED) {
      finished_at = (int)k;
      printf("line: finished on tick %d at (%.3f, %.3f, %.3f), %.4f m flown\n", finished_at, x, y, z,
             (double)out.along_track_m);
      break;
    }
    psi = (double)out.heading_cmd_rad;
    theta = (double)out.los_pitch_cmd_rad;
    x += (double)out.speed_cmd_mps * cos(psi) * cos(theta) * (double)kDt;
    y += (double)out.speed_cmd_mps * sin(psi) * cos(theta) * (double)kDt;
    z -= (double)out.speed_cmd_mps * sin(theta) * (double)kDt;
  }
  CHECK(held_heading);
  CHECK(out.finished == 1);
  CHECK(finished_at >= 1537 && finished_at <= 1539); /* 200 m / 0.13 m per tick = 1538.5 */
  CHECK((double)out.along_track_m >= 200.0 && (double)out.along_track_m < 200.0 + 0.13 + 1e-6);
  CHECK(fabs(y - 20.0) < 0.5); /* on the line */
  CHECK(fabs(z - 8.0) < 0.5);  /* at its depth */
  CHECK(x <= 200.0 && x > 200.0 - 5.4 - 3.0);
}

/* auvlos_init refuses a state or scalar of another size than the library's (a caller built
 * against another auvlos.h or the other AUVLOS_C_USE_FLOAT), touching nothing: a zeroed state
 * stays not initialised, an initialised one keeps its path and controllers. */
static void initSizeChecks(void) {
  auvlos_state_t s, twin;
  auvlos_output_t a, b;
  auvlos_nav_t nav = navAt(12, 3, 6, 0.1);
  const size_t other_real = sizeof(auvlos_real_t) == sizeof(double) ? sizeof(float) : sizeof(double);
  memset(&s, 0, sizeof s);
  CHECK(auvlos_init_checked(&s, sizeof s - 1, sizeof(auvlos_real_t)) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_init_checked(&s, sizeof s + 8, sizeof(auvlos_real_t)) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_init_checked(&s, sizeof s, other_real) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_init_checked(NULL, sizeof s, sizeof(auvlos_real_t)) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_NOT_INITIALIZED);
  CHECK(auvlos_start(&s) == AUVLOS_NOT_INITIALIZED);
  CHECK(auvlos_start_line(&s, 0, 0, 5, 0, 100) == AUVLOS_NOT_INITIALIZED);

  CHECK(auvlos_init(&s) == AUVLOS_OK);
  CHECK(auvlos_init(&twin) == AUVLOS_OK);
  CHECK(setUpMission(&s) == AUVLOS_OK);
  CHECK(setUpMission(&twin) == AUVLOS_OK);
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_OK);
  CHECK(auvlos_step(&twin, &nav, kDt, &b) == AUVLOS_OK);
  CHECK(auvlos_init_checked(&s, sizeof s - 1, sizeof(auvlos_real_t)) == AUVLOS_INVALID_PARAMETER);
  CHECK(auvlos_init_checked(&s, sizeof s, other_real) == AUVLOS_INVALID_PARAMETER);
  nav = navAt(12.2, 3.1, 6, 0.05);
  CHECK(auvlos_step(&s, &nav, kDt, &a) == AUVLOS_OK);
  CHECK(auvlos_step(&twin, &nav, kDt, &b) == AUVLOS_OK);
  CHECK(memcmp(&a, &b, sizeof a) == 0);
}

int main(void) {
  flyMission();
  badInput();
  monitorWindows();
  flyLine();
  initSizeChecks();
  printf("capi_mission: %d passed, %d failed\n", g_passed, g_failed);
  return g_failed == 0 ? 0 : 1;
}
