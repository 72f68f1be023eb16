/* auvlos firmware example in C: the same fixed-rate loop as example/main.cpp, written
 * against the C API (include/auvlos/auvlos.h, library auvlos::c). SysTick raises a flag at
 * 10 Hz; thread mode reads navigation, runs one auvlos_step, writes the actuators, and
 * sleeps (WFI) until the next tick. The state lives in static storage; nothing is
 * allocated. The stand-in board below (a vehicle holding near the first waypoint) ends the
 * QEMU run after 50 ticks; a vehicle port replaces readNavigation/writeActuators. */
#include <stdint.h>

#include "auvlos/auvlos.h"
#include "common/startup.h"

#define CONTROL_RATE_HZ 10u
#define CORE_CLOCK_HZ 25000000u
#define STUB_TICKS 50u

#define SYST_CSR (*(volatile uint32_t*)0xE000E010u)
#define SYST_RVR (*(volatile uint32_t*)0xE000E014u)
#define SYST_CVR (*(volatile uint32_t*)0xE000E018u)
#define SCB_AIRCR (*(volatile uint32_t*)0xE000ED0Cu)

static volatile int g_tick_due = 0;       /* set by SysTick, cleared by the loop */
static volatile uint32_t g_overruns = 0;  /* ticks raised while one was pending */
static auvlos_state_t g_state;            /* the path follower's storage */
static uint32_t g_ticks = 0;              /* navigation samples served by the stub */

void SysTick_Handler(void) {
  if (g_tick_due) {
    g_overruns = g_overruns + 1u;
  }
  g_tick_due = 1;
}

static void writeActuators(auvlos_real_t rudder_rad, auvlos_real_t stern_rad, auvlos_real_t rpm) {
  __asm__ volatile("" : : "r"(&rudder_rad), "r"(&stern_rad), "r"(&rpm) : "memory");
}

void auvlos_fw_fault(void) {
  writeActuators(0, 0, 0);
  SCB_AIRCR = 0x05FA0004u; /* VECTKEY | SYSRESETREQ */
  for (;;) {
  }
}

/* Stand-in navigation: near the first waypoint, heading north at 1.2 m/s. */
static int readNavigation(auvlos_nav_t* nav) {
  if (++g_ticks > STUB_TICKS) {
    auvlos_fw_semihost_exit(1);
  }
  *nav = (auvlos_nav_t){0};
  nav->east_m = 1;
  nav->down_m = 5;
  nav->surge_mps = (auvlos_real_t)1.2;
  return 1;
}

static auvlos_status_t setUp(void) {
  auvlos_params_t params;
  auvlos_status_t s = auvlos_init(&g_state);
  auvlos_default_params(&params);
  params.lookahead_h_m = 8;
  params.lookahead_v_m = 8;
  params.max_pitch_rad = (auvlos_real_t)0.35;
  if (s == AUVLOS_OK) s = auvlos_set_params(&g_state, &params);
  if (s == AUVLOS_OK) s = auvlos_add_waypoint(&g_state, 0, 0, 5, 0);
  if (s == AUVLOS_OK) s = auvlos_add_waypoint(&g_state, 40, 0, 5, 0);
  if (s == AUVLOS_OK) s = auvlos_add_waypoint(&g_state, 40, 40, 10, 0);
  if (s == AUVLOS_OK) s = auvlos_add_waypoint(&g_state, 0, 40, 10, 1);
  if (s == AUVLOS_OK) s = auvlos_start(&g_state);
  return s;
}

int main(void) {
  auvlos_nav_t nav;
  auvlos_output_t out;
  if (setUp() != AUVLOS_OK) {
    auvlos_fw_fault();
  }
  SYST_RVR = CORE_CLOCK_HZ / CONTROL_RATE_HZ - 1u;
  SYST_CVR = 0u;
  SYST_CSR = 0x7u; /* CLKSOURCE = core clock, TICKINT, ENABLE */
  for (;;) {
    while (!g_tick_due) {
      __asm__ volatile("wfi");
    }
    g_tick_due = 0;
    if (!readNavigation(&nav)) {
      continue; /* keep the last command on the actuators */
    }
    if (auvlos_step(&g_state, &nav, (auvlos_real_t)1 / (auvlos_real_t)CONTROL_RATE_HZ, &out) !=
        AUVLOS_OK) {
      /* AUVLOS_FINISHED or a held output: a mission manager would act on out.status here */
    }
    writeActuators(out.rudder_rad, out.stern_plane_rad, out.propeller_rpm);
  }
}
