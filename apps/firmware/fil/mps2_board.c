/* board.h for the Arm MPS2 boards as QEMU models them (mps2-an386: Cortex-M4, mps2-an500:
 * Cortex-M7), the peripherals at the addresses of both:
 *  - UART0, CMSDK APB UART at 0x40004000 (QEMU: -serial; one-byte receive buffer);
 *  - the Ethernet controller, SMSC LAN9118/LAN9220, at FIL_ETH_BASE (0x40200000 on AN386,
 *    0xA0000000 on AN500; QEMU: -nic), link frames carried as the payload of EtherType
 *    0x88B5 packets (IEEE 802 local experimental);
 *  - the CMSDK APB watchdog at 0x40008000: a 100 ms count-down, interrupt (NMI) on the first
 *    expiry, board reset on the second;
 *  - CMSDK APB timer 0 at 0x40000000, every 10 ms: wakes the idle loop so that it kicks the
 *    watchdog while the link is silent. Between frames the core sleeps (WFI) with interrupts
 *    masked: a pending UART, Ethernet or timer interrupt wakes it, no handler runs;
 *  - SysTick clocked from the 25 MHz board clock as the tick-cost counter: one count per 40
 *    instructions under QEMU's -icount shift=0 (1 ns per instruction).
 * Boot count in a .noinit variable, which the start-up code does not clear. A fault resets
 * the board (SYSRESETREQ). */
#include <stdint.h>
#include <string.h>

#include "auvlos/link/link.h"
#include "common/startup.h"
#include "fil/board.h"

/* Largest link frame sent in one packet. */
#define AUVLOS_FIL_MAX_SEND AUVLOS_LINK_MAX_FRAME

#ifndef FIL_ETH_BASE
#error "FIL_ETH_BASE: the Ethernet controller's address (0x40200000 on mps2-an386, 0xA0000000 on mps2-an500)"
#endif

#define FIL_BOARD_CLOCK_HZ 25000000u
#define FIL_INSTRUCTIONS_PER_COUNT 40u /* QEMU -icount shift=0 at the 25 MHz board clock */
#define FIL_WATCHDOG_PERIOD_COUNTS (FIL_BOARD_CLOCK_HZ / 10u) /* 100 ms */
#define FIL_HOUSEKEEPING_COUNTS (FIL_BOARD_CLOCK_HZ / 100u)  /* 10 ms */

#define REG(addr) (*(volatile uint32_t*)(uintptr_t)(addr))

/* CMSDK APB UART */
#define UART0_BASE 0x40004000u
#define UART_DATA REG(UART0_BASE + 0x000u)
#define UART_STATE REG(UART0_BASE + 0x004u)
#define UART_CTRL REG(UART0_BASE + 0x008u)
#define UART_INTCLEAR REG(UART0_BASE + 0x00Cu)
#define UART_BAUDDIV REG(UART0_BASE + 0x010u)
#define UART_STATE_TXFULL 0x1u
#define UART_STATE_RXFULL 0x2u

/* LAN9118 */
#define ETH_RX_DATA REG(FIL_ETH_BASE + 0x00u)
#define ETH_TX_DATA REG(FIL_ETH_BASE + 0x20u)
#define ETH_RX_STATUS REG(FIL_ETH_BASE + 0x40u)
#define ETH_IRQ_CFG REG(FIL_ETH_BASE + 0x54u)
#define ETH_INT_STS REG(FIL_ETH_BASE + 0x58u)
#define ETH_INT_EN REG(FIL_ETH_BASE + 0x5Cu)
#define ETH_INT_RSFL 0x8u /* receive status FIFO level: a packet arrived */
#define ETH_BYTE_TEST REG(FIL_ETH_BASE + 0x64u)
#define ETH_TX_CFG REG(FIL_ETH_BASE + 0x70u)
#define ETH_HW_CFG REG(FIL_ETH_BASE + 0x74u)
#define ETH_RX_FIFO_INF REG(FIL_ETH_BASE + 0x7Cu)
#define ETH_TX_FIFO_INF REG(FIL_ETH_BASE + 0x80u)
#define ETH_PMT_CTRL REG(FIL_ETH_BASE + 0x84u)
#define ETH_MAC_CSR_CMD REG(FIL_ETH_BASE + 0xA4u)
#define ETH_MAC_CSR_DATA REG(FIL_ETH_BASE + 0xA8u)
#define ETH_MAC_CR 1u
#define ETH_MAC_ADDRH 2u
#define ETH_MAC_ADDRL 3u
#define ETH_MAC_CR_TXEN 0x08u
#define ETH_MAC_CR_RXEN 0x04u
#define ETH_TYPE_HI 0x88u /* EtherType 0x88B5, IEEE 802 local experimental 1 */
#define ETH_TYPE_LO 0xB5u
#define ETH_HEADER_BYTES 14u
#define ETH_MAX_PACKET 1536u

/* CMSDK APB watchdog */
#define WDOG_BASE 0x40008000u
#define WDOG_LOAD REG(WDOG_BASE + 0x000u)
#define WDOG_CONTROL REG(WDOG_BASE + 0x008u)
#define WDOG_INTCLR REG(WDOG_BASE + 0x00Cu)
#define WDOG_LOCK REG(WDOG_BASE + 0xC00u)
#define WDOG_UNLOCK_KEY 0x1ACCE551u

/* CMSDK APB timer 0 */
#define TIMER0_BASE 0x40000000u
#define TIMER0_CTRL REG(TIMER0_BASE + 0x000u)
#define TIMER0_VALUE REG(TIMER0_BASE + 0x004u)
#define TIMER0_RELOAD REG(TIMER0_BASE + 0x008u)
#define TIMER0_INTCLEAR REG(TIMER0_BASE + 0x00Cu)

/* NVIC: set-enable and clear-pending of the external interrupts 0..63 */
#define NVIC_ISER(i) REG(0xE000E100u + 4u * (i))
#define NVIC_ICPR(i) REG(0xE000E280u + 4u * (i))

/* SysTick */
#define SYST_CSR REG(0xE000E010u)
#define SYST_RVR REG(0xE000E014u)
#define SYST_CVR REG(0xE000E018u)
#define SYST_MASK 0x00FFFFFFu

static const uint8_t kOwnMac[6] = {0x02u, 0x00u, 0x00u, 0x00u, 0xA0u, 0x01u};

static uint32_t g_boot_magic __attribute__((section(".noinit")));
static uint32_t g_boot_count __attribute__((section(".noinit")));
#define FIL_BOOT_MAGIC 0xB007C0DEu

/* The packet being read out of the Ethernet controller. */
static uint32_t g_packet_words[ETH_MAX_PACKET / 4u];
static size_t g_packet_bytes;  /* link bytes of the packet (after the Ethernet header) */
static size_t g_packet_read;   /* of them, handed out */

static uint32_t mac_read(uint32_t reg) {
  while ((ETH_MAC_CSR_CMD & 0x80000000u) != 0u) {
  }
  ETH_MAC_CSR_CMD = 0xC0000000u | reg; /* busy, read */
  while ((ETH_MAC_CSR_CMD & 0x80000000u) != 0u) {
  }
  return ETH_MAC_CSR_DATA;
}

static void mac_write(uint32_t reg, uint32_t value) {
  while ((ETH_MAC_CSR_CMD & 0x80000000u) != 0u) {
  }
  ETH_MAC_CSR_DATA = value;
  ETH_MAC_CSR_CMD = 0x80000000u | reg; /* busy, write */
  while ((ETH_MAC_CSR_CMD & 0x80000000u) != 0u) {
  }
}

static void eth_init(void) {
  if (ETH_BYTE_TEST != 0x87654321u) {
    return; /* no controller here: the Ethernet port stays silent */
  }
  ETH_HW_CFG = 1u; /* soft reset */
  while ((ETH_HW_CFG & 1u) != 0u) {
  }
  while ((ETH_PMT_CTRL & 1u) == 0u) { /* READY */
  }
  mac_write(ETH_MAC_ADDRL, (uint32_t)kOwnMac[0] | ((uint32_t)kOwnMac[1] << 8) | ((uint32_t)kOwnMac[2] << 16) |
                               ((uint32_t)kOwnMac[3] << 24));
  mac_write(ETH_MAC_ADDRH, (uint32_t)kOwnMac[4] | ((uint32_t)kOwnMac[5] << 8));
  /* Own address and broadcast; not promiscuous. */
  mac_write(ETH_MAC_CR, (mac_read(ETH_MAC_CR) & ~0x00040000u) | ETH_MAC_CR_TXEN | ETH_MAC_CR_RXEN);
  ETH_TX_CFG = 0x6u; /* TX_ON, TXSAO: the transmit status FIFO may overrun (never read) */
  ETH_INT_EN = ETH_INT_RSFL;
  ETH_IRQ_CFG = 0x111u; /* IRQ_EN, active high, push-pull */
}

void fil_board_init(void) {
  if (g_boot_magic != FIL_BOOT_MAGIC) {
    g_boot_magic = FIL_BOOT_MAGIC;
    g_boot_count = 0u;
  }
  ++g_boot_count;

  UART_BAUDDIV = FIL_BOARD_CLOCK_HZ / 115200u;
  UART_CTRL = 0xBu; /* TX_EN | RX_EN | RX_INTEN */
  eth_init();

  SYST_CSR = 0u;
  SYST_RVR = SYST_MASK;
  SYST_CVR = 0u;
  SYST_CSR = 0x5u; /* CLKSOURCE = processor clock, ENABLE, no interrupt */

  WDOG_LOCK = WDOG_UNLOCK_KEY;
  WDOG_LOAD = FIL_WATCHDOG_PERIOD_COUNTS;
  WDOG_CONTROL = 0x3u; /* INTEN (NMI at the first expiry), RESEN (reset at the second) */

  TIMER0_RELOAD = FIL_HOUSEKEEPING_COUNTS;
  TIMER0_VALUE = FIL_HOUSEKEEPING_COUNTS;
  TIMER0_CTRL = 0x9u; /* enable, interrupt */

  /* Interrupts only wake the core from WFI: they stay masked, no handler runs. */
  __asm__ volatile("cpsid i" ::: "memory");
  NVIC_ISER(0) = 0xFFFFFFFFu;
  NVIC_ISER(1) = 0xFFFFFFFFu;
}

static void clear_wake_sources(void) {
  ETH_INT_STS = ETH_INT_RSFL;
  UART_INTCLEAR = 0xFu;
  TIMER0_INTCLEAR = 1u;
  NVIC_ICPR(0) = 0xFFFFFFFFu;
  NVIC_ICPR(1) = 0xFFFFFFFFu;
}

void fil_board_wait(void) {
  /* A source that fired after the last poll is still pending: WFI returns at once. */
  __asm__ volatile("dsb\n\twfi" ::: "memory");
  clear_wake_sources();
}

void fil_board_hang(void) {
  for (;;) {
    __asm__ volatile("wfi" ::: "memory"); /* the timer wakes it; nothing kicks the watchdog */
    clear_wake_sources();
  }
}

/* The watchdog's first expiry: a vehicle would put its actuators in a safe state here; the
 * reset follows at the second expiry unless the board is kicked again. */
void NMI_Handler(void) {}

void fil_board_kick_watchdog(void) { WDOG_INTCLR = 1u; }

/* A fault (startup.c's handlers): reset the board, as a vehicle would after putting its
 * actuators in a safe state; the host sees the new HELLO and sets the mission up again. */
void auvlos_fw_fault(void) {
  REG(0xE000ED0Cu) = 0x05FA0004u; /* AIRCR: VECTKEY | SYSRESETREQ */
  for (;;) {
  }
}

static size_t eth_receive(uint8_t* out, size_t capacity) {
  size_t n = 0;
  while (n < capacity) {
    if (g_packet_read < g_packet_bytes) {
      const uint8_t* bytes = (const uint8_t*)g_packet_words + ETH_HEADER_BYTES;
      size_t k = g_packet_bytes - g_packet_read;
      if (k > capacity - n) {
        k = capacity - n;
      }
      memcpy(out + n, bytes + g_packet_read, k);
      g_packet_read += k;
      n += k;
      continue;
    }
    if (((ETH_RX_FIFO_INF >> 16) & 0xFFu) == 0u) {
      break; /* no packet waiting */
    }
    {
      const uint32_t status = ETH_RX_STATUS;
      const uint32_t length = (status >> 16) & 0x3FFFu; /* with the 4-byte frame check sequence */
      const uint32_t words = (length + 3u) / 4u;
      uint32_t i;
      for (i = 0; i < words; ++i) {
        const uint32_t w = ETH_RX_DATA;
        if (i < ETH_MAX_PACKET / 4u) {
          g_packet_words[i] = w;
        }
      }
      g_packet_read = 0;
      g_packet_bytes = 0;
      if (length >= ETH_HEADER_BYTES + 4u && length <= ETH_MAX_PACKET && (status & 0x8000u) == 0u) {
        const uint8_t* bytes = (const uint8_t*)g_packet_words;
        if (bytes[12] == ETH_TYPE_HI && bytes[13] == ETH_TYPE_LO) {
          g_packet_bytes = length - 4u - ETH_HEADER_BYTES;
        }
      }
    }
  }
  return n;
}

static void eth_send(const uint8_t* data, size_t n) {
  uint8_t packet[ETH_HEADER_BYTES + AUVLOS_FIL_MAX_SEND];
  uint32_t word = 0;
  size_t total;
  size_t i;
  if (ETH_BYTE_TEST != 0x87654321u || n > AUVLOS_FIL_MAX_SEND) {
    return;
  }
  memset(packet, 0xFF, 6); /* broadcast */
  memcpy(packet + 6, kOwnMac, 6);
  packet[12] = ETH_TYPE_HI;
  packet[13] = ETH_TYPE_LO;
  memcpy(packet + ETH_HEADER_BYTES, data, n);
  total = ETH_HEADER_BYTES + n;
  while ((ETH_TX_FIFO_INF & 0xFFFFu) < total + 8u) { /* TDFREE: room for the commands and data */
  }
  ETH_TX_DATA = (1u << 13) | (1u << 12) | (uint32_t)total; /* command A: first and last segment */
  ETH_TX_DATA = ((uint32_t)total << 16) | (uint32_t)total; /* command B: tag, packet length */
  for (i = 0; i < total; ++i) {
    word |= (uint32_t)packet[i] << (8u * (i % 4u));
    if (i % 4u == 3u || i + 1u == total) {
      ETH_TX_DATA = word;
      word = 0;
    }
  }
}

size_t fil_board_receive(fil_port_t port, uint8_t* out, size_t capacity) {
  size_t n = 0;
  if (port == FIL_PORT_ETHERNET) {
    return eth_receive(out, capacity);
  }
  while (n < capacity && (UART_STATE & UART_STATE_RXFULL) != 0u) {
    out[n++] = (uint8_t)UART_DATA;
  }
  return n;
}

void fil_board_send(fil_port_t port, const uint8_t* data, size_t n) {
  size_t i;
  if (port == FIL_PORT_ETHERNET) {
    eth_send(data, n);
    return;
  }
  for (i = 0; i < n; ++i) {
    while ((UART_STATE & UART_STATE_TXFULL) != 0u) {
    }
    UART_DATA = data[i];
  }
}

uint32_t fil_board_cost_now(void) { return SYST_CVR; }
uint32_t fil_board_cost_elapsed(uint32_t start, uint32_t end) { return (start - end) & SYST_MASK; }
uint32_t fil_board_cost_resolution(void) { return FIL_INSTRUCTIONS_PER_COUNT; }
uint32_t fil_board_cost_clock_hz(void) { return FIL_BOARD_CLOCK_HZ; }
uint32_t fil_board_cost_align(void) {
  const uint32_t t0 = SYST_CVR;
  uint32_t t = t0;
  while (t == t0) {
    t = SYST_CVR;
  }
  return t;
}
uint32_t fil_board_boot_count(void) { return g_boot_count; }
