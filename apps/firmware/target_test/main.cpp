// Semihosting test image: runs the comparison table through the firmware tick on the target
// (the core Mission, common/gnc_config.hpp) and prints it (table_format.hpp), then the figures measured on the way:
//  - instructions per tick under `qemu-system-arm -icount shift=0`: SysTick clocked from
//    the 25 MHz board clock (CLKSOURCE = 1) advances once per 40 instructions; each row's
//    tick runs kRepeats times from the same state, minus the same loop around an empty call;
//  - stack high-water mark of one tick, libm included: the free stack is painted before the
//    call and scanned for the deepest overwritten word afterwards.
// Output goes through semihosting SYS_WRITE0; the image links no stdio and no allocator.
#include <cstddef>
#include <cstdint>

#include "common/gnc_table.hpp"
#include "common/startup.h"
#include "common/table_format.hpp"

extern "C" std::uint32_t __stack_bottom__;

namespace {

using Scalar = AUVLOS_FW_SCALAR;
using Loop = auvlos::firmware::GncMission<Scalar>;
using Output = auvlos::MissionOutput<Scalar>;
using Nav = auvlos::NavState<Scalar>;
constexpr Scalar kPeriodS = auvlos::firmware::kControlPeriodS<Scalar>;

constexpr std::uintptr_t kSysTickCsr = 0xE000E010u;  // control and status
constexpr std::uintptr_t kSysTickRvr = 0xE000E014u;  // reload value
constexpr std::uintptr_t kSysTickCvr = 0xE000E018u;  // current value (counts down)
constexpr std::uint32_t kSysTickMask = 0x00FFFFFFu;  // 24-bit counter
constexpr std::uint32_t kInstructionsPerSysTick = 40;  // icount shift=0 at 25 MHz
constexpr std::uint32_t kRepeats = 32;               // ticks per row for the count
constexpr std::uint32_t kStackPaint = 0xA5A5A5A5u;   // pattern of unused stack
constexpr std::uint32_t kKnownLoopIterations = 1000;  // 2 instructions each

volatile std::uint32_t& reg(std::uintptr_t address) noexcept {
  return *reinterpret_cast<volatile std::uint32_t*>(address);
}

void startSysTick() noexcept {
  reg(kSysTickCsr) = 0u;
  reg(kSysTickRvr) = kSysTickMask;
  reg(kSysTickCvr) = 0u;
  reg(kSysTickCsr) = 0x5u;  // CLKSOURCE = processor clock, ENABLE, no interrupt
}

std::uint32_t sysTickNow() noexcept { return reg(kSysTickCvr); }

std::uint32_t elapsedTicks(std::uint32_t start, std::uint32_t end) noexcept {
  return (start - end) & kSysTickMask;
}

// Static storage: zero-initialised, and no large objects on the measured stack.
Loop g_loop;                                     // the loop under test
auvlos::firmware::MissionPath<Scalar> g_mission;     // the demonstration mission

void print(const char* text) noexcept { auvlos_fw_semihost_write0(text); }

void printFigure(const char* name, std::uint32_t value) noexcept {
  char storage[96];
  auvlos::firmware::LineBuffer line(storage, sizeof storage);
  line.put("figure ");
  line.put(name);
  line.put(' ');
  line.putUnsigned(value);
  line.put('\n');
  print(line.c_str());
}

__attribute__((noinline)) Output runTick(Loop& loop, const Nav& nav) noexcept {
  return loop.update(nav, kPeriodS);
}

__attribute__((noinline)) Output runEmpty(Loop& loop, const Nav& nav) noexcept {
  __asm__ volatile("" : : "r"(&loop), "r"(&nav) : "memory");
  return Output{};
}

void consume(const Output& out) noexcept { __asm__ volatile("" : : "r"(&out) : "memory"); }

/// Instructions of kKnownLoopIterations x (subs, bne), measured: checks the SysTick scale.
std::uint32_t knownLoopInstructions() noexcept {
  std::uint32_t n = kKnownLoopIterations;
  const std::uint32_t t0 = sysTickNow();
  __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc");
  return elapsedTicks(t0, sysTickNow()) * kInstructionsPerSysTick;
}

/// Instructions of one tick from `loop`'s state, calibrated; leaves `loop` unchanged.
std::uint32_t tickInstructions(const Loop& loop, const Nav& nav) noexcept {
  std::uint32_t t0 = sysTickNow();
  for (std::uint32_t k = 0; k < kRepeats; ++k) {
    Loop copy = loop;
    consume(runTick(copy, nav));
  }
  const std::uint32_t measured = elapsedTicks(t0, sysTickNow());
  t0 = sysTickNow();
  for (std::uint32_t k = 0; k < kRepeats; ++k) {
    Loop copy = loop;
    consume(runEmpty(copy, nav));
  }
  const std::uint32_t empty = elapsedTicks(t0, sysTickNow());
  const std::uint32_t net = measured > empty ? measured - empty : 0u;
  return (net * kInstructionsPerSysTick + kRepeats / 2) / kRepeats;
}

std::uintptr_t stackPointer() noexcept {
  std::uintptr_t sp = 0;
  __asm__ volatile("mov %0, sp" : "=r"(sp));
  return sp;
}

/// One tick on `loop` (advancing it), with the stack depth it used [bytes].
__attribute__((noinline)) Output tickWithStackDepth(Loop& loop, const Nav& nav,
                                                    std::uint32_t& depth_bytes) noexcept {
  std::uint32_t* const bottom = &__stack_bottom__;
  const std::uintptr_t sp = stackPointer();
  for (std::uint32_t* p = bottom; reinterpret_cast<std::uintptr_t>(p) < sp; ++p) {
    *p = kStackPaint;
  }
  const Output out = runTick(loop, nav);
  const std::uint32_t* p = bottom;
  while (reinterpret_cast<std::uintptr_t>(p) < sp && *p == kStackPaint) {
    ++p;
  }
  depth_bytes = static_cast<std::uint32_t>(sp - reinterpret_cast<std::uintptr_t>(p));
  return out;
}

}  // namespace

int main() {
  using namespace auvlos::firmware;
  startSysTick();

  Loop& loop = g_loop;
  if (makeDemoMission(g_mission) != auvlos::Status::kOk ||
      loop.setParams(tableParams<Scalar>()) != auvlos::Status::kOk ||
      loop.setPath(g_mission) != auvlos::Status::kOk) {
    print("error: demo mission rejected\n");
    return 1;
  }

  char storage[kTableLineCapacity];
  LineBuffer header(storage, sizeof storage);
  formatHeader<Scalar>(header, kTableRows);
  print(header.c_str());

  std::uint32_t max_instructions = 0;
  std::uint32_t sum_instructions = 0;
  std::uint32_t max_stack = 0;
  for (std::size_t i = 0; i < kTableRows; ++i) {
    const Nav nav = toNavState<Scalar>(kTableInputs[i]);
    const std::uint32_t instructions = tickInstructions(loop, nav);
    std::uint32_t stack = 0;
    const Output out = tickWithStackDepth(loop, nav, stack);
    max_instructions = instructions > max_instructions ? instructions : max_instructions;
    sum_instructions += instructions;
    max_stack = stack > max_stack ? stack : max_stack;
    LineBuffer line(storage, sizeof storage);
    formatRow(line, i, out);
    print(line.c_str());
  }

  const std::uint32_t known = knownLoopInstructions();
  printFigure("systick_check_instructions", known);
  printFigure("tick_instructions_max", max_instructions);
  printFigure("tick_instructions_mean",
              (sum_instructions + static_cast<std::uint32_t>(kTableRows / 2)) /
                  static_cast<std::uint32_t>(kTableRows));
  printFigure("tick_stack_painted_bytes", max_stack);
  // The SysTick scale must hold, or the instruction figures mean nothing.
  const std::uint32_t expected = 2 * kKnownLoopIterations;
  if (known + kInstructionsPerSysTick < expected || known > expected + kInstructionsPerSysTick) {
    print("error: SysTick does not count 40 instructions per tick (run with -icount shift=0)\n");
    return 1;
  }
  return 0;
}
