/// @file
/// Build-time configuration of the auvlos core: the assertion hook.
///
/// The core reports data problems (non-finite input, bad parameters) as `Status`
/// values, never through this macro. `AUVLOS_ASSERT` is for programmer errors only
/// (violated preconditions such as an index out of range).
///
/// Firmware can route it anywhere without touching auvlos headers:
///  - define `AUVLOS_ASSERT(cond)` before including any auvlos header, or
///  - define `AUVLOS_ENABLE_ASSERT_HANDLER` and provide
///    `extern "C" void auvlos_assert_handler(const char* expr, const char* file, int line) noexcept;`
/// Without either, assertions compile to nothing (no `__assert_func`, no abort).
#pragma once

#if !defined(AUVLOS_ASSERT)
#if defined(AUVLOS_ENABLE_ASSERT_HANDLER)
extern "C" void auvlos_assert_handler(const char* expr, const char* file, int line) noexcept;
#define AUVLOS_ASSERT(cond) ((cond) ? static_cast<void>(0) : auvlos_assert_handler(#cond, __FILE__, __LINE__))
#else
#define AUVLOS_ASSERT(cond) static_cast<void>(sizeof(cond))
#endif
#endif
