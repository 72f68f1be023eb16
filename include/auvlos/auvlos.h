/*
 * auvlos C API: the whole guidance-and-control tick of auvlos (3-D LOS guidance with
 * waypoint switching, heading and pitch/depth control, speed control) for firmware written
 * in C99. It wraps the C++ core's `auvlos::Mission` (include/auvlos/mission/mission.hpp:
 * navigation check, LOS guidance or a line/orbit vector field, autopilot) in the static
 * library auvlos::c; see docs/c-api.md.
 *
 *  - Caller-provided storage: one auvlos_state_t (a fixed-size, suitably aligned block, on
 *    the stack or static); nothing is allocated, nothing is global, no exceptions.
 *  - Set-up: auvlos_init, auvlos_default_params + auvlos_set_params, auvlos_add_waypoint ...,
 *    auvlos_start. Every call returns a status; a rejected call changes nothing.
 *  - Each control period: auvlos_step (navigation in, commands and diagnostics out). On bad
 *    input the output holds the last valid command and carries the status.
 *
 * Scalar: auvlos_real_t is float when AUVLOS_C_USE_FLOAT is defined (the Cortex-M4F build,
 * whose FPU is single precision), double otherwise. The library and every translation unit
 * using it must agree; linking auvlos::c in CMake sets the definition for you, and
 * auvlos_init rejects a state declared with the other choice (AUVLOS_INVALID_PARAMETER).
 *
 * Units SI, angles in radians, NED frame (x north, y east, z down = depth). Heading 0 north,
 * > 0 clockwise; pitch > 0 nose up; rudder > 0 turns to starboard; stern plane > 0 pitches
 * the nose down. Cross-track error > 0 to starboard of the path, vertical > 0 below it.
 */
#ifndef AUVLOS_AUVLOS_H
#define AUVLOS_AUVLOS_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#ifdef AUVLOS_C_USE_FLOAT
typedef float auvlos_real_t;
#else
typedef double auvlos_real_t;
#endif

/** Version of this interface (changes when a struct or a function changes). */
#define AUVLOS_C_API_VERSION 2
/** Waypoint capacity of a state. */
#define AUVLOS_MAX_WAYPOINTS 16
/** Bytes of an auvlos_state_t (the library checks at compile time that its object fits). */
#ifdef AUVLOS_C_USE_FLOAT
#define AUVLOS_STATE_SIZE 3072
#else
#define AUVLOS_STATE_SIZE 6144
#endif

/** Storage of one path follower. Opaque: only the library reads or writes it. The union
 *  gives it the alignment of double, long long and pointers. */
typedef union auvlos_state {
  unsigned char bytes[AUVLOS_STATE_SIZE];
  double align_double;
  long long align_long_long;
  void* align_pointer;
} auvlos_state_t;

/** Outcome of a call; the values are those of the C++ `auvlos::Status`, one to one. */
typedef enum auvlos_status {
  AUVLOS_OK = 0,                  /**< valid result */
  AUVLOS_NON_FINITE_INPUT = 1,    /**< an input was NaN or infinite; output held */
  AUVLOS_INVALID_PARAMETER = 2,   /**< out of its documented range (or NULL); nothing changed */
  AUVLOS_DEGENERATE_SEGMENT = 3,  /**< two consecutive waypoints (almost) coincide */
  AUVLOS_CAPACITY_EXCEEDED = 4,   /**< more than AUVLOS_MAX_WAYPOINTS waypoints */
  AUVLOS_PATH_TOO_SHORT = 5,      /**< following needs at least two waypoints */
  AUVLOS_FINISHED = 6,            /**< the last waypoint was reached; the final leg is held */
  AUVLOS_LOCAL_MINIMUM = 7,       /**< (planner only; not returned by this API) */
  AUVLOS_NO_PROGRESS = 8,         /**< (planner only; not returned by this API) */
  AUVLOS_NOT_CONVERGED = 9,       /**< the LQR design's Riccati iteration did not converge */
  AUVLOS_NOT_INITIALIZED = 10,    /**< auvlos_init / auvlos_start has not succeeded yet */
  AUVLOS_INDEX_OUT_OF_RANGE = 11, /**< an index beyond the current size */
  AUVLOS_FEATURE_NOT_BUILT = 12   /**< (reduced C++ feature sets only; not returned by this API) */
} auvlos_status_t;

/** LOS steering law of one axis. */
typedef enum auvlos_los_law {
  AUVLOS_LOS_PLAIN = 0,     /**< proportional LOS (seed eq. 10a/10b) */
  AUVLOS_LOS_INTEGRAL = 1,  /**< integral LOS (ILOS) */
  AUVLOS_LOS_ADAPTIVE = 2   /**< adaptive LOS (ALOS), crab-angle estimate */
} auvlos_los_law_t;

/** Vertical look-ahead of the pitch command. */
typedef enum auvlos_vertical_mode {
  AUVLOS_VERTICAL_COUPLED = 0,   /**< sqrt(y_e^2 + D_v^2) (seed eq. 10b) */
  AUVLOS_VERTICAL_DECOUPLED = 1  /**< D_v */
} auvlos_vertical_mode_t;

/** When a leg ends (crossing its end plane always switches). */
typedef enum auvlos_switch_rule {
  AUVLOS_SWITCH_ALONG_TRACK_FRACTION = 0,  /**< p* >= 1 (seed) */
  AUVLOS_SWITCH_ALONG_TRACK_DISTANCE = 1,  /**< L_k - x_e <= switch_radius_m */
  AUVLOS_SWITCH_ACCEPTANCE_SPHERE = 2,     /**< |p - w_{k+1}| <= switch_radius_m */
  AUVLOS_SWITCH_WHEEL_OVER = 3             /**< L_k - x_e <= turn_radius_m tan(turn / 2), at most L_k / 2 */
} auvlos_switch_rule_t;

/** Heading law. */
typedef enum auvlos_heading_law {
  AUVLOS_HEADING_SMC = 0,  /**< integral sliding mode on the Nomoto model */
  AUVLOS_HEADING_LQR = 1   /**< LQR on the discretised Nomoto model */
} auvlos_heading_law_t;

/** What the vertical loop tracks. */
typedef enum auvlos_vertical_control {
  AUVLOS_VERTICAL_CONTROL_PITCH = 0,  /**< the LOS pitch command */
  AUVLOS_VERTICAL_CONTROL_DEPTH = 1   /**< depth hold on the leg's depth at the vehicle */
} auvlos_vertical_control_t;

/** Parameters. auvlos_default_params fills the C++ defaults; fields of the C++ parameter
 *  structs not listed here (reference-model damping and acceleration limits, the pitch
 *  reference model, the LQR iteration budget and tolerance) keep their C++ defaults. */
typedef struct auvlos_params {
  /* guidance */
  auvlos_real_t lookahead_h_m;           /**< horizontal look-ahead Delta_h, > 0 [m] */
  auvlos_real_t lookahead_v_m;           /**< vertical look-ahead Delta_v, > 0 [m] */
  auvlos_los_law_t horizontal_law;       /**< heading LOS law */
  auvlos_los_law_t vertical_law;         /**< pitch LOS law */
  auvlos_real_t integral_gain_h_mps;     /**< ILOS kappa_h, >= 0 [m/s] */
  auvlos_real_t integral_gain_v_mps;     /**< ILOS kappa_v, >= 0 [m/s] */
  auvlos_real_t adaptive_gain_h;         /**< ALOS gamma_h, >= 0 [1/(m s)] */
  auvlos_real_t adaptive_gain_v;         /**< ALOS gamma_v, >= 0 [1/(m s)] */
  auvlos_real_t crab_bound_h_rad;        /**< ALOS bound on beta_hat, in (0, pi/2) [rad] */
  auvlos_real_t crab_bound_v_rad;        /**< ALOS bound on alpha_hat, in (0, pi/2) [rad] */
  auvlos_vertical_mode_t vertical_mode;  /**< coupled or decoupled vertical look-ahead */
  auvlos_real_t max_pitch_rad;           /**< |pitch command| limit, in (0, pi/2) [rad] */
  auvlos_switch_rule_t switch_rule;      /**< waypoint switching rule */
  auvlos_real_t switch_radius_m;         /**< R of the radius rules, < every leg [m] */
  auvlos_real_t turn_radius_m;           /**< turn radius of the wheel-over rule, > 0 [m] */
  auvlos_real_t default_speed_mps;       /**< speed of legs without their own, > 0 [m/s] */
  auvlos_real_t max_track_error_m;       /**< divergence monitor: track error limit, also the capture bound, > 0 [m] */
  auvlos_real_t track_error_time_s;      /**< ... window over which an error above it must decrease, >= 0 [s] */
  auvlos_real_t min_progress_mps;        /**< progress monitor: least mean gain of x_e - |e|, >= 0 [m/s] */
  auvlos_real_t progress_time_s;         /**< ... its window once the leg is captured, >= 0 [s] */
  auvlos_real_t approach_time_s;         /**< ... its window before capture and after a switch, >= 0 [s] */
  auvlos_real_t transient_time_s;        /**< length of the post-switch transient phase, >= 0 [s] */
  /* control: selection */
  auvlos_heading_law_t heading_law;            /**< SMC or LQR heading */
  auvlos_vertical_control_t vertical_control;  /**< LOS pitch or depth hold */
  int32_t smc_tanh_boundary_layer;             /**< 0: sat boundary layer, 1: tanh (both SMCs) */
  /* heading (Nomoto model T r' + r = K delta_r) */
  auvlos_real_t heading_nomoto_gain_1ps;         /**< K, > 0 [1/s] (SMC and LQR) */
  auvlos_real_t heading_nomoto_time_constant_s;  /**< T, > 0 [s] (SMC and LQR) */
  auvlos_real_t heading_lambda_radps;            /**< SMC lambda, > 0 [1/s] */
  auvlos_real_t heading_damping_gain;            /**< SMC K_d, >= 0 */
  auvlos_real_t heading_switching_gain_radps;    /**< SMC K_sigma, >= 0 [rad/s] */
  auvlos_real_t heading_boundary_layer_radps;    /**< SMC phi, > 0 [rad/s] */
  auvlos_real_t heading_ref_frequency_radps;     /**< heading reference model omega, > 0 [rad/s] */
  auvlos_real_t heading_ref_rate_limit_radps;    /**< heading reference rate limit, > 0 [rad/s] */
  auvlos_real_t rudder_limit_rad;                /**< |rudder| limit, > 0 [rad] (SMC and LQR) */
  auvlos_real_t lqr_sample_time_s;               /**< LQR design sample time, > 0 [s] */
  auvlos_real_t lqr_q_heading;                   /**< LQR weight on e_psi^2, > 0 [1/rad^2] */
  auvlos_real_t lqr_q_rate;                      /**< LQR weight on rate error^2, >= 0 */
  auvlos_real_t lqr_q_integral;                  /**< LQR weight on (int e)^2, >= 0 */
  auvlos_real_t lqr_r_rudder;                    /**< LQR weight on delta^2, > 0 [1/rad^2] */
  /* pitch */
  auvlos_real_t pitch_gain_1ps;                  /**< K_theta, > 0 [1/s] */
  auvlos_real_t pitch_time_constant_s;           /**< T_theta, > 0 [s] */
  auvlos_real_t pitch_restoring_1ps2;            /**< omega_theta^2, >= 0 [1/s^2] */
  auvlos_real_t pitch_lambda_radps;              /**< SMC lambda, > 0 [1/s] */
  auvlos_real_t pitch_damping_gain;              /**< SMC K_d, >= 0 */
  auvlos_real_t pitch_switching_gain_radps;      /**< SMC K_sigma, >= 0 [rad/s] */
  auvlos_real_t pitch_boundary_layer_radps;      /**< SMC phi, > 0 [rad/s] */
  auvlos_real_t stern_plane_limit_rad;           /**< |stern plane| limit, > 0 [rad] */
  /* depth hold (vertical_control = AUVLOS_VERTICAL_CONTROL_DEPTH) */
  auvlos_real_t depth_look_ahead_m;              /**< depth error giving 45 deg, > 0 [m] */
  auvlos_real_t depth_max_pitch_rad;             /**< pitch command limit, in (0, pi/2) [rad] */
  auvlos_real_t depth_integral_gain_1ps;         /**< integral gain, >= 0 [1/s] */
  /* speed (propeller) */
  auvlos_real_t speed_ff_slope_rpm_per_mps;      /**< steady-state map slope, > 0 [rpm/(m/s)] */
  auvlos_real_t speed_ff_offset_rpm;             /**< steady-state map offset [rpm] */
  auvlos_real_t speed_kp_rpm_per_mps;            /**< proportional gain, >= 0 [rpm/(m/s)] */
  auvlos_real_t speed_ki_rpm_per_m;              /**< integral gain, >= 0 [rpm/m] */
  auvlos_real_t rpm_limit;                       /**< |propeller| limit, > 0 [rpm] */
  /* navigation-health check (auvlos::NavMonitor) */
  auvlos_real_t nav_max_speed_mps;               /**< fastest credible ground speed, > 0 [m/s] */
  auvlos_real_t nav_jump_margin_m;               /**< noise allowed on top of max speed * age, >= 0 [m] */
  auvlos_real_t nav_still_tolerance_m;           /**< a fix this close to the last is not new, >= 0 [m] */
  auvlos_real_t nav_min_moving_speed_mps;        /**< below this surge a still fix is not stale, >= 0 [m/s] */
  auvlos_real_t nav_stale_time_s;                /**< a fix older than this is stale, > 0 [s] */
  uint32_t nav_confirm_samples;                  /**< consistent fixes that accept a jump, [1, 65535] */
  /* vector-field missions (auvlos_start_line, auvlos_start_orbit) */
  auvlos_real_t line_approach_angle_rad;         /**< chi_inf, in (0, pi/2] [rad] */
  auvlos_real_t line_gain_per_m;                 /**< k of the line field, > 0 [1/m] */
  auvlos_real_t orbit_gain;                      /**< k of the orbit field, > 0 [-] */
  auvlos_real_t field_lookahead_v_m;             /**< depth LOS look-ahead of both fields, > 0 [m] */
  auvlos_real_t field_max_pitch_rad;             /**< depth LOS pitch limit of both fields, in (0, pi/2) [rad] */
} auvlos_params_t;

/** Navigation state of one tick. */
typedef struct auvlos_nav {
  auvlos_real_t north_m, east_m, down_m;  /**< position in NED [m] */
  auvlos_real_t roll_rad;                 /**< phi [rad] */
  auvlos_real_t pitch_rad;                /**< theta, > 0 nose up [rad] */
  auvlos_real_t heading_rad;              /**< psi, 0 north, > 0 clockwise [rad] */
  auvlos_real_t surge_mps;                /**< u, body-x speed [m/s] */
  auvlos_real_t pitch_rate_radps;         /**< q [rad/s] */
  auvlos_real_t yaw_rate_radps;           /**< r [rad/s] */
  auvlos_real_t sway_mps;                 /**< v, body-y speed over ground, > 0 starboard [m/s] (fields' crab angle) */
} auvlos_nav_t;

/** Health of a navigation sample (auvlos::NavHealth). */
typedef enum auvlos_nav_health {
  AUVLOS_NAV_OK = 0,            /**< a new, plausible fix */
  AUVLOS_NAV_NON_FINITE = 1,    /**< a NaN/inf field: the tick held its command */
  AUVLOS_NAV_STALE = 2,         /**< no new fix for longer than nav_stale_time_s: dead-reckoned */
  AUVLOS_NAV_JUMP = 3,          /**< the fix jumped farther than the vehicle can travel: dead-reckoned */
  AUVLOS_NAV_JUMP_ACCEPTED = 4  /**< a jumped track was confirmed and is used from now on */
} auvlos_nav_health_t;

/** What the tick did with the sample (auvlos::NavAction). */
typedef enum auvlos_nav_action {
  AUVLOS_NAV_USE = 0,          /**< the sample as it is */
  AUVLOS_NAV_DEAD_RECKON = 1,  /**< the sample with a dead-reckoned position */
  AUVLOS_NAV_HOLD = 2          /**< not used: the last valid command is held */
} auvlos_nav_action_t;

/** Commands and diagnostics of one tick. Every value is finite. */
typedef struct auvlos_output {
  auvlos_real_t heading_cmd_rad;       /**< psi_d from LOS [rad], in [-pi, pi) */
  auvlos_real_t los_pitch_cmd_rad;     /**< theta_d from LOS [rad] */
  auvlos_real_t pitch_cmd_rad;         /**< theta_d the pitch SMC tracked (LOS or depth hold) [rad] */
  auvlos_real_t depth_cmd_m;           /**< depth reference of depth hold [m] */
  auvlos_real_t speed_cmd_mps;         /**< u_d of the active leg [m/s] */
  auvlos_real_t rudder_rad;            /**< saturated rudder command [rad] */
  auvlos_real_t stern_plane_rad;       /**< saturated stern-plane command [rad] */
  auvlos_real_t propeller_rpm;         /**< saturated propeller command [rpm] */
  auvlos_real_t along_track_m;         /**< x_e from the leg's start [m] */
  auvlos_real_t cross_track_m;         /**< y_e, > 0 starboard of the leg [m] */
  auvlos_real_t vertical_track_m;      /**< z_e, > 0 below the leg [m] */
  auvlos_real_t lyapunov_m2;           /**< V_e = (y_e^2 + z_e^2) / 2 [m^2] */
  auvlos_real_t lyapunov_rate_m2ps;    /**< its rate on the same leg [m^2/s] */
  uint32_t segment;                    /**< active leg k (waypoint k -> k+1) */
  uint8_t switched;                    /**< 1: a waypoint was reached this tick */
  uint8_t finished;                    /**< 1: the last waypoint was reached */
  uint8_t diverged;                    /**< 1: track error too large or no progress, too long */
  uint8_t saturated;                   /**< bit 0 rudder, bit 1 stern plane, bit 2 propeller */
  auvlos_status_t status;              /**< AUVLOS_OK, AUVLOS_FINISHED, or why it is held */
  auvlos_nav_health_t nav_health;      /**< health of this tick's navigation sample */
  auvlos_nav_action_t nav_action;      /**< what the tick did with it */
  auvlos_real_t nav_fix_age_s;         /**< time since the last accepted position fix [s] */
} auvlos_output_t;

/** Internal: use auvlos_init. Checks that the caller's state and scalar match the library. */
auvlos_status_t auvlos_init_checked(auvlos_state_t* state, size_t state_size, size_t real_size);

/** Prepare `state` with the default parameters and no path. Call once before anything else
 *  (again to start over). @return AUVLOS_OK; AUVLOS_INVALID_PARAMETER for NULL or when the
 *  caller was compiled with the other AUVLOS_C_USE_FLOAT choice than the library. */
#define auvlos_init(state) auvlos_init_checked((state), sizeof(auvlos_state_t), sizeof(auvlos_real_t))

/** Fill `params` with the defaults (those of the C++ core). NULL is ignored. */
void auvlos_default_params(auvlos_params_t* params);

/** Validate and take all parameters, all or nothing. Keeps the path and the active leg.
 *  @return AUVLOS_OK, AUVLOS_INVALID_PARAMETER (a value out of range, a bad enum, NULL),
 *  AUVLOS_NON_FINITE_INPUT, AUVLOS_NOT_CONVERGED (LQR design), AUVLOS_NOT_INITIALIZED;
 *  on error the previous parameters stay in force. */
auvlos_status_t auvlos_set_params(auvlos_state_t* state, const auvlos_params_t* params);

/** Empty the list of waypoints being built (the path being followed is not touched). */
auvlos_status_t auvlos_clear_waypoints(auvlos_state_t* state);

/** Append a waypoint to the list being built. speed_mps > 0 is the speed of the leg ending
 *  at it; 0 means the default speed. @return AUVLOS_OK, AUVLOS_CAPACITY_EXCEEDED,
 *  AUVLOS_NON_FINITE_INPUT, AUVLOS_INVALID_PARAMETER (negative speed), AUVLOS_NOT_INITIALIZED;
 *  a rejected waypoint is not added. */
auvlos_status_t auvlos_add_waypoint(auvlos_state_t* state, auvlos_real_t north_m,
                                    auvlos_real_t east_m, auvlos_real_t down_m,
                                    auvlos_real_t speed_mps);

/** Hand the waypoint list to guidance and start on its first leg (controllers restarted).
 *  @return AUVLOS_OK, AUVLOS_PATH_TOO_SHORT, AUVLOS_DEGENERATE_SEGMENT, AUVLOS_INVALID_PARAMETER
 *  (a leg not longer than the switch radius), AUVLOS_NOT_INITIALIZED; on error the previous
 *  path, if any, is still followed. */
auvlos_status_t auvlos_start(auvlos_state_t* state);

/** Follow a straight line by its vector field instead of waypoints (controllers restarted).
 *  The line passes through (north_m, east_m) at course course_rad (clockwise from north) and
 *  depth down_m; the mission finishes after length_m flown (> 0). In the output, along_track_m
 *  is the distance flown, cross_track_m the line's cross-track error (> 0 starboard).
 *  @return AUVLOS_OK, AUVLOS_NON_FINITE_INPUT, AUVLOS_INVALID_PARAMETER, AUVLOS_NOT_INITIALIZED;
 *  on error the previous path or field is still followed. */
auvlos_status_t auvlos_start_line(auvlos_state_t* state, auvlos_real_t north_m, auvlos_real_t east_m,
                                  auvlos_real_t down_m, auvlos_real_t course_rad, auvlos_real_t length_m);

/** Follow a circle of radius_m (> 0) around (north_m, east_m) at depth down_m by its vector
 *  field, clockwise seen from above when clockwise is 1 (0: counter-clockwise); finishes after
 *  length_m flown. cross_track_m is the distance outside the circle. Returns as
 *  auvlos_start_line (AUVLOS_INVALID_PARAMETER also for clockwise other than 0 or 1). */
auvlos_status_t auvlos_start_orbit(auvlos_state_t* state, auvlos_real_t north_m, auvlos_real_t east_m,
                                   auvlos_real_t down_m, auvlos_real_t radius_m, int32_t clockwise,
                                   auvlos_real_t length_m);

/** One guidance-and-control tick; call every dt_s.
 *  @param nav navigation state; @param dt_s time since the previous step, > 0 [s]
 *  @param out commands and diagnostics (written whenever out is not NULL)
 *  @return out->status: AUVLOS_OK, AUVLOS_FINISHED; or, with the previous output held,
 *  AUVLOS_NON_FINITE_INPUT, AUVLOS_INVALID_PARAMETER (dt <= 0, NULL), AUVLOS_NOT_INITIALIZED */
auvlos_status_t auvlos_step(auvlos_state_t* state, const auvlos_nav_t* nav, auvlos_real_t dt_s,
                            auvlos_output_t* out);

/** Name of a status ("ok", "non_finite_input", ...); "unknown" for other values. */
const char* auvlos_status_string(auvlos_status_t status);

#ifdef __cplusplus
}
#endif

#endif /* AUVLOS_AUVLOS_H */
