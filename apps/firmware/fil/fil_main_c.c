/* auvlos firmware-in-the-loop image in C99: the C API (include/auvlos/auvlos.h, library
 * auvlos::c, every feature of the core) behind the auvlos link, served by the same link server
 * and board as the C++ image. It shows what a C port writes: the mapping of the link's
 * parameter ids onto auvlos_params_t, and the tick through auvlos_step.
 *
 * The C API does not expose every parameter of the core (auvlos.h: the reference models'
 * damping and acceleration limits, the pitch reference model, the LQR iteration budget,
 * tolerance and given gain); their ids are answered AUVLOS_LINK_PARAM_UNKNOWN and keep the
 * core's defaults. Some ids share one C field (the Nomoto model, the rudder limit and the
 * heading reference model of both heading laws; the depth LOS of both vector fields; the
 * boundary-layer shape of both SMCs): a second id that disagrees with the first is refused. */
#include <stdint.h>
#include <string.h>

#include "auvlos/auvlos.h"
#include "auvlos/link/link.h"
#include "fil/board.h"
#include "fil/link_server.h"

static auvlos_state_t g_state;    /* the mission's storage */
static auvlos_params_t g_params;  /* what the PARAM frames set, taken at START */
static uint64_t g_shared_set;     /* bit per shared C field: already set since the last reset */
static auvlos_real_t g_period_s = (auvlos_real_t)0.1;
static uint32_t g_empty_cost = 0;

static uint8_t set_real(auvlos_real_t* field, double value) {
  *field = (auvlos_real_t)value;
  return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
}

/* A field that two ids share: the second must agree with the first. */
static uint8_t set_shared(auvlos_real_t* field, double value, unsigned bit) {
  const auvlos_real_t v = (auvlos_real_t)value;
  if ((g_shared_set & (1ull << bit)) != 0u && *field != v) {
    return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
  }
  g_shared_set |= 1ull << bit;
  *field = v;
  return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
}

/* A whole number in [0, last], or -1. */
static int32_t whole(double value, int32_t last) {
  if (!(value >= 0.0) || value > (double)last || value != (double)(int32_t)value) {
    return -1;
  }
  return (int32_t)value;
}

static uint8_t set_param(uint16_t id, double v) {
  auvlos_params_t* p = &g_params;
  int32_t w = 0;
  switch (id) {
    case AUVLOS_LINK_P_NAV_MAX_SPEED_MPS: return set_real(&p->nav_max_speed_mps, v);
    case AUVLOS_LINK_P_NAV_JUMP_MARGIN_M: return set_real(&p->nav_jump_margin_m, v);
    case AUVLOS_LINK_P_NAV_STILL_TOLERANCE_M: return set_real(&p->nav_still_tolerance_m, v);
    case AUVLOS_LINK_P_NAV_MIN_MOVING_SPEED_MPS: return set_real(&p->nav_min_moving_speed_mps, v);
    case AUVLOS_LINK_P_NAV_STALE_TIME_S: return set_real(&p->nav_stale_time_s, v);
    case AUVLOS_LINK_P_NAV_CONFIRM_SAMPLES:
      w = whole(v, 65535);
      if (w < 1) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      p->nav_confirm_samples = (uint32_t)w;
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    case AUVLOS_LINK_P_LOS_LOOKAHEAD_H_M: return set_real(&p->lookahead_h_m, v);
    case AUVLOS_LINK_P_LOS_LOOKAHEAD_V_M: return set_real(&p->lookahead_v_m, v);
    case AUVLOS_LINK_P_LOS_VERTICAL_MODE:
      if ((w = whole(v, AUVLOS_VERTICAL_DECOUPLED)) < 0) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      p->vertical_mode = (auvlos_vertical_mode_t)w;
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    case AUVLOS_LINK_P_LOS_H_LAW:
    case AUVLOS_LINK_P_LOS_V_LAW:
      if ((w = whole(v, AUVLOS_LOS_ADAPTIVE)) < 0) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      if (id == AUVLOS_LINK_P_LOS_H_LAW) {
        p->horizontal_law = (auvlos_los_law_t)w;
      } else {
        p->vertical_law = (auvlos_los_law_t)w;
      }
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    case AUVLOS_LINK_P_LOS_H_INTEGRAL_GAIN: return set_real(&p->integral_gain_h_mps, v);
    case AUVLOS_LINK_P_LOS_H_ADAPTIVE_GAIN: return set_real(&p->adaptive_gain_h, v);
    case AUVLOS_LINK_P_LOS_H_CRAB_BOUND_RAD: return set_real(&p->crab_bound_h_rad, v);
    case AUVLOS_LINK_P_LOS_V_INTEGRAL_GAIN: return set_real(&p->integral_gain_v_mps, v);
    case AUVLOS_LINK_P_LOS_V_ADAPTIVE_GAIN: return set_real(&p->adaptive_gain_v, v);
    case AUVLOS_LINK_P_LOS_V_CRAB_BOUND_RAD: return set_real(&p->crab_bound_v_rad, v);
    case AUVLOS_LINK_P_LOS_MAX_PITCH_RAD: return set_real(&p->max_pitch_rad, v);
    case AUVLOS_LINK_P_LOS_SWITCH_RULE:
      if ((w = whole(v, AUVLOS_SWITCH_WHEEL_OVER)) < 0) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      p->switch_rule = (auvlos_switch_rule_t)w;
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    case AUVLOS_LINK_P_LOS_SWITCH_RADIUS_M: return set_real(&p->switch_radius_m, v);
    case AUVLOS_LINK_P_LOS_TURN_RADIUS_M: return set_real(&p->turn_radius_m, v);
    case AUVLOS_LINK_P_LOS_DEFAULT_SPEED_MPS: return set_real(&p->default_speed_mps, v);
    case AUVLOS_LINK_P_LOS_MAX_TRACK_ERROR_M: return set_real(&p->max_track_error_m, v);
    case AUVLOS_LINK_P_LOS_TRACK_ERROR_TIME_S: return set_real(&p->track_error_time_s, v);
    case AUVLOS_LINK_P_LOS_MIN_PROGRESS_MPS: return set_real(&p->min_progress_mps, v);
    case AUVLOS_LINK_P_LOS_PROGRESS_TIME_S: return set_real(&p->progress_time_s, v);
    case AUVLOS_LINK_P_LOS_APPROACH_TIME_S: return set_real(&p->approach_time_s, v);
    case AUVLOS_LINK_P_LOS_TRANSIENT_TIME_S: return set_real(&p->transient_time_s, v);
    case AUVLOS_LINK_P_LINE_APPROACH_ANGLE_RAD: return set_real(&p->line_approach_angle_rad, v);
    case AUVLOS_LINK_P_LINE_GAIN_PER_M: return set_real(&p->line_gain_per_m, v);
    case AUVLOS_LINK_P_LINE_LOOKAHEAD_V_M:
    case AUVLOS_LINK_P_ORBIT_LOOKAHEAD_V_M: return set_shared(&p->field_lookahead_v_m, v, 0);
    case AUVLOS_LINK_P_LINE_MAX_PITCH_RAD:
    case AUVLOS_LINK_P_ORBIT_MAX_PITCH_RAD: return set_shared(&p->field_max_pitch_rad, v, 1);
    case AUVLOS_LINK_P_ORBIT_GAIN: return set_real(&p->orbit_gain, v);
    case AUVLOS_LINK_P_HEADING_LAW:
      if ((w = whole(v, AUVLOS_HEADING_LQR)) < 0) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      p->heading_law = (auvlos_heading_law_t)w;
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    case AUVLOS_LINK_P_SMC_H_NOMOTO_GAIN_1PS:
    case AUVLOS_LINK_P_LQR_NOMOTO_GAIN_1PS: return set_shared(&p->heading_nomoto_gain_1ps, v, 2);
    case AUVLOS_LINK_P_SMC_H_NOMOTO_TIME_CONSTANT_S:
    case AUVLOS_LINK_P_LQR_NOMOTO_TIME_CONSTANT_S: return set_shared(&p->heading_nomoto_time_constant_s, v, 3);
    case AUVLOS_LINK_P_SMC_H_LAMBDA_RADPS: return set_real(&p->heading_lambda_radps, v);
    case AUVLOS_LINK_P_SMC_H_DAMPING_GAIN: return set_real(&p->heading_damping_gain, v);
    case AUVLOS_LINK_P_SMC_H_SWITCHING_GAIN_RADPS: return set_real(&p->heading_switching_gain_radps, v);
    case AUVLOS_LINK_P_SMC_H_BOUNDARY_LAYER_RADPS: return set_real(&p->heading_boundary_layer_radps, v);
    case AUVLOS_LINK_P_SMC_H_BOUNDARY_LAYER:
    case AUVLOS_LINK_P_PITCH_BOUNDARY_LAYER: {
      const unsigned bit = 4;
      if ((w = whole(v, 1)) < 0 ||
          ((g_shared_set & (1ull << bit)) != 0u && p->smc_tanh_boundary_layer != w)) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      g_shared_set |= 1ull << bit;
      p->smc_tanh_boundary_layer = w;
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    }
    case AUVLOS_LINK_P_SMC_H_RUDDER_LIMIT_RAD:
    case AUVLOS_LINK_P_LQR_RUDDER_LIMIT_RAD: return set_shared(&p->rudder_limit_rad, v, 5);
    case AUVLOS_LINK_P_SMC_H_REF_FREQUENCY_RADPS:
    case AUVLOS_LINK_P_LQR_REF_FREQUENCY_RADPS: return set_shared(&p->heading_ref_frequency_radps, v, 6);
    case AUVLOS_LINK_P_SMC_H_REF_RATE_LIMIT_RADPS:
    case AUVLOS_LINK_P_LQR_REF_RATE_LIMIT_RADPS: return set_shared(&p->heading_ref_rate_limit_radps, v, 7);
    case AUVLOS_LINK_P_LQR_SAMPLE_TIME_S: return set_real(&p->lqr_sample_time_s, v);
    case AUVLOS_LINK_P_LQR_Q_HEADING: return set_real(&p->lqr_q_heading, v);
    case AUVLOS_LINK_P_LQR_Q_RATE: return set_real(&p->lqr_q_rate, v);
    case AUVLOS_LINK_P_LQR_Q_INTEGRAL: return set_real(&p->lqr_q_integral, v);
    case AUVLOS_LINK_P_LQR_R_RUDDER: return set_real(&p->lqr_r_rudder, v);
    case AUVLOS_LINK_P_VERTICAL_CONTROL:
      if ((w = whole(v, AUVLOS_VERTICAL_CONTROL_DEPTH)) < 0) {
        return (uint8_t)AUVLOS_LINK_PARAM_BAD_VALUE;
      }
      p->vertical_control = (auvlos_vertical_control_t)w;
      return (uint8_t)AUVLOS_LINK_PARAM_TAKEN;
    case AUVLOS_LINK_P_DEPTH_LOOK_AHEAD_M: return set_real(&p->depth_look_ahead_m, v);
    case AUVLOS_LINK_P_DEPTH_MAX_PITCH_RAD: return set_real(&p->depth_max_pitch_rad, v);
    case AUVLOS_LINK_P_DEPTH_INTEGRAL_GAIN_1PS: return set_real(&p->depth_integral_gain_1ps, v);
    case AUVLOS_LINK_P_PITCH_GAIN_1PS: return set_real(&p->pitch_gain_1ps, v);
    case AUVLOS_LINK_P_PITCH_TIME_CONSTANT_S: return set_real(&p->pitch_time_constant_s, v);
    case AUVLOS_LINK_P_PITCH_RESTORING_1PS2: return set_real(&p->pitch_restoring_1ps2, v);
    case AUVLOS_LINK_P_PITCH_LAMBDA_RADPS: return set_real(&p->pitch_lambda_radps, v);
    case AUVLOS_LINK_P_PITCH_DAMPING_GAIN: return set_real(&p->pitch_damping_gain, v);
    case AUVLOS_LINK_P_PITCH_SWITCHING_GAIN_RADPS: return set_real(&p->pitch_switching_gain_radps, v);
    case AUVLOS_LINK_P_PITCH_BOUNDARY_LAYER_RADPS: return set_real(&p->pitch_boundary_layer_radps, v);
    case AUVLOS_LINK_P_PITCH_STERN_PLANE_LIMIT_RAD: return set_real(&p->stern_plane_limit_rad, v);
    case AUVLOS_LINK_P_SPEED_FF_SLOPE_RPM_PER_MPS: return set_real(&p->speed_ff_slope_rpm_per_mps, v);
    case AUVLOS_LINK_P_SPEED_FF_OFFSET_RPM: return set_real(&p->speed_ff_offset_rpm, v);
    case AUVLOS_LINK_P_SPEED_KP_RPM_PER_MPS: return set_real(&p->speed_kp_rpm_per_mps, v);
    case AUVLOS_LINK_P_SPEED_KI_RPM_PER_M: return set_real(&p->speed_ki_rpm_per_m, v);
    case AUVLOS_LINK_P_SPEED_RPM_LIMIT: return set_real(&p->rpm_limit, v);
    default: return (uint8_t)AUVLOS_LINK_PARAM_UNKNOWN; /* not in auvlos_params_t */
  }
}

static void reset_params(void) {
  auvlos_default_params(&g_params);
  g_shared_set = 0u;
}

static void start(const auvlos_link_waypoint_t* waypoints, uint16_t count, double period_s,
                  auvlos_link_start_ack_t* ack) {
  auvlos_status_t s = auvlos_init(&g_state);
  uint16_t i;
  ack->stage = (uint8_t)AUVLOS_LINK_START_PARAMETERS;
  g_period_s = (auvlos_real_t)period_s;
  if (s == AUVLOS_OK && !(g_period_s > 0)) {
    s = AUVLOS_INVALID_PARAMETER;
  }
  if (s == AUVLOS_OK) {
    s = auvlos_set_params(&g_state, &g_params);
  }
  if (s == AUVLOS_OK) {
    ack->stage = (uint8_t)AUVLOS_LINK_START_PATH;
    for (i = 0; i < count && s == AUVLOS_OK; ++i) {
      const auvlos_link_waypoint_t* w = &waypoints[i];
      s = auvlos_add_waypoint(&g_state, (auvlos_real_t)w->north_m, (auvlos_real_t)w->east_m,
                              (auvlos_real_t)w->down_m, (auvlos_real_t)w->speed_mps);
    }
  }
  if (s == AUVLOS_OK) {
    s = auvlos_start(&g_state);
  }
  ack->status = (uint8_t)s;
  if (s == AUVLOS_OK) {
    ack->stage = (uint8_t)AUVLOS_LINK_START_FLYING;
  }
}

static void tick(const auvlos_link_nav_t* nav, uint32_t gap_ticks, auvlos_link_command_t* out) {
  auvlos_nav_t n;
  auvlos_output_t o;
  uint32_t t0;
  uint32_t counts;
  if (nav == NULL) {
    out->status = (uint8_t)AUVLOS_NOT_INITIALIZED;
    return;
  }
  n.north_m = (auvlos_real_t)nav->north_m;
  n.east_m = (auvlos_real_t)nav->east_m;
  n.down_m = (auvlos_real_t)nav->down_m;
  n.roll_rad = (auvlos_real_t)nav->roll_rad;
  n.pitch_rad = (auvlos_real_t)nav->pitch_rad;
  n.heading_rad = (auvlos_real_t)nav->heading_rad;
  n.surge_mps = (auvlos_real_t)nav->surge_mps;
  n.sway_mps = (auvlos_real_t)nav->sway_mps;
  n.pitch_rate_radps = (auvlos_real_t)nav->pitch_rate_radps;
  n.yaw_rate_radps = (auvlos_real_t)nav->yaw_rate_radps;
  memset(&o, 0, sizeof o);
  t0 = fil_board_cost_align();
  (void)auvlos_step(&g_state, &n, (auvlos_real_t)gap_ticks * g_period_s, &o);
  counts = fil_board_cost_elapsed(t0, fil_board_cost_now());
  out->cost_instructions = (counts > g_empty_cost ? counts - g_empty_cost : 0u) * fil_board_cost_resolution();
  out->status = (uint8_t)o.status;
  out->nav_health = (uint8_t)o.nav_health;
  out->nav_action = (uint8_t)o.nav_action;
  out->flags = (uint8_t)((o.finished ? AUVLOS_LINK_CMD_FINISHED : 0u) | (o.switched ? AUVLOS_LINK_CMD_SWITCHED : 0u) |
                         /* the C API reports divergence as one flag */
                         (o.diverged ? AUVLOS_LINK_CMD_TRACK_ERROR_EXCEEDED : 0u) |
                         ((o.saturated & 1u) ? AUVLOS_LINK_CMD_RUDDER_SATURATED : 0u) |
                         ((o.saturated & 2u) ? AUVLOS_LINK_CMD_STERN_PLANE_SATURATED : 0u) |
                         ((o.saturated & 4u) ? AUVLOS_LINK_CMD_RPM_SATURATED : 0u));
  out->segment = (uint16_t)o.segment;
  out->rudder_rad = (double)o.rudder_rad;
  out->stern_plane_rad = (double)o.stern_plane_rad;
  out->rpm = (double)o.propeller_rpm;
  out->heading_ref_rad = (double)o.heading_cmd_rad;
  out->pitch_cmd_rad = (double)o.pitch_cmd_rad;
  out->speed_ref_mps = (double)o.speed_cmd_mps;
  out->along_track_m = (double)o.along_track_m;
  out->cross_track_m = (double)o.cross_track_m;
  out->vertical_track_m = (double)o.vertical_track_m;
  out->lyapunov_m2 = (double)o.lyapunov_m2;
  out->nav_fix_age_s = (double)o.nav_fix_age_s;
}

static const fil_mission_ops_t kOps = {
    sizeof(auvlos_real_t) == 4 ? "fil C API float" : "fil C API double",
    (uint8_t)sizeof(auvlos_real_t),
    (uint16_t)AUVLOS_MAX_WAYPOINTS,
    set_param,
    reset_params,
    start,
    tick,
};

int main(void) {
  uint32_t t0 = 0;
  int i;
  fil_board_init();
  reset_params();
  g_empty_cost = ~0u;
  for (i = 0; i < 8; ++i) {
    uint32_t c;
    t0 = fil_board_cost_align();
    c = fil_board_cost_elapsed(t0, fil_board_cost_now());
    g_empty_cost = c < g_empty_cost ? c : g_empty_cost;
  }
  fil_serve(&kOps);
  return 0;
}
