/* Start-up code of the auvlos Cortex-M firmware images (ARMv7-M: Cortex-M4F, Cortex-M7).
 *
 * Reset: enable the FPU before any floating-point instruction, copy .data from FLASH to RAM,
 * zero .bss, run the static constructors (__libc_init_array), call main. Faults and
 * unexpected interrupts print AUVLOS_FW_FAULT_MARKER and end a QEMU run through semihosting
 * SYS_EXIT with a failure code, so a test never hangs and a fault is told apart from a main
 * that returned non-zero; on a board without a debugger, override auvlos_fw_fault(). */
#include <stdint.h>

#include "startup.h"

extern uint32_t __data_start__;
extern uint32_t __data_end__;
extern uint32_t __data_load__;
extern uint32_t __bss_start__;
extern uint32_t __bss_end__;
extern uint32_t __stack_top__;

extern void __libc_init_array(void);
extern int main(void);

void Reset_Handler(void);
void Default_Handler(void);
void NMI_Handler(void) __attribute__((weak, alias("Default_Handler")));
void HardFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void MemManage_Handler(void) __attribute__((weak, alias("Default_Handler")));
void BusFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void UsageFault_Handler(void) __attribute__((weak, alias("Default_Handler")));
void SVC_Handler(void) __attribute__((weak, alias("Default_Handler")));
void DebugMon_Handler(void) __attribute__((weak, alias("Default_Handler")));
void PendSV_Handler(void) __attribute__((weak, alias("Default_Handler")));
void SysTick_Handler(void) __attribute__((weak, alias("Default_Handler")));

/* ARMv7-M vector table: initial stack pointer, then the 15 system exceptions. The board's
 * external interrupts are not used by auvlos. KEEP() in the linker script retains it. */
typedef void (*Handler)(void);
struct VectorTable {
  uint32_t* initial_sp;  /* top of the stack */
  Handler system[15];    /* Reset .. SysTick */
};

__attribute__((section(".isr_vector"), used)) const struct VectorTable auvlos_fw_vectors = {
    &__stack_top__,
    {
        Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler, BusFault_Handler,
        UsageFault_Handler, 0, 0, 0, 0, SVC_Handler, DebugMon_Handler, 0, PendSV_Handler,
        SysTick_Handler,
    },
};

/* Called by __libc_init_array; nothing to do without crt0 (-nostartfiles). */
void _init(void) {}
void _fini(void) {}

void auvlos_fw_semihost_exit(int success) {
  /* SYS_EXIT (0x18) with ADP_Stopped_ApplicationExit (QEMU exit code 0) or
   * ADP_Stopped_RunTimeErrorUnknown (exit code 1). */
  register uint32_t op __asm__("r0") = 0x18u;
  register uint32_t reason __asm__("r1") = success ? 0x20026u : 0x20023u;
  __asm__ volatile("bkpt 0xab" : : "r"(op), "r"(reason) : "memory");
  for (;;) {
  }
}

void auvlos_fw_semihost_write0(const char* text) {
  /* SYS_WRITE0 (0x04): write a NUL-terminated string to the debug console. */
  register uint32_t op __asm__("r0") = 0x04u;
  register const char* arg __asm__("r1") = text;
  __asm__ volatile("bkpt 0xab" : "+r"(op) : "r"(arg) : "memory");
}

__attribute__((weak)) void auvlos_fw_fault(void) {
  auvlos_fw_semihost_write0(AUVLOS_FW_FAULT_MARKER "\n");
  auvlos_fw_semihost_exit(0);
}

__attribute__((weak)) void auvlos_fw_main_returned(int code) { auvlos_fw_semihost_exit(code == 0); }

void Default_Handler(void) { auvlos_fw_fault(); }

void Reset_Handler(void) {
  /* CPACR: full access to CP10 and CP11 (the FPU). */
  volatile uint32_t* const cpacr = (volatile uint32_t*)0xE000ED88u;
  *cpacr |= 0xFu << 20;
  __asm__ volatile("dsb\n\tisb" ::: "memory");

  const uint32_t* src = &__data_load__;
  for (uint32_t* dst = &__data_start__; dst < &__data_end__; ++dst, ++src) {
    *dst = *src;
  }
  for (uint32_t* dst = &__bss_start__; dst < &__bss_end__; ++dst) {
    *dst = 0u;
  }
  __libc_init_array();
  auvlos_fw_main_returned(main());
  for (;;) {
  }
}
