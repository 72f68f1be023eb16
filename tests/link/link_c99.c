/* The link header used from C99: a NAV and a COMMAND framed, one corrupted, garbage in
 * front; the parser must deliver the two good frames, count the refused one and read the
 * fields back. Exit status 0 on success, else the number of the failed check. */
#include <string.h>

#include "auvlos/link/link.h"

static int g_failed = 0;
#define EXPECT(n, cond) \
  do {                  \
    if (!(cond) && g_failed == 0) g_failed = (n); \
  } while (0)

int main(void) {
  uint8_t stream[3 * AUVLOS_LINK_MAX_FRAME + 16];
  uint8_t payload[AUVLOS_LINK_MAX_PAYLOAD];
  size_t n = 0;
  size_t k;
  auvlos_link_nav_t nav;
  auvlos_link_command_t cmd;
  auvlos_link_parser_t parser;
  auvlos_link_frame_t frame;
  int frames = 0;

  memset(&nav, 0, sizeof nav);
  nav.stamp = 77u;
  nav.north_m = 200.5;
  nav.heading_rad = -1.25;
  memset(&cmd, 0, sizeof cmd);
  cmd.tick = 78u;
  cmd.rpm = 1200.0;
  cmd.flags = AUVLOS_LINK_CMD_SWITCHED;

  for (k = 0; k < 5; ++k) {
    stream[n++] = (uint8_t)(k == 2 ? AUVLOS_LINK_MARKER_0 : 0x00u); /* garbage */
  }
  auvlos_link_pack_nav(&nav, payload);
  n += auvlos_link_encode(stream + n, sizeof stream - n, AUVLOS_LINK_NAV, 1u, payload, AUVLOS_LINK_NAV_BYTES);
  k = n; /* a corrupted copy */
  n += auvlos_link_encode(stream + n, sizeof stream - n, AUVLOS_LINK_NAV, 2u, payload, AUVLOS_LINK_NAV_BYTES);
  stream[k + 20] ^= 0x10u;
  auvlos_link_pack_command(&cmd, payload);
  n += auvlos_link_encode(stream + n, sizeof stream - n, AUVLOS_LINK_COMMAND, 3u, payload, AUVLOS_LINK_COMMAND_BYTES);
  EXPECT(1, n == 5u + 2u * (AUVLOS_LINK_NAV_BYTES + 8u) + AUVLOS_LINK_COMMAND_BYTES + 8u);

  auvlos_link_parser_init(&parser);
  for (k = 0; k < n; ++k) {
    EXPECT(2, auvlos_link_parser_feed(&parser, stream + k, 1) == 1u);
    while (auvlos_link_parser_next(&parser, &frame)) {
      ++frames;
      if (frame.type == AUVLOS_LINK_NAV) {
        auvlos_link_nav_t back;
        auvlos_link_unpack_nav(frame.payload, &back);
        EXPECT(3, frame.seq == 1u && back.stamp == 77u && back.north_m == 200.5 && back.heading_rad == -1.25);
      } else {
        auvlos_link_command_t back;
        EXPECT(4, frame.type == AUVLOS_LINK_COMMAND && frame.seq == 3u);
        auvlos_link_unpack_command(frame.payload, &back);
        EXPECT(5, back.tick == 78u && back.rpm == 1200.0 && back.flags == AUVLOS_LINK_CMD_SWITCHED);
      }
    }
  }
  EXPECT(6, frames == 2);
  EXPECT(7, parser.crc_errors == 1u && parser.frames == 2u);
  EXPECT(8, AUVLOS_LINK_PARAM_COUNT == 88 && AUVLOS_LINK_P_SPEED_RPM_LIMIT == 87);
  return g_failed;
}
