/* Hooks of the auvlos firmware start-up code (startup.c), callable from C and C++. */
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

/** End a QEMU run through semihosting SYS_EXIT: exit code 0 when success != 0, else 1.
 *  Only for images run under a debugger or QEMU; never returns. */
void auvlos_fw_semihost_exit(int success);

/** Write a NUL-terminated string through semihosting SYS_WRITE0 (QEMU: its stdout). */
void auvlos_fw_semihost_write0(const char* text);

/** The line the default fault handler writes through semihosting before it ends the run
 *  (cmake/run_qemu.cmake -DEXPECT_FAULT=ON looks for it; no other output contains it). */
#define AUVLOS_FW_FAULT_MARKER "auvlos_fw: fault (unexpected exception)"

/** Called on any fault or unexpected interrupt. Weak: the default writes
 *  AUVLOS_FW_FAULT_MARKER and ends a QEMU run with a failure (exit code 1); a board image
 *  overrides it (safe actuator state, then reset). */
void auvlos_fw_fault(void);

/** Called with main's return value. Weak: the default ends a QEMU run (0 = success). */
void auvlos_fw_main_returned(int code);

#ifdef __cplusplus
}
#endif
