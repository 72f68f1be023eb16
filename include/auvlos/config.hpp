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
///
/// Host test builds check them: with `AUVLOS_ASSERT_ABORT` defined (CMake option
/// `AUVLOS_ASSERTS`, on in the `debug` and `asan` presets) a violated assertion prints
/// `FILE:LINE: AUVLOS_ASSERT(expr) failed` on stderr and aborts. Never for firmware.
#pragma once

#if !defined(AUVLOS_ASSERT)
#if defined(AUVLOS_ENABLE_ASSERT_HANDLER)
extern "C" void auvlos_assert_handler(const char* expr, const char* file, int line) noexcept;
#define AUVLOS_ASSERT(cond) ((cond) ? static_cast<void>(0) : auvlos_assert_handler(#cond, __FILE__, __LINE__))
#elif defined(AUVLOS_ASSERT_ABORT)
#include <cstdio>
#include <cstdlib>
namespace auvlos::detail {
/// A violated assertion in a host test build: where, then abort.
[[noreturn]] inline void assertFailed(const char* expr, const char* file, int line) noexcept {
  std::fprintf(stderr, "%s:%d: AUVLOS_ASSERT(%s) failed\n", file, line, expr);
  std::abort();
}
}  // namespace auvlos::detail
#define AUVLOS_ASSERT(cond) \
  ((cond) ? static_cast<void>(0) : ::auvlos::detail::assertFailed(#cond, __FILE__, __LINE__))
#else
#define AUVLOS_ASSERT(cond) static_cast<void>(sizeof(cond))
#endif
#endif
