/// @file
/// Heap allocations counted by the benchmark app: alloc_counter.cpp replaces the global
/// operator new (every form) with a counting version, so a benchmark can report how many
/// allocations its timed loop made.
#pragma once

#include <cstdint>

namespace auvbench {

/// Number of global operator new calls since the program started (all threads).
std::uint64_t allocationCount() noexcept;

}  // namespace auvbench
