/* The guidance side of the auvlos link: see link_server.h. */
#include "fil/link_server.h"

#include <string.h>

#include "fil/board.h"

/* Per-port state: the parser of what comes in and the sequence number of what goes out. */
typedef struct fil_port_state {
  auvlos_link_parser_t parser;
  uint16_t seq;
} fil_port_state_t;

typedef struct fil_server {
  const fil_mission_ops_t* ops;
  fil_port_state_t ports[FIL_PORT_COUNT];
  auvlos_link_waypoint_t waypoints[FIL_SERVER_MAX_WAYPOINTS];
  uint32_t waypoint_seen;   /* bit i: waypoint i arrived since the last START */
  uint16_t waypoint_count;  /* count the waypoints said */
  int flying;               /* a START succeeded */
  int have_nav;             /* nav holds a sample */
  auvlos_link_nav_t nav;    /* newest sample */
  int have_tick;            /* last_tick is valid */
  uint32_t last_tick;       /* last tick run */
  uint32_t late_samples;    /* NAV frames older than the tick already run, or than the sample held */
} fil_server_t;

static fil_server_t g_server;

static void send_frame(fil_port_t port, uint8_t type, const uint8_t* payload, size_t n) {
  uint8_t out[AUVLOS_LINK_MAX_FRAME];
  fil_port_state_t* ps = &g_server.ports[port];
  const size_t total = auvlos_link_encode(out, sizeof out, type, ps->seq, payload, n);
  ps->seq = (uint16_t)(ps->seq + 1u);
  if (total > 0u) {
    fil_board_send(port, out, total);
  }
}

static void send_hello(fil_port_t port) {
  const fil_mission_ops_t* ops = g_server.ops;
  auvlos_link_hello_t h;
  uint8_t p[AUVLOS_LINK_HELLO_BYTES];
  size_t i;
  memset(&h, 0, sizeof h);
  h.version = (uint16_t)AUVLOS_LINK_VERSION;
  h.scalar_bytes = ops->scalar_bytes;
  h.flags = (uint8_t)AUVLOS_LINK_HELLO_FAULT_HOOK;
  h.max_waypoints = ops->max_waypoints;
  h.param_count = (uint16_t)AUVLOS_LINK_PARAM_COUNT;
  h.boot_count = fil_board_boot_count();
  h.cost_clock_hz = fil_board_cost_clock_hz();
  h.cost_resolution = fil_board_cost_resolution();
  for (i = 0; i + 1u < sizeof h.name && ops->name[i] != '\0'; ++i) {
    h.name[i] = ops->name[i];
  }
  auvlos_link_pack_hello(&h, p);
  send_frame(port, (uint8_t)AUVLOS_LINK_HELLO, p, sizeof p);
}

static void on_param(fil_port_t port, const uint8_t* payload) {
  auvlos_link_param_t m;
  auvlos_link_param_ack_t ack;
  uint8_t p[AUVLOS_LINK_PARAM_ACK_BYTES];
  auvlos_link_unpack_param(payload, &m);
  ack.id = m.id;
  ack.result = g_server.ops->set_param(m.id, m.value);
  auvlos_link_pack_param_ack(&ack, p);
  send_frame(port, (uint8_t)AUVLOS_LINK_PARAM_ACK, p, sizeof p);
}

static void on_waypoint(const uint8_t* payload) {
  auvlos_link_waypoint_t w;
  auvlos_link_unpack_waypoint(payload, &w);
  if (w.index == 0u) {
    /* the first waypoint of a new path */
    g_server.waypoint_seen = 0u;
    g_server.flying = 0;
  }
  g_server.waypoint_count = w.count;
  if (w.index < FIL_SERVER_MAX_WAYPOINTS) {
    g_server.waypoints[w.index] = w;
    g_server.waypoint_seen |= 1u << w.index;
  }
}

static void on_start(fil_port_t port, const uint8_t* payload) {
  const uint16_t count = g_server.waypoint_count;
  auvlos_link_start_t m;
  auvlos_link_start_ack_t ack;
  uint8_t p[AUVLOS_LINK_START_ACK_BYTES];
  auvlos_link_unpack_start(payload, &m);
  memset(&ack, 0, sizeof ack);
  if (count > g_server.ops->max_waypoints) {
    ack.status = 4u; /* Status::kCapacityExceeded */
    ack.stage = (uint8_t)AUVLOS_LINK_START_PATH;
  } else if (count < 2u || g_server.waypoint_seen != (uint32_t)((1ul << count) - 1ul)) {
    ack.status = 5u; /* Status::kPathTooShort: fewer than two, or not every waypoint arrived */
    ack.stage = (uint8_t)AUVLOS_LINK_START_PATH;
  } else {
    g_server.ops->start(g_server.waypoints, count, m.period_s, &ack);
    ack.waypoints = count;
  }
  g_server.flying = ack.stage == (uint8_t)AUVLOS_LINK_START_FLYING;
  g_server.have_nav = 0;
  g_server.have_tick = 0;
  g_server.ops->reset_params();
  auvlos_link_pack_start_ack(&ack, p);
  send_frame(port, (uint8_t)AUVLOS_LINK_START_ACK, p, sizeof p);
}

static void on_nav(const uint8_t* payload) {
  auvlos_link_nav_t m;
  auvlos_link_unpack_nav(payload, &m);
  if (g_server.have_tick && m.stamp <= g_server.last_tick) {
    ++g_server.late_samples; /* its tick has run without it */
  } else if (g_server.have_nav && m.stamp <= g_server.nav.stamp) {
    ++g_server.late_samples; /* overtaken by a newer sample */
    return;
  }
  if (!g_server.have_nav || m.stamp > g_server.nav.stamp) {
    g_server.nav = m;
    g_server.have_nav = 1;
  }
}

static void on_tick(fil_port_t port, const uint8_t* payload) {
  const auvlos_link_parser_t* parser = &g_server.ports[port].parser;
  auvlos_link_tick_t m;
  auvlos_link_command_t cmd;
  uint8_t p[AUVLOS_LINK_COMMAND_BYTES];
  auvlos_link_unpack_tick(payload, &m);
  memset(&cmd, 0, sizeof cmd);
  if (!g_server.flying) {
    cmd.status = 10u; /* Status::kNotInitialized: no START yet */
  } else if (g_server.have_tick && m.tick <= g_server.last_tick) {
    cmd.status = 2u; /* Status::kInvalidParameter: a tick that has already run */
  } else {
    const uint32_t gap = g_server.have_tick ? m.tick - g_server.last_tick : 1u;
    g_server.ops->tick(g_server.have_nav ? &g_server.nav : NULL, gap, &cmd);
    g_server.last_tick = m.tick;
    g_server.have_tick = 1;
  }
  cmd.tick = m.tick;
  cmd.nav_stamp = g_server.have_nav ? g_server.nav.stamp : AUVLOS_LINK_NO_STAMP;
  cmd.crc_errors = parser->crc_errors;
  cmd.header_errors = parser->header_errors;
  cmd.late_samples = g_server.late_samples;
  cmd.skipped_bytes = parser->skipped_bytes;
  auvlos_link_pack_command(&cmd, p);
  send_frame(port, (uint8_t)AUVLOS_LINK_COMMAND, p, sizeof p);
}

static void on_fault(const uint8_t* payload) {
  auvlos_link_fault_t m;
  auvlos_link_unpack_fault(payload, &m);
  if (m.kind == AUVLOS_LINK_FAULT_HANG) {
    fil_board_hang(); /* neither the link nor the watchdog is served: the watchdog resets the board */
  }
}

static void dispatch(fil_port_t port, const auvlos_link_frame_t* f) {
  switch (f->type) {
    case AUVLOS_LINK_HELLO: send_hello(port); break;
    case AUVLOS_LINK_PARAM: on_param(port, f->payload); break;
    case AUVLOS_LINK_WAYPOINT: on_waypoint(f->payload); break;
    case AUVLOS_LINK_START: on_start(port, f->payload); break;
    case AUVLOS_LINK_NAV: on_nav(f->payload); break;
    case AUVLOS_LINK_TICK: on_tick(port, f->payload); break;
    case AUVLOS_LINK_FAULT: on_fault(f->payload); break;
    default: break; /* frames the guidance side sends are not for it */
  }
}

/* @return bytes received */
static size_t poll_port(fil_port_t port) {
  uint8_t in[64];
  fil_port_state_t* ps = &g_server.ports[port];
  size_t n = fil_board_receive(port, in, sizeof in);
  size_t at = 0;
  while (at < n) {
    auvlos_link_frame_t f;
    at += auvlos_link_parser_feed(&ps->parser, in + at, n - at);
    while (auvlos_link_parser_next(&ps->parser, &f)) {
      dispatch(port, &f);
    }
  }
  return n;
}

void fil_serve(const fil_mission_ops_t* ops) {
  int port;
  memset(&g_server, 0, sizeof g_server);
  g_server.ops = ops;
  for (port = 0; port < (int)FIL_PORT_COUNT; ++port) {
    auvlos_link_parser_init(&g_server.ports[port].parser);
    send_hello((fil_port_t)port); /* announce the boot on every port */
  }
  for (;;) {
    size_t received = 0;
    fil_board_kick_watchdog();
    for (port = 0; port < (int)FIL_PORT_COUNT; ++port) {
      received += poll_port((fil_port_t)port);
    }
    if (received == 0u) {
      fil_board_wait();
    }
  }
}
