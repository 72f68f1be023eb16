/// @file
/// The QEMU machine a firmware image was built for, read from its ELF file: the ARM build
/// attributes (.ARM.attributes, "aeabi") that the compiler writes from -mcpu/-mfpu.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace auvlos::sim::fil {

/// What the build attributes say about the image's core.
struct ImageAttributes {
  int cpu_arch{-1};     ///< Tag_CPU_arch (13: ARMv7E-M), -1 when absent
  int cpu_profile{-1};  ///< Tag_CPU_arch_profile ('M': microcontroller)
  int fp_arch{-1};      ///< Tag_FP_arch (6: VFPv4-D16, 8: FPv5-D16)
  int hard_fp_use{-1};  ///< Tag_ABI_HardFP_use (1: single precision only)
};

/// The QEMU machine and CPU an image runs on.
struct QemuTarget {
  std::string machine;
  std::string cpu;
};

/// Read the build attributes of an ARM ELF executable held in `bytes`.
/// @throws std::invalid_argument naming what is wrong ("not an ELF file", "not a 32-bit
///         little-endian ARM executable", a malformed section table or attribute section)
ImageAttributes readImageAttributes(const std::vector<std::uint8_t>& bytes);

/// The machine of the attributes: ARMv7E-M with VFPv4-D16 single precision is the Cortex-M4F
/// (mps2-an386, cortex-m4), with FPv5-D16 the Cortex-M7 (mps2-an500, cortex-m7).
/// @return false when the attributes name neither
bool qemuTargetOf(const ImageAttributes& a, QemuTarget& out);

}  // namespace auvlos::sim::fil
