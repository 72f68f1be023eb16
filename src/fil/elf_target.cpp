/// @file
/// ELF32 section table and ARM build attributes, read with every offset bounds-checked.
#include "auvlos/sim/fil/elf_target.hpp"

#include <stdexcept>

namespace auvlos::sim::fil {
namespace {

constexpr std::uint32_t kShtArmAttributes = 0x70000003u;  // SHT_ARM_ATTRIBUTES
constexpr std::uint16_t kEmArm = 40;                      // EM_ARM
constexpr std::uint16_t kEtExec = 2;                      // ET_EXEC

class Reader {
 public:
  explicit Reader(const std::vector<std::uint8_t>& b) : b_(b) {}
  [[nodiscard]] bool has(std::uint64_t at, std::uint64_t n) const { return at <= b_.size() && n <= b_.size() - at; }
  [[nodiscard]] std::uint32_t u16(std::uint64_t at) const {
    need(at, 2);
    return static_cast<std::uint32_t>(b_[at] | (b_[at + 1] << 8));
  }
  [[nodiscard]] std::uint32_t u32(std::uint64_t at) const {
    need(at, 4);
    return static_cast<std::uint32_t>(b_[at]) | (static_cast<std::uint32_t>(b_[at + 1]) << 8) |
           (static_cast<std::uint32_t>(b_[at + 2]) << 16) | (static_cast<std::uint32_t>(b_[at + 3]) << 24);
  }
  [[nodiscard]] std::uint8_t u8(std::uint64_t at) const {
    need(at, 1);
    return b_[at];
  }
  void need(std::uint64_t at, std::uint64_t n) const {
    if (!has(at, n)) {
      throw std::invalid_argument("malformed ELF file (an offset past its end)");
    }
  }

 private:
  const std::vector<std::uint8_t>& b_;
};

/// ULEB128 at `at` (advanced), within [at, end).
std::uint64_t uleb(const Reader& r, std::uint64_t& at, std::uint64_t end) {
  std::uint64_t v = 0;
  for (int shift = 0; shift < 63; shift += 7) {
    if (at >= end) {
      break;
    }
    const std::uint8_t byte = r.u8(at++);
    v |= static_cast<std::uint64_t>(byte & 0x7Fu) << shift;
    if ((byte & 0x80u) == 0u) {
      return v;
    }
  }
  throw std::invalid_argument("malformed ARM build attributes (a number runs past its section)");
}

/// Skip a NUL-terminated string at `at` within [at, end).
void skipString(const Reader& r, std::uint64_t& at, std::uint64_t end) {
  while (at < end && r.u8(at) != 0u) {
    ++at;
  }
  if (at >= end) {
    throw std::invalid_argument("malformed ARM build attributes (a string runs past its section)");
  }
  ++at;
}

int clampTag(std::uint64_t v) { return v > 0xFFFFu ? 0xFFFF : static_cast<int>(v); }

void readFileAttributes(const Reader& r, std::uint64_t at, std::uint64_t end, ImageAttributes& a) {
  while (at < end) {
    const std::uint64_t tag = uleb(r, at, end);
    // Strings: Tag_CPU_raw_name, Tag_CPU_name, Tag_also_compatible_with, Tag_conformance and
    // the odd tags above 32; Tag_compatibility is a number, then a string; the rest numbers.
    const bool text = tag == 4 || tag == 5 || tag == 65 || tag == 67 || (tag > 32 && tag % 2 == 1);
    if (tag == 32) {
      (void)uleb(r, at, end);
      skipString(r, at, end);
    } else if (text) {
      skipString(r, at, end);
    } else {
      const std::uint64_t v = uleb(r, at, end);
      if (tag == 6) {
        a.cpu_arch = clampTag(v);
      } else if (tag == 7) {
        a.cpu_profile = clampTag(v);
      } else if (tag == 10) {
        a.fp_arch = clampTag(v);
      } else if (tag == 27) {
        a.hard_fp_use = clampTag(v);
      }
    }
  }
}

void readAttributeSection(const Reader& r, std::uint64_t at, std::uint64_t size, ImageAttributes& a) {
  r.need(at, size);
  const std::uint64_t end = at + size;
  if (size == 0 || r.u8(at) != 'A') {
    throw std::invalid_argument("malformed ARM build attributes (not format version 'A')");
  }
  ++at;
  while (at + 4 <= end) {  // subsections: length, vendor, content
    const std::uint64_t len = r.u32(at);
    if (len < 4 || len > end - at) {
      throw std::invalid_argument("malformed ARM build attributes (a subsection length)");
    }
    const std::uint64_t sub_end = at + len;
    std::uint64_t p = at + 4;
    const std::uint64_t vendor = p;
    skipString(r, p, sub_end);
    const bool aeabi = p - vendor == 6 && r.u8(vendor) == 'a' && r.u8(vendor + 1) == 'e' &&
                       r.u8(vendor + 2) == 'a' && r.u8(vendor + 3) == 'b' && r.u8(vendor + 4) == 'i';
    while (aeabi && p + 5 <= sub_end) {  // sub-subsections: tag, size, attributes
      const std::uint64_t kind_at = p;
      const std::uint64_t kind = uleb(r, p, sub_end);
      if (p + 4 > sub_end) {
        throw std::invalid_argument("malformed ARM build attributes (a sub-subsection header)");
      }
      const std::uint64_t sz = r.u32(p);
      if (sz < p + 4 - kind_at || sz > sub_end - kind_at) {
        throw std::invalid_argument("malformed ARM build attributes (a sub-subsection length)");
      }
      if (kind == 1) {  // Tag_File: attributes of the whole file
        readFileAttributes(r, p + 4, kind_at + sz, a);
      }
      p = kind_at + sz;
    }
    at = sub_end;
  }
}

}  // namespace

ImageAttributes readImageAttributes(const std::vector<std::uint8_t>& bytes) {
  const Reader r(bytes);
  if (!r.has(0, 52) || bytes[0] != 0x7F || bytes[1] != 'E' || bytes[2] != 'L' || bytes[3] != 'F') {
    throw std::invalid_argument("not an ELF file");
  }
  if (bytes[4] != 1 || bytes[5] != 1 || r.u16(18) != kEmArm || r.u16(16) != kEtExec) {
    throw std::invalid_argument("not a 32-bit little-endian ARM executable (ELFCLASS32, ELFDATA2LSB, EM_ARM, ET_EXEC)");
  }
  const std::uint64_t shoff = r.u32(32);
  const std::uint64_t shentsize = r.u16(46);
  const std::uint64_t shnum = r.u16(48);
  if (shnum == 0 || shentsize < 40 || !r.has(shoff, shnum * shentsize)) {
    throw std::invalid_argument("malformed ELF file (its section table)");
  }
  ImageAttributes a;
  for (std::uint64_t i = 0; i < shnum; ++i) {
    const std::uint64_t sh = shoff + i * shentsize;
    if (r.u32(sh + 4) == kShtArmAttributes) {
      readAttributeSection(r, r.u32(sh + 16), r.u32(sh + 20), a);
    }
  }
  return a;
}

bool qemuTargetOf(const ImageAttributes& a, QemuTarget& out) {
  constexpr int kArmV7EM = 13;
  constexpr int kProfileM = 'M';
  constexpr int kVfpV4D16 = 6;
  constexpr int kFpV5D16 = 8;
  if (a.cpu_arch != kArmV7EM || a.cpu_profile != kProfileM) {
    return false;
  }
  if (a.fp_arch == kVfpV4D16) {
    out = {"mps2-an386", "cortex-m4"};
    return true;
  }
  if (a.fp_arch == kFpV5D16) {
    out = {"mps2-an500", "cortex-m7"};
    return true;
  }
  return false;
}

}  // namespace auvlos::sim::fil
