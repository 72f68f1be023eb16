/* The board side of the firmware-in-the-loop images: what the link needs from a board. The
 * MPS2 implementation (mps2_board.c) drives the peripherals QEMU models on mps2-an386 and
 * mps2-an500; a vehicle port writes its own file with these functions (docs/firmware-in-the-loop.md).
 * Callable from C and C++. */
#ifndef AUVLOS_FW_FIL_BOARD_H
#define AUVLOS_FW_FIL_BOARD_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** The link's two interfaces. */
typedef enum fil_port { FIL_PORT_UART = 0, FIL_PORT_ETHERNET = 1, FIL_PORT_COUNT = 2 } fil_port_t;

/** Start the UART, the Ethernet controller, the tick-cost counter and the watchdog. */
void fil_board_init(void);

/** Received bytes of `port`, at most `capacity`, without waiting. @return bytes written */
size_t fil_board_receive(fil_port_t port, uint8_t* out, size_t capacity);

/** Send `n` bytes (one link frame) on `port`; waits until the interface has taken them. */
void fil_board_send(fil_port_t port, const uint8_t* data, size_t n);

/** Restart the watchdog's count-down (call at least once per watchdog period). */
void fil_board_kick_watchdog(void);

/** Sleep until something may have arrived on a port, or the board's housekeeping timer
 *  (shorter than the watchdog period) fires. */
void fil_board_wait(void);

/** Stop serving anything, the watchdog included, until it resets the board (test hook). */
void fil_board_hang(void);

/** Free-running cost counter, counting down; and its resolution (instructions per count under
 *  QEMU -icount shift=0, 0 when the board does not measure) and clock [Hz]. */
uint32_t fil_board_cost_now(void);
uint32_t fil_board_cost_elapsed(uint32_t start, uint32_t end);
uint32_t fil_board_cost_resolution(void);
uint32_t fil_board_cost_clock_hz(void);
/** Wait for the next edge of the cost counter and return its value, so a measurement starts
 *  on a count boundary (its error is then one count, not two). */
uint32_t fil_board_cost_align(void);

/** Boots since power-on, this one included (kept in RAM the start-up code does not clear). */
uint32_t fil_board_boot_count(void);

#ifdef __cplusplus
}
#endif

#endif /* AUVLOS_FW_FIL_BOARD_H */
