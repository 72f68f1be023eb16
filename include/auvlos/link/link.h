/*
 * auvlos link: the frame format between a vehicle's navigation and its guidance-and-control
 * computer, written once for both sides (C99 and C++; no heap, no stdio, no global state).
 * auvsim's firmware-in-the-loop mode speaks it with the Cortex-M images under QEMU; a vehicle
 * can speak it on a UART, RS-485 or any byte stream (docs/firmware-in-the-loop.md).
 *
 * Frame (multi-byte fields little-endian but the CRC; reals IEEE-754 binary64):
 *
 *   offset  size  field
 *   0       2     start marker 0xA5 0x5A
 *   2       1     type (AUVLOS_LINK_HELLO ...)
 *   3       1     payload length L: fixed per type (auvlos_link_payload_bytes), else refused
 *   4       2     sequence number, counted per sender, wrapping at 65536
 *   6       L     payload
 *   6 + L   2     CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, no final XOR)
 *                 of the bytes 2 .. 6 + L - 1 (type, length, sequence number, payload), high
 *                 byte first: bytes 2 .. 7 + L are then one codeword of the CRC polynomial
 *
 * The CRC has Hamming distance 4 for frames of up to 32751 bits, so a frame that keeps its
 * length is refused when 1, 2 or 3 of its bits are flipped, when any odd number of bits is
 * flipped (0x1021 has the factor x + 1), and when the flipped bits lie within 16 consecutive
 * bits of the codeword, each byte read most significant bit first (a burst: one or two
 * corrupted bytes). A corrupted type or length byte is refused
 * by the fixed length of each type or by the CRC. The marker is not covered: a corrupted
 * marker hides its frame, which the reader then skips as garbage.
 *
 * Reading: feed the received bytes to an auvlos_link_parser_t and take the frames with
 * auvlos_link_parser_next; garbage before, between or inside frames is skipped and the
 * parser finds the next marker, also one that lies inside a refused candidate frame.
 *
 * Writing: pack a payload (auvlos_link_pack_*) and frame it (auvlos_link_encode).
 */
#ifndef AUVLOS_LINK_LINK_H
#define AUVLOS_LINK_LINK_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#ifdef __cplusplus
extern "C" {
#endif

/** Version of this frame format, sent in HELLO. */
#define AUVLOS_LINK_VERSION 1u
#define AUVLOS_LINK_MARKER_0 0xA5u
#define AUVLOS_LINK_MARKER_1 0x5Au
/** Marker, type, length and sequence number. */
#define AUVLOS_LINK_HEADER_BYTES 6u
#define AUVLOS_LINK_CRC_BYTES 2u
/** Largest payload of any type [bytes]. */
#define AUVLOS_LINK_MAX_PAYLOAD 128u
/** Largest frame [bytes]. */
#define AUVLOS_LINK_MAX_FRAME (AUVLOS_LINK_HEADER_BYTES + AUVLOS_LINK_MAX_PAYLOAD + AUVLOS_LINK_CRC_BYTES)
/** NAV stamp of a COMMAND computed before any navigation sample arrived. */
#define AUVLOS_LINK_NO_STAMP 0xFFFFFFFFu

/** Frame types. Direction: N = navigation side (the host), G = guidance side (the image). */
enum auvlos_link_type {
  AUVLOS_LINK_HELLO = 0x01,     /**< G->N at boot; N->G (same payload, ignored) asks for one */
  AUVLOS_LINK_PARAM = 0x02,     /**< N->G: one mission parameter by id */
  AUVLOS_LINK_PARAM_ACK = 0x03, /**< G->N: taken, unknown or a bad value */
  AUVLOS_LINK_WAYPOINT = 0x04,  /**< N->G: one waypoint of the path */
  AUVLOS_LINK_START = 0x05,     /**< N->G: take the parameters and the path, control period */
  AUVLOS_LINK_START_ACK = 0x06, /**< G->N: the core's status of the set-up */
  AUVLOS_LINK_NAV = 0x10,       /**< N->G: a navigation sample, stamped with its tick */
  AUVLOS_LINK_TICK = 0x11,      /**< N->G: run the control tick (the lockstep clock) */
  AUVLOS_LINK_COMMAND = 0x12,   /**< G->N: actuator commands, diagnostics, cost of the tick */
  AUVLOS_LINK_FAULT = 0x20      /**< N->G: test hook, e.g. hang until the watchdog resets */
};

/* Payload sizes [bytes]. */
#define AUVLOS_LINK_HELLO_BYTES 40u
#define AUVLOS_LINK_PARAM_BYTES 12u
#define AUVLOS_LINK_PARAM_ACK_BYTES 4u
#define AUVLOS_LINK_WAYPOINT_BYTES 36u
#define AUVLOS_LINK_START_BYTES 8u
#define AUVLOS_LINK_START_ACK_BYTES 4u
#define AUVLOS_LINK_NAV_BYTES 88u
#define AUVLOS_LINK_TICK_BYTES 4u
#define AUVLOS_LINK_COMMAND_BYTES 128u
#define AUVLOS_LINK_FAULT_BYTES 4u

/** HELLO flags. */
#define AUVLOS_LINK_HELLO_FAULT_HOOK 0x01u /**< the image obeys FAULT frames */

/** PARAM_ACK results. */
enum auvlos_link_param_result {
  AUVLOS_LINK_PARAM_TAKEN = 0,     /**< stored; applied at START */
  AUVLOS_LINK_PARAM_UNKNOWN = 1,   /**< the image cannot set this parameter: it keeps its default */
  AUVLOS_LINK_PARAM_BAD_VALUE = 2  /**< not representable (an enum out of range, a fraction for a
                                        count) or in conflict with a parameter it shares storage with */
};

/** START_ACK stages. */
enum auvlos_link_start_stage {
  AUVLOS_LINK_START_PARAMETERS = 0, /**< the parameters were refused (status says why) */
  AUVLOS_LINK_START_PATH = 1,       /**< the path was refused, or not every waypoint arrived */
  AUVLOS_LINK_START_FLYING = 2      /**< both taken: TICK frames run the mission */
};

/** FAULT kinds (test hook). */
#define AUVLOS_LINK_FAULT_HANG 1u /**< stop serving the link and the watchdog */

/** COMMAND flags. */
#define AUVLOS_LINK_CMD_FINISHED 0x01u
#define AUVLOS_LINK_CMD_SWITCHED 0x02u
#define AUVLOS_LINK_CMD_TRACK_ERROR_EXCEEDED 0x04u
#define AUVLOS_LINK_CMD_PROGRESS_STALLED 0x08u
#define AUVLOS_LINK_CMD_RUDDER_SATURATED 0x10u
#define AUVLOS_LINK_CMD_STERN_PLANE_SATURATED 0x20u
#define AUVLOS_LINK_CMD_RPM_SATURATED 0x40u

/** Fixed payload length of a frame type; -1 for a type this version does not know. */
static inline int auvlos_link_payload_bytes(uint8_t type) {
  switch (type) {
    case AUVLOS_LINK_HELLO: return (int)AUVLOS_LINK_HELLO_BYTES;
    case AUVLOS_LINK_PARAM: return (int)AUVLOS_LINK_PARAM_BYTES;
    case AUVLOS_LINK_PARAM_ACK: return (int)AUVLOS_LINK_PARAM_ACK_BYTES;
    case AUVLOS_LINK_WAYPOINT: return (int)AUVLOS_LINK_WAYPOINT_BYTES;
    case AUVLOS_LINK_START: return (int)AUVLOS_LINK_START_BYTES;
    case AUVLOS_LINK_START_ACK: return (int)AUVLOS_LINK_START_ACK_BYTES;
    case AUVLOS_LINK_NAV: return (int)AUVLOS_LINK_NAV_BYTES;
    case AUVLOS_LINK_TICK: return (int)AUVLOS_LINK_TICK_BYTES;
    case AUVLOS_LINK_COMMAND: return (int)AUVLOS_LINK_COMMAND_BYTES;
    case AUVLOS_LINK_FAULT: return (int)AUVLOS_LINK_FAULT_BYTES;
    default: return -1;
  }
}

/** CRC-16/CCITT-FALSE of `n` bytes, continuing from `crc` (start with 0xFFFF). */
static inline uint16_t auvlos_link_crc16(uint16_t crc, const uint8_t* data, size_t n) {
  size_t i;
  int bit;
  for (i = 0; i < n; ++i) {
    crc = (uint16_t)(crc ^ (uint16_t)((uint16_t)data[i] << 8));
    for (bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000u) != 0u ? (uint16_t)((uint16_t)(crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
    }
  }
  return crc;
}

/* --- little-endian field access ----------------------------------------------------------- */

static inline void auvlos_link_put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
}
static inline void auvlos_link_put_u32(uint8_t* p, uint32_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)((v >> 8) & 0xFFu);
  p[2] = (uint8_t)((v >> 16) & 0xFFu);
  p[3] = (uint8_t)(v >> 24);
}
static inline void auvlos_link_put_f64(uint8_t* p, double v) {
  uint64_t bits;
  int i;
  memcpy(&bits, &v, sizeof bits);
  for (i = 0; i < 8; ++i) {
    p[i] = (uint8_t)((bits >> (8 * i)) & 0xFFu);
  }
}
static inline uint16_t auvlos_link_get_u16(const uint8_t* p) { return (uint16_t)(p[0] | (uint16_t)(p[1] << 8)); }
static inline uint32_t auvlos_link_get_u32(const uint8_t* p) {
  return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}
static inline double auvlos_link_get_f64(const uint8_t* p) {
  uint64_t bits = 0;
  double v;
  int i;
  for (i = 0; i < 8; ++i) {
    bits |= (uint64_t)p[i] << (8 * i);
  }
  memcpy(&v, &bits, sizeof v);
  return v;
}

/* The reals travel as binary64: the format needs a 64-bit IEEE double on both sides. */
typedef char auvlos_link_double_is_64_bits[sizeof(double) == 8 ? 1 : -1];

/* --- framing ---------------------------------------------------------------------------- */

/** Frame `payload` (exactly auvlos_link_payload_bytes(type) bytes) into `out`.
 *  @return the frame's size, or 0 when the type is unknown, the length is not the type's or
 *  `capacity` is too small */
static inline size_t auvlos_link_encode(uint8_t* out, size_t capacity, uint8_t type, uint16_t seq,
                                        const uint8_t* payload, size_t payload_bytes) {
  const int expected = auvlos_link_payload_bytes(type);
  size_t total;
  uint16_t crc;
  if (expected < 0 || payload_bytes != (size_t)expected) {
    return 0;
  }
  total = AUVLOS_LINK_HEADER_BYTES + payload_bytes + AUVLOS_LINK_CRC_BYTES;
  if (!out || capacity < total) {
    return 0;
  }
  out[0] = (uint8_t)AUVLOS_LINK_MARKER_0;
  out[1] = (uint8_t)AUVLOS_LINK_MARKER_1;
  out[2] = type;
  out[3] = (uint8_t)payload_bytes;
  auvlos_link_put_u16(out + 4, seq);
  if (payload_bytes > 0u) {
    memcpy(out + AUVLOS_LINK_HEADER_BYTES, payload, payload_bytes);
  }
  crc = auvlos_link_crc16(0xFFFFu, out + 2, AUVLOS_LINK_HEADER_BYTES - 2u + payload_bytes);
  out[AUVLOS_LINK_HEADER_BYTES + payload_bytes] = (uint8_t)(crc >> 8);
  out[AUVLOS_LINK_HEADER_BYTES + payload_bytes + 1u] = (uint8_t)(crc & 0xFFu);
  return total;
}

/** One received frame; `payload` points into the parser and stays valid until the parser's
 *  next feed or next call. */
typedef struct auvlos_link_frame {
  uint8_t type;
  uint8_t length;         /**< payload bytes */
  uint16_t seq;
  const uint8_t* payload;
} auvlos_link_frame_t;

/** Byte-stream reader: at most one frame buffered, counters of what it refused. */
typedef struct auvlos_link_parser {
  uint8_t buf[AUVLOS_LINK_MAX_FRAME]; /**< bytes of the candidate frame (and what follows) */
  uint16_t fill;                      /**< bytes in buf */
  uint16_t consumed;                  /**< bytes of the last delivered frame, dropped next call */
  uint32_t frames;                    /**< valid frames delivered */
  uint32_t crc_errors;                /**< candidate frames whose CRC failed */
  uint32_t header_errors;             /**< markers followed by an unknown type or a wrong length */
  uint32_t skipped_bytes;             /**< bytes dropped while looking for a marker */
} auvlos_link_parser_t;

static inline void auvlos_link_parser_init(auvlos_link_parser_t* p) { memset(p, 0, sizeof *p); }

/* Drop the first n buffered bytes. */
static inline void auvlos_link_parser_drop(auvlos_link_parser_t* p, uint16_t n) {
  if (n >= p->fill) {
    p->fill = 0;
    return;
  }
  memmove(p->buf, p->buf + n, (size_t)(p->fill - n));
  p->fill = (uint16_t)(p->fill - n);
}

/* Drop the first byte and everything up to the next possible marker: resynchronisation. */
static inline void auvlos_link_parser_skip(auvlos_link_parser_t* p) {
  uint16_t n = 1;
  while (n < p->fill && p->buf[n] != (uint8_t)AUVLOS_LINK_MARKER_0) {
    ++n;
  }
  p->skipped_bytes += n;
  auvlos_link_parser_drop(p, n);
}

/** Append up to `n` received bytes. @return how many were taken: all of them unless the
 *  buffer is full, which it never is after auvlos_link_parser_next has returned 0 */
static inline size_t auvlos_link_parser_feed(auvlos_link_parser_t* p, const uint8_t* data, size_t n) {
  size_t room;
  if (p->consumed != 0u) {
    auvlos_link_parser_drop(p, p->consumed);
    p->consumed = 0;
  }
  room = (size_t)AUVLOS_LINK_MAX_FRAME - p->fill;
  if (n > room) {
    n = room;
  }
  memcpy(p->buf + p->fill, data, n);
  p->fill = (uint16_t)(p->fill + n);
  return n;
}

/** The next valid frame among the buffered bytes. Call until it returns 0 after each feed.
 *  @return 1 with `frame` filled, 0 when the buffered bytes hold no complete frame yet */
static inline int auvlos_link_parser_next(auvlos_link_parser_t* p, auvlos_link_frame_t* frame) {
  if (p->consumed != 0u) {
    auvlos_link_parser_drop(p, p->consumed);
    p->consumed = 0;
  }
  for (;;) {
    int length;
    uint16_t total;
    uint16_t crc;
    if (p->fill == 0u) {
      return 0;
    }
    if (p->buf[0] != (uint8_t)AUVLOS_LINK_MARKER_0) {
      auvlos_link_parser_skip(p);
      continue;
    }
    if (p->fill < 2u) {
      return 0;
    }
    if (p->buf[1] != (uint8_t)AUVLOS_LINK_MARKER_1) {
      auvlos_link_parser_skip(p);
      continue;
    }
    if (p->fill < 4u) {
      return 0;
    }
    length = auvlos_link_payload_bytes(p->buf[2]);
    if (length < 0 || p->buf[3] != (uint8_t)length) {
      ++p->header_errors;
      auvlos_link_parser_skip(p);
      continue;
    }
    total = (uint16_t)(AUVLOS_LINK_HEADER_BYTES + (unsigned)length + AUVLOS_LINK_CRC_BYTES);
    if (p->fill < total) {
      return 0;
    }
    crc = auvlos_link_crc16(0xFFFFu, p->buf + 2, AUVLOS_LINK_HEADER_BYTES - 2u + (unsigned)length);
    if (p->buf[AUVLOS_LINK_HEADER_BYTES + (unsigned)length] != (uint8_t)(crc >> 8) ||
        p->buf[AUVLOS_LINK_HEADER_BYTES + (unsigned)length + 1u] != (uint8_t)(crc & 0xFFu)) {
      ++p->crc_errors;
      auvlos_link_parser_skip(p);
      continue;
    }
    frame->type = p->buf[2];
    frame->length = p->buf[3];
    frame->seq = auvlos_link_get_u16(p->buf + 4);
    frame->payload = p->buf + AUVLOS_LINK_HEADER_BYTES;
    p->consumed = total;
    ++p->frames;
    return 1;
  }
}

/* --- payloads --------------------------------------------------------------------------- */

/** HELLO: who the guidance side is. */
typedef struct auvlos_link_hello {
  uint16_t version;          /**< AUVLOS_LINK_VERSION */
  uint8_t scalar_bytes;      /**< 4: the image computes in float, 8: in double */
  uint8_t flags;             /**< AUVLOS_LINK_HELLO_* */
  uint16_t max_waypoints;    /**< path capacity */
  uint16_t param_count;      /**< parameter ids the image knows (AUVLOS_LINK_PARAM_COUNT) */
  uint32_t boot_count;       /**< boots since power-on, this one included (0: not counted) */
  uint32_t cost_clock_hz;    /**< clock of the tick-cost counter [Hz] */
  uint32_t cost_resolution;  /**< instructions per count of that clock (0: cost not measured) */
  char name[20];             /**< image name, NUL-padded */
} auvlos_link_hello_t;

static inline void auvlos_link_pack_hello(const auvlos_link_hello_t* m, uint8_t* out) {
  auvlos_link_put_u16(out + 0, m->version);
  out[2] = m->scalar_bytes;
  out[3] = m->flags;
  auvlos_link_put_u16(out + 4, m->max_waypoints);
  auvlos_link_put_u16(out + 6, m->param_count);
  auvlos_link_put_u32(out + 8, m->boot_count);
  auvlos_link_put_u32(out + 12, m->cost_clock_hz);
  auvlos_link_put_u32(out + 16, m->cost_resolution);
  memcpy(out + 20, m->name, sizeof m->name);
}
static inline void auvlos_link_unpack_hello(const uint8_t* in, auvlos_link_hello_t* m) {
  m->version = auvlos_link_get_u16(in + 0);
  m->scalar_bytes = in[2];
  m->flags = in[3];
  m->max_waypoints = auvlos_link_get_u16(in + 4);
  m->param_count = auvlos_link_get_u16(in + 6);
  m->boot_count = auvlos_link_get_u32(in + 8);
  m->cost_clock_hz = auvlos_link_get_u32(in + 12);
  m->cost_resolution = auvlos_link_get_u32(in + 16);
  memcpy(m->name, in + 20, sizeof m->name);
}

/** PARAM: one parameter (ids: AUVLOS_LINK_PARAMS below); enums, counts and flags are sent as
 *  their integer value. */
typedef struct auvlos_link_param {
  uint16_t id;
  double value;
} auvlos_link_param_t;

static inline void auvlos_link_pack_param(const auvlos_link_param_t* m, uint8_t* out) {
  auvlos_link_put_u16(out + 0, m->id);
  auvlos_link_put_u16(out + 2, 0);
  auvlos_link_put_f64(out + 4, m->value);
}
static inline void auvlos_link_unpack_param(const uint8_t* in, auvlos_link_param_t* m) {
  m->id = auvlos_link_get_u16(in + 0);
  m->value = auvlos_link_get_f64(in + 4);
}

/** PARAM_ACK: what became of a PARAM. */
typedef struct auvlos_link_param_ack {
  uint16_t id;
  uint8_t result; /**< auvlos_link_param_result */
} auvlos_link_param_ack_t;

static inline void auvlos_link_pack_param_ack(const auvlos_link_param_ack_t* m, uint8_t* out) {
  auvlos_link_put_u16(out + 0, m->id);
  out[2] = m->result;
  out[3] = 0;
}
static inline void auvlos_link_unpack_param_ack(const uint8_t* in, auvlos_link_param_ack_t* m) {
  m->id = auvlos_link_get_u16(in + 0);
  m->result = in[2];
}

/** WAYPOINT: waypoint `index` of `count` (NED [m]; speed of the leg ending here, 0: default). */
typedef struct auvlos_link_waypoint {
  uint16_t index;
  uint16_t count;
  double north_m, east_m, down_m, speed_mps;
} auvlos_link_waypoint_t;

static inline void auvlos_link_pack_waypoint(const auvlos_link_waypoint_t* m, uint8_t* out) {
  auvlos_link_put_u16(out + 0, m->index);
  auvlos_link_put_u16(out + 2, m->count);
  auvlos_link_put_f64(out + 4, m->north_m);
  auvlos_link_put_f64(out + 12, m->east_m);
  auvlos_link_put_f64(out + 20, m->down_m);
  auvlos_link_put_f64(out + 28, m->speed_mps);
}
static inline void auvlos_link_unpack_waypoint(const uint8_t* in, auvlos_link_waypoint_t* m) {
  m->index = auvlos_link_get_u16(in + 0);
  m->count = auvlos_link_get_u16(in + 2);
  m->north_m = auvlos_link_get_f64(in + 4);
  m->east_m = auvlos_link_get_f64(in + 12);
  m->down_m = auvlos_link_get_f64(in + 20);
  m->speed_mps = auvlos_link_get_f64(in + 28);
}

/** START: the control period; tick k runs at time k * period_s. */
typedef struct auvlos_link_start {
  double period_s;
} auvlos_link_start_t;

static inline void auvlos_link_pack_start(const auvlos_link_start_t* m, uint8_t* out) {
  auvlos_link_put_f64(out, m->period_s);
}
static inline void auvlos_link_unpack_start(const uint8_t* in, auvlos_link_start_t* m) {
  m->period_s = auvlos_link_get_f64(in);
}

/** START_ACK: the core's Status (0 = ok) and the stage it belongs to. */
typedef struct auvlos_link_start_ack {
  uint8_t status;      /**< auvlos::Status / auvlos_status_t */
  uint8_t stage;       /**< auvlos_link_start_stage */
  uint16_t waypoints;  /**< waypoints taken */
} auvlos_link_start_ack_t;

static inline void auvlos_link_pack_start_ack(const auvlos_link_start_ack_t* m, uint8_t* out) {
  out[0] = m->status;
  out[1] = m->stage;
  auvlos_link_put_u16(out + 2, m->waypoints);
}
static inline void auvlos_link_unpack_start_ack(const uint8_t* in, auvlos_link_start_ack_t* m) {
  m->status = in[0];
  m->stage = in[1];
  m->waypoints = auvlos_link_get_u16(in + 2);
}

/** NAV: a navigation sample (auvlos::NavState) taken at tick `stamp`. */
typedef struct auvlos_link_nav {
  uint32_t stamp;
  double north_m, east_m, down_m;  /**< position, NED [m] */
  double roll_rad, pitch_rad, heading_rad;
  double surge_mps, sway_mps;      /**< body velocity over ground [m/s] */
  double pitch_rate_radps, yaw_rate_radps;
} auvlos_link_nav_t;

static inline void auvlos_link_pack_nav(const auvlos_link_nav_t* m, uint8_t* out) {
  auvlos_link_put_u32(out + 0, m->stamp);
  auvlos_link_put_u32(out + 4, 0);
  auvlos_link_put_f64(out + 8, m->north_m);
  auvlos_link_put_f64(out + 16, m->east_m);
  auvlos_link_put_f64(out + 24, m->down_m);
  auvlos_link_put_f64(out + 32, m->roll_rad);
  auvlos_link_put_f64(out + 40, m->pitch_rad);
  auvlos_link_put_f64(out + 48, m->heading_rad);
  auvlos_link_put_f64(out + 56, m->surge_mps);
  auvlos_link_put_f64(out + 64, m->sway_mps);
  auvlos_link_put_f64(out + 72, m->pitch_rate_radps);
  auvlos_link_put_f64(out + 80, m->yaw_rate_radps);
}
static inline void auvlos_link_unpack_nav(const uint8_t* in, auvlos_link_nav_t* m) {
  m->stamp = auvlos_link_get_u32(in + 0);
  m->north_m = auvlos_link_get_f64(in + 8);
  m->east_m = auvlos_link_get_f64(in + 16);
  m->down_m = auvlos_link_get_f64(in + 24);
  m->roll_rad = auvlos_link_get_f64(in + 32);
  m->pitch_rad = auvlos_link_get_f64(in + 40);
  m->heading_rad = auvlos_link_get_f64(in + 48);
  m->surge_mps = auvlos_link_get_f64(in + 56);
  m->sway_mps = auvlos_link_get_f64(in + 64);
  m->pitch_rate_radps = auvlos_link_get_f64(in + 72);
  m->yaw_rate_radps = auvlos_link_get_f64(in + 80);
}

/** TICK: run control tick `tick` on the newest NAV sample received. */
typedef struct auvlos_link_tick {
  uint32_t tick;
} auvlos_link_tick_t;

static inline void auvlos_link_pack_tick(const auvlos_link_tick_t* m, uint8_t* out) {
  auvlos_link_put_u32(out, m->tick);
}
static inline void auvlos_link_unpack_tick(const uint8_t* in, auvlos_link_tick_t* m) {
  m->tick = auvlos_link_get_u32(in);
}

/** COMMAND: the result of one tick (auvlos::MissionOutput), its cost, and the image's link
 *  counters (those of the interface the TICK came in on). */
typedef struct auvlos_link_command {
  uint32_t tick;
  uint32_t nav_stamp;        /**< stamp of the sample the tick ran on (AUVLOS_LINK_NO_STAMP: none) */
  uint32_t cost_instructions; /**< instructions of the tick (0: not measured) */
  uint8_t status;            /**< auvlos::Status */
  uint8_t nav_health;        /**< auvlos::NavHealth */
  uint8_t nav_action;        /**< auvlos::NavAction */
  uint8_t flags;             /**< AUVLOS_LINK_CMD_* */
  uint16_t segment;          /**< active leg */
  uint32_t crc_errors;       /**< the image's parser: refused CRCs */
  uint32_t header_errors;    /**< ... refused types or lengths */
  uint32_t late_samples;     /**< NAV frames that arrived after their tick had run */
  uint32_t skipped_bytes;    /**< ... bytes skipped while resynchronising */
  double rudder_rad, stern_plane_rad, rpm;            /**< saturated commands */
  double heading_ref_rad, pitch_cmd_rad, speed_ref_mps; /**< what the controllers tracked */
  double along_track_m, cross_track_m, vertical_track_m; /**< path-frame errors [m] */
  double lyapunov_m2;
  double nav_fix_age_s;
} auvlos_link_command_t;

static inline void auvlos_link_pack_command(const auvlos_link_command_t* m, uint8_t* out) {
  auvlos_link_put_u32(out + 0, m->tick);
  auvlos_link_put_u32(out + 4, m->nav_stamp);
  auvlos_link_put_u32(out + 8, m->cost_instructions);
  out[12] = m->status;
  out[13] = m->nav_health;
  out[14] = m->nav_action;
  out[15] = m->flags;
  auvlos_link_put_u16(out + 16, m->segment);
  auvlos_link_put_u16(out + 18, 0);
  auvlos_link_put_u32(out + 20, m->crc_errors);
  auvlos_link_put_u32(out + 24, m->header_errors);
  auvlos_link_put_u32(out + 28, m->late_samples);
  auvlos_link_put_u32(out + 32, m->skipped_bytes);
  auvlos_link_put_u32(out + 36, 0);
  auvlos_link_put_f64(out + 40, m->rudder_rad);
  auvlos_link_put_f64(out + 48, m->stern_plane_rad);
  auvlos_link_put_f64(out + 56, m->rpm);
  auvlos_link_put_f64(out + 64, m->heading_ref_rad);
  auvlos_link_put_f64(out + 72, m->pitch_cmd_rad);
  auvlos_link_put_f64(out + 80, m->speed_ref_mps);
  auvlos_link_put_f64(out + 88, m->along_track_m);
  auvlos_link_put_f64(out + 96, m->cross_track_m);
  auvlos_link_put_f64(out + 104, m->vertical_track_m);
  auvlos_link_put_f64(out + 112, m->lyapunov_m2);
  auvlos_link_put_f64(out + 120, m->nav_fix_age_s);
}
static inline void auvlos_link_unpack_command(const uint8_t* in, auvlos_link_command_t* m) {
  m->tick = auvlos_link_get_u32(in + 0);
  m->nav_stamp = auvlos_link_get_u32(in + 4);
  m->cost_instructions = auvlos_link_get_u32(in + 8);
  m->status = in[12];
  m->nav_health = in[13];
  m->nav_action = in[14];
  m->flags = in[15];
  m->segment = auvlos_link_get_u16(in + 16);
  m->crc_errors = auvlos_link_get_u32(in + 20);
  m->header_errors = auvlos_link_get_u32(in + 24);
  m->late_samples = auvlos_link_get_u32(in + 28);
  m->skipped_bytes = auvlos_link_get_u32(in + 32);
  m->rudder_rad = auvlos_link_get_f64(in + 40);
  m->stern_plane_rad = auvlos_link_get_f64(in + 48);
  m->rpm = auvlos_link_get_f64(in + 56);
  m->heading_ref_rad = auvlos_link_get_f64(in + 64);
  m->pitch_cmd_rad = auvlos_link_get_f64(in + 72);
  m->speed_ref_mps = auvlos_link_get_f64(in + 80);
  m->along_track_m = auvlos_link_get_f64(in + 88);
  m->cross_track_m = auvlos_link_get_f64(in + 96);
  m->vertical_track_m = auvlos_link_get_f64(in + 104);
  m->lyapunov_m2 = auvlos_link_get_f64(in + 112);
  m->nav_fix_age_s = auvlos_link_get_f64(in + 120);
}

/** FAULT (test hook): the image obeys it only when its HELLO sets AUVLOS_LINK_HELLO_FAULT_HOOK. */
typedef struct auvlos_link_fault {
  uint8_t kind; /**< AUVLOS_LINK_FAULT_* */
} auvlos_link_fault_t;

static inline void auvlos_link_pack_fault(const auvlos_link_fault_t* m, uint8_t* out) {
  out[0] = m->kind;
  out[1] = 0;
  out[2] = 0;
  out[3] = 0;
}
static inline void auvlos_link_unpack_fault(const uint8_t* in, auvlos_link_fault_t* m) { m->kind = in[0]; }

/* --- mission parameters ------------------------------------------------------------------ */

/* The parameter ids: every field of auvlos::MissionParams (include/auvlos/mission/mission.hpp)
 * in one list, X(id, NAME, member, kind, last), where member is the field's path in
 * MissionParams, kind one of REAL, ENUM (last: its largest enumerator), COUNT (an unsigned
 * integer, last unused). A C image ignores member, kind and last; the C++ side
 * (include/auvlos/link/mission_params.hpp) expands them into the parameter's setter. */
#define AUVLOS_LINK_PARAMS(X)                                                                              \
  X(0, NAV_MAX_SPEED_MPS, navigation.max_speed_mps, REAL, _)                                               \
  X(1, NAV_JUMP_MARGIN_M, navigation.jump_margin_m, REAL, _)                                               \
  X(2, NAV_STILL_TOLERANCE_M, navigation.still_tolerance_m, REAL, _)                                       \
  X(3, NAV_MIN_MOVING_SPEED_MPS, navigation.min_moving_speed_mps, REAL, _)                                 \
  X(4, NAV_STALE_TIME_S, navigation.stale_time_s, REAL, _)                                                 \
  X(5, NAV_CONFIRM_SAMPLES, navigation.confirm_samples, COUNT, _)                              \
  X(6, LOS_LOOKAHEAD_H_M, guidance.lookahead_h_m, REAL, _)                                                 \
  X(7, LOS_LOOKAHEAD_V_M, guidance.lookahead_v_m, REAL, _)                                                 \
  X(8, LOS_VERTICAL_MODE, guidance.vertical_mode, ENUM, VerticalMode::kDecoupled)                          \
  X(9, LOS_H_LAW, guidance.horizontal.law, ENUM, LosLaw::kAdaptive)                                        \
  X(10, LOS_H_INTEGRAL_GAIN, guidance.horizontal.integral_gain, REAL, _)                                   \
  X(11, LOS_H_ADAPTIVE_GAIN, guidance.horizontal.adaptive_gain, REAL, _)                                   \
  X(12, LOS_H_CRAB_BOUND_RAD, guidance.horizontal.crab_bound_rad, REAL, _)                                 \
  X(13, LOS_V_LAW, guidance.vertical.law, ENUM, LosLaw::kAdaptive)                                         \
  X(14, LOS_V_INTEGRAL_GAIN, guidance.vertical.integral_gain, REAL, _)                                     \
  X(15, LOS_V_ADAPTIVE_GAIN, guidance.vertical.adaptive_gain, REAL, _)                                     \
  X(16, LOS_V_CRAB_BOUND_RAD, guidance.vertical.crab_bound_rad, REAL, _)                                   \
  X(17, LOS_MAX_PITCH_RAD, guidance.max_pitch_rad, REAL, _)                                                \
  X(18, LOS_SWITCH_RULE, guidance.switch_rule, ENUM, SwitchRule::kWheelOver)                               \
  X(19, LOS_SWITCH_RADIUS_M, guidance.switch_radius_m, REAL, _)                                            \
  X(20, LOS_TURN_RADIUS_M, guidance.turn_radius_m, REAL, _)                                                \
  X(21, LOS_DEFAULT_SPEED_MPS, guidance.default_speed_mps, REAL, _)                                        \
  X(22, LOS_MAX_TRACK_ERROR_M, guidance.divergence.max_track_error_m, REAL, _)                             \
  X(23, LOS_TRACK_ERROR_TIME_S, guidance.divergence.track_error_time_s, REAL, _)                           \
  X(24, LOS_MIN_PROGRESS_MPS, guidance.divergence.min_progress_mps, REAL, _)                               \
  X(25, LOS_PROGRESS_TIME_S, guidance.divergence.progress_time_s, REAL, _)                                 \
  X(26, LOS_APPROACH_TIME_S, guidance.divergence.approach_time_s, REAL, _)                                 \
  X(27, LOS_TRANSIENT_TIME_S, guidance.divergence.transient_time_s, REAL, _)                               \
  X(28, LINE_APPROACH_ANGLE_RAD, line.approach_angle_rad, REAL, _)                                         \
  X(29, LINE_GAIN_PER_M, line.gain_per_m, REAL, _)                                                         \
  X(30, LINE_LOOKAHEAD_V_M, line.vertical.lookahead_m, REAL, _)                                            \
  X(31, LINE_MAX_PITCH_RAD, line.vertical.max_pitch_rad, REAL, _)                                          \
  X(32, ORBIT_GAIN, orbit.gain, REAL, _)                                                                   \
  X(33, ORBIT_LOOKAHEAD_V_M, orbit.vertical.lookahead_m, REAL, _)                                          \
  X(34, ORBIT_MAX_PITCH_RAD, orbit.vertical.max_pitch_rad, REAL, _)                                        \
  X(35, HEADING_LAW, control.heading_law, ENUM, HeadingLaw::kLqr)                                          \
  X(36, SMC_H_NOMOTO_GAIN_1PS, control.heading_smc.nomoto_gain_1ps, REAL, _)                               \
  X(37, SMC_H_NOMOTO_TIME_CONSTANT_S, control.heading_smc.nomoto_time_constant_s, REAL, _)                 \
  X(38, SMC_H_LAMBDA_RADPS, control.heading_smc.lambda_radps, REAL, _)                                     \
  X(39, SMC_H_DAMPING_GAIN, control.heading_smc.damping_gain, REAL, _)                                     \
  X(40, SMC_H_SWITCHING_GAIN_RADPS, control.heading_smc.switching_gain_radps, REAL, _)                     \
  X(41, SMC_H_BOUNDARY_LAYER_RADPS, control.heading_smc.boundary_layer_radps, REAL, _)                     \
  X(42, SMC_H_BOUNDARY_LAYER, control.heading_smc.boundary_layer, ENUM, BoundaryLayer::kTanh)              \
  X(43, SMC_H_RUDDER_LIMIT_RAD, control.heading_smc.rudder_limit_rad, REAL, _)                             \
  X(44, SMC_H_REF_FREQUENCY_RADPS, control.heading_smc.reference.natural_frequency_radps, REAL, _)         \
  X(45, SMC_H_REF_DAMPING_RATIO, control.heading_smc.reference.damping_ratio, REAL, _)                     \
  X(46, SMC_H_REF_RATE_LIMIT_RADPS, control.heading_smc.reference.rate_limit_radps, REAL, _)               \
  X(47, SMC_H_REF_ACCEL_LIMIT_RADPS2, control.heading_smc.reference.accel_limit_radps2, REAL, _)           \
  X(48, LQR_NOMOTO_GAIN_1PS, control.heading_lqr.nomoto_gain_1ps, REAL, _)                                 \
  X(49, LQR_NOMOTO_TIME_CONSTANT_S, control.heading_lqr.nomoto_time_constant_s, REAL, _)                   \
  X(50, LQR_SAMPLE_TIME_S, control.heading_lqr.sample_time_s, REAL, _)                                     \
  X(51, LQR_Q_HEADING, control.heading_lqr.q_heading_per_rad2, REAL, _)                                    \
  X(52, LQR_Q_RATE, control.heading_lqr.q_rate_per_radps2, REAL, _)                                        \
  X(53, LQR_Q_INTEGRAL, control.heading_lqr.q_integral_per_rad2s2, REAL, _)                                \
  X(54, LQR_R_RUDDER, control.heading_lqr.r_rudder_per_rad2, REAL, _)                                      \
  X(55, LQR_RUDDER_LIMIT_RAD, control.heading_lqr.rudder_limit_rad, REAL, _)                               \
  X(56, LQR_MAX_ITERATIONS, control.heading_lqr.max_iterations, COUNT, _)                                \
  X(57, LQR_TOLERANCE, control.heading_lqr.tolerance, REAL, _)                                             \
  X(58, LQR_GAIN_SOURCE, control.heading_lqr.gain_source, ENUM, LqrGainSource::kGiven)                     \
  X(59, LQR_GAIN_HEADING, control.heading_lqr.gain(0), REAL, _)                                            \
  X(60, LQR_GAIN_RATE, control.heading_lqr.gain(1), REAL, _)                                               \
  X(61, LQR_GAIN_INTEGRAL, control.heading_lqr.gain(2), REAL, _)                                           \
  X(62, LQR_REF_FREQUENCY_RADPS, control.heading_lqr.reference.natural_frequency_radps, REAL, _)           \
  X(63, LQR_REF_DAMPING_RATIO, control.heading_lqr.reference.damping_ratio, REAL, _)                       \
  X(64, LQR_REF_RATE_LIMIT_RADPS, control.heading_lqr.reference.rate_limit_radps, REAL, _)                 \
  X(65, LQR_REF_ACCEL_LIMIT_RADPS2, control.heading_lqr.reference.accel_limit_radps2, REAL, _)             \
  X(66, VERTICAL_CONTROL, control.vertical, ENUM, VerticalControl::kDepth)                                 \
  X(67, DEPTH_LOOK_AHEAD_M, control.depth.look_ahead_m, REAL, _)                                           \
  X(68, DEPTH_MAX_PITCH_RAD, control.depth.max_pitch_rad, REAL, _)                                         \
  X(69, DEPTH_INTEGRAL_GAIN_1PS, control.depth.integral_gain_1ps, REAL, _)                                 \
  X(70, PITCH_GAIN_1PS, control.pitch.pitch_gain_1ps, REAL, _)                                             \
  X(71, PITCH_TIME_CONSTANT_S, control.pitch.pitch_time_constant_s, REAL, _)                               \
  X(72, PITCH_RESTORING_1PS2, control.pitch.restoring_1ps2, REAL, _)                                       \
  X(73, PITCH_LAMBDA_RADPS, control.pitch.lambda_radps, REAL, _)                                           \
  X(74, PITCH_DAMPING_GAIN, control.pitch.damping_gain, REAL, _)                                           \
  X(75, PITCH_SWITCHING_GAIN_RADPS, control.pitch.switching_gain_radps, REAL, _)                           \
  X(76, PITCH_BOUNDARY_LAYER_RADPS, control.pitch.boundary_layer_radps, REAL, _)                           \
  X(77, PITCH_BOUNDARY_LAYER, control.pitch.boundary_layer, ENUM, BoundaryLayer::kTanh)                    \
  X(78, PITCH_STERN_PLANE_LIMIT_RAD, control.pitch.stern_plane_limit_rad, REAL, _)                         \
  X(79, PITCH_REF_FREQUENCY_RADPS, control.pitch.reference.natural_frequency_radps, REAL, _)               \
  X(80, PITCH_REF_DAMPING_RATIO, control.pitch.reference.damping_ratio, REAL, _)                           \
  X(81, PITCH_REF_RATE_LIMIT_RADPS, control.pitch.reference.rate_limit_radps, REAL, _)                     \
  X(82, PITCH_REF_ACCEL_LIMIT_RADPS2, control.pitch.reference.accel_limit_radps2, REAL, _)                 \
  X(83, SPEED_FF_SLOPE_RPM_PER_MPS, control.speed.feedforward_slope_rpm_per_mps, REAL, _)                  \
  X(84, SPEED_FF_OFFSET_RPM, control.speed.feedforward_offset_rpm, REAL, _)                                \
  X(85, SPEED_KP_RPM_PER_MPS, control.speed.kp_rpm_per_mps, REAL, _)                                       \
  X(86, SPEED_KI_RPM_PER_M, control.speed.ki_rpm_per_m, REAL, _)                                           \
  X(87, SPEED_RPM_LIMIT, control.speed.rpm_limit, REAL, _)

/** Parameter ids as constants: AUVLOS_LINK_P_NAV_MAX_SPEED_MPS = 0, ... */
#define AUVLOS_LINK_PARAM_ENUMERATOR(id, name, member, kind, last) AUVLOS_LINK_P_##name = (id),
enum auvlos_link_param_id { AUVLOS_LINK_PARAMS(AUVLOS_LINK_PARAM_ENUMERATOR) AUVLOS_LINK_PARAM_COUNT };
#undef AUVLOS_LINK_PARAM_ENUMERATOR

#ifdef __cplusplus
}
#endif

#endif /* AUVLOS_LINK_LINK_H */
