// The host side of firmware in the loop without QEMU: the fault syntax, the image's build
// attributes (a hand-made ARM ELF, every truncation of it and other hostile files), QEMU's
// argument vector, and auvsim's refusals of bad --firmware options (exit 2, nothing written).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "auvlos/sim/fil/elf_target.hpp"
#include "auvlos/sim/fil/firmware_source.hpp"
#include "auvlos/sim/fil/qemu_process.hpp"
#include "sim/sim_test_support.hpp"

namespace fil = auvlos::sim::fil;

namespace {

using Bytes = std::vector<std::uint8_t>;

void put16(Bytes& b, std::size_t at, unsigned v) {
  b[at] = static_cast<std::uint8_t>(v & 0xFFu);
  b[at + 1] = static_cast<std::uint8_t>(v >> 8);
}
void put32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) {
    b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFFu);
  }
}

/// The attribute section's content: 'A', one "aeabi" subsection with a file sub-subsection
/// holding Tag_CPU_name (a string), Tag_CPU_arch, Tag_CPU_arch_profile, Tag_FP_arch, and
/// Tag_ABI_HardFP_use, as GCC writes them.
Bytes attributes(int cpu_arch, int fp_arch) {
  Bytes file{5, '7', 'E', '-', 'M', 0,                       // Tag_CPU_name "7E-M"
             6, static_cast<std::uint8_t>(cpu_arch),         // Tag_CPU_arch
             7, 'M',                                         // Tag_CPU_arch_profile
             10, static_cast<std::uint8_t>(fp_arch),         // Tag_FP_arch
             27, 1,                                          // Tag_ABI_HardFP_use
             34, 1};                                         // an even tag above 32: a number
  Bytes sub{1, 0, 0, 0, 0};  // Tag_File, size (filled below)
  put32(sub, 1, static_cast<std::uint32_t>(sub.size() + file.size()));
  sub.insert(sub.end(), file.begin(), file.end());
  Bytes section{'A', 0, 0, 0, 0, 'a', 'e', 'a', 'b', 'i', 0};
  section.insert(section.end(), sub.begin(), sub.end());
  put32(section, 1, static_cast<std::uint32_t>(section.size() - 1));
  return section;
}

/// A minimal ELF32 ARM executable: the header, the attribute section, a section table of two
/// entries (the null section and SHT_ARM_ATTRIBUTES).
Bytes armElf(int cpu_arch, int fp_arch) {
  Bytes b(52, 0);
  b[0] = 0x7F;
  b[1] = 'E';
  b[2] = 'L';
  b[3] = 'F';
  b[4] = 1;  // ELFCLASS32
  b[5] = 1;  // little-endian
  b[6] = 1;
  put16(b, 16, 2);   // ET_EXEC
  put16(b, 18, 40);  // EM_ARM
  const Bytes attr = attributes(cpu_arch, fp_arch);
  const std::size_t attr_at = b.size();
  b.insert(b.end(), attr.begin(), attr.end());
  while (b.size() % 4 != 0) {
    b.push_back(0);
  }
  const std::size_t shoff = b.size();
  b.resize(shoff + 2 * 40, 0);
  put32(b, shoff + 40 + 4, 0x70000003u);  // sh_type
  put32(b, shoff + 40 + 16, static_cast<std::uint32_t>(attr_at));
  put32(b, shoff + 40 + 20, static_cast<std::uint32_t>(attr.size()));
  put32(b, 32, static_cast<std::uint32_t>(shoff));
  put16(b, 46, 40);  // e_shentsize
  put16(b, 48, 2);   // e_shnum
  return b;
}

std::string writeFile(const std::string& dir, const std::string& name, const Bytes& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                             static_cast<std::streamsize>(bytes.size()));
  return path;
}

}  // namespace

TEST_CASE("a fault is KIND@T, a stuck link KIND@T+D, and nothing else", "[fil]") {
  const fil::LinkFault d = fil::parseLinkFault("drop@30");
  CHECK(d.kind == fil::LinkFault::Kind::kDrop);
  CHECK(d.t_s == 30.0);
  const fil::LinkFault s = fil::parseLinkFault("stuck@60.5+5");
  CHECK(s.kind == fil::LinkFault::Kind::kStuck);
  CHECK(s.t_s == 60.5);
  CHECK(s.duration_s == 5.0);
  CHECK(fil::parseLinkFault("reset@1e2").t_s == 100.0);
  CHECK(fil::parseLinkFault("late@0").kind == fil::LinkFault::Kind::kLate);
  CHECK(fil::parseLinkFault("corrupt@7").kind == fil::LinkFault::Kind::kCorrupt);
  for (const char* bad : {"", "drop", "drop@", "@5", "crash@5", "drop@-1", "drop@nan", "drop@inf", "drop@5s",
                          "drop@1e10", "drop@5+1", "stuck@5", "stuck@5+0", "stuck@5+-1", "stuck@5+inf",
                          "stuck@5+", "DROP@5", "drop@5@6", "drop@ 5"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(fil::parseLinkFault(bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(fil::parseLinkFault("crash@5"), Catch::Matchers::Contains("--firmware-fault 'crash@5': unknown kind"));
}

TEST_CASE("the build attributes name the QEMU machine: Cortex-M4F an386, Cortex-M7 an500", "[fil][elf]") {
  fil::QemuTarget t;
  const fil::ImageAttributes m4 = fil::readImageAttributes(armElf(13, 6));
  CHECK(m4.cpu_arch == 13);
  CHECK(m4.cpu_profile == 'M');
  CHECK(m4.fp_arch == 6);
  CHECK(m4.hard_fp_use == 1);
  REQUIRE(fil::qemuTargetOf(m4, t));
  CHECK(t.machine == "mps2-an386");
  CHECK(t.cpu == "cortex-m4");
  REQUIRE(fil::qemuTargetOf(fil::readImageAttributes(armElf(13, 8)), t));
  CHECK(t.machine == "mps2-an500");
  CHECK(t.cpu == "cortex-m7");
  CHECK_FALSE(fil::qemuTargetOf(fil::readImageAttributes(armElf(10, 6)), t));  // ARMv7-A: no MPS2 machine
  CHECK_FALSE(fil::qemuTargetOf(fil::readImageAttributes(armElf(13, 0)), t));  // no FPU
}

TEST_CASE("a hostile image file is refused with a reason, never read past its end", "[fil][elf]") {
  const Bytes good = armElf(13, 6);
  // Every truncation: refused, or (once the attributes are whole) read; never a crash.
  for (std::size_t n = 0; n < good.size(); ++n) {
    const Bytes cut(good.begin(), good.begin() + static_cast<long>(n));
    CAPTURE(n);
    try {
      (void)fil::readImageAttributes(cut);
    } catch (const std::invalid_argument& e) {
      CHECK(std::string(e.what()).size() > 5);
    }
  }
  CHECK_THROWS_WITH(fil::readImageAttributes(Bytes{}), "not an ELF file");
  Bytes x86 = good;
  put16(x86, 18, 62);  // EM_X86_64
  CHECK_THROWS_WITH(fil::readImageAttributes(x86), Catch::Matchers::Contains("not a 32-bit little-endian ARM executable"));
  Bytes elf64 = good;
  elf64[4] = 2;
  CHECK_THROWS_AS(fil::readImageAttributes(elf64), std::invalid_argument);
  Bytes far = good;
  put32(far, 32, 0xFFFFFFF0u);  // section table beyond the file
  CHECK_THROWS_WITH(fil::readImageAttributes(far), Catch::Matchers::Contains("section table"));
  Bytes huge = good;
  const std::size_t shoff = good.size() - 80;
  put32(huge, shoff + 40 + 20, 0x7FFFFFFFu);  // attribute section larger than the file
  CHECK_THROWS_AS(fil::readImageAttributes(huge), std::invalid_argument);
  Bytes loop = good;  // a subsection length of 0 would loop for ever: refused
  put32(loop, 52 + 1, 0);
  CHECK_THROWS_AS(fil::readImageAttributes(loop), std::invalid_argument);
  // The CPU name's string runs to the end of its section: its NUL (after 'A', the length,
  // "aeabi\0", the tag, the size, the name's tag and "7E-M") and the rest overwritten.
  Bytes unterminated = good;
  for (std::size_t i = 52 + 1 + 4 + 6 + 1 + 4 + 1 + 4; i < 52 + attributes(13, 6).size(); ++i) {
    unterminated[i] = 'x';
  }
  CHECK_THROWS_WITH(fil::readImageAttributes(unterminated), Catch::Matchers::Contains("runs past its section"));
}

TEST_CASE("QEMU's argument vector: sandboxed, no semihosting, the image as one argument", "[fil]") {
  fil::QemuCommand c;
  c.qemu = "/usr/bin/qemu-system-arm";
  c.machine = "mps2-an386";
  c.cpu = "cortex-m4";
  c.image = "/tmp/a b;rm -rf $HOME`x`.elf";
  const std::vector<std::string> eth = fil::qemuArguments(c);
  CHECK(eth.front() == c.qemu);
  CHECK(eth.back() == c.image);  // passed as it is: no shell ever sees it
  const auto has = [](const std::vector<std::string>& a, const std::string& s) {
    return std::find(a.begin(), a.end(), s) != a.end();
  };
  CHECK(has(eth, "-sandbox"));
  CHECK(has(eth, "-nodefaults"));
  CHECK(has(eth, "socket,fd=3"));
  CHECK(has(eth, "shift=0,sleep=on"));
  for (const std::string& a : eth) {
    CHECK(a.find("semihosting") == std::string::npos);
  }
  c.link = fil::QemuLink::kUart;
  const std::vector<std::string> uart = fil::qemuArguments(c);
  CHECK(has(uart, "stdio"));
  CHECK_FALSE(has(uart, "socket,fd=3"));
  CHECK(fil::findProgram("sh").find("/sh") != std::string::npos);
  CHECK(fil::findProgram("auvlos-no-such-program").empty());
  CHECK(fil::findProgram("/auvlos/no/such/program").empty());
}

#ifdef AUVSIM_EXE
namespace {
sim_test::CommandRun auvsimArgs(std::vector<std::string> args) {
  args.insert(args.begin(), AUVSIM_EXE);
  args.emplace_back("--quiet");
  args.emplace_back("--no-plots");
  return sim_test::runArgs(args, "auvsim_fil");
}
}  // namespace

TEST_CASE("auvsim refuses bad firmware options with exit 2 and writes nothing", "[fil][auvsim]") {
  const std::string dir = sim_test::freshDir("auvsim_fil");
  const std::string scenario = sim_test::sourceDir() + "/scenarios/three_wp.yaml";
  const std::string out = dir + "/out";
  const std::string m4 = writeFile(dir, "m4.elf", armElf(13, 6));
  const std::string text = writeFile(dir, "notes.txt", Bytes{'h', 'i', '\n'});
  const std::string a7 = writeFile(dir, "a7.elf", armElf(10, 5));
  const auto [args, fragment] = GENERATE_COPY(table<std::vector<std::string>, std::string>({
      {{"--firmware", dir + "/missing.elf"}, "cannot read the image file"},
      {{"--firmware", text}, "not an ELF file"},
      {{"--firmware", AUVSIM_EXE}, "not a 32-bit little-endian ARM executable"},
      {{"--firmware", a7}, "give --firmware-machine and --firmware-cpu"},
      {{"--firmware", m4, "--firmware-fault", "crash@5"}, "unknown kind"},
      {{"--firmware", m4, "--firmware-fault", "drop@0"}, "inject at T_S >= one control period"},
      {{"--firmware-fault", "drop@5"}, "need --firmware"},
      {{"--firmware", m4, "--firmware-link", "can"}, "--firmware-link"},
      {{"--firmware", m4, "--firmware-machine", "mps2;reboot"}, "a QEMU name of lower-case letters"},
      {{"--firmware", m4, "--firmware-timeout", "0"}, "--firmware-timeout must be in (0, 3600] s"},
      {{"--firmware", m4, "--firmware-budget", "-1"}, "--firmware-budget in [0, 1e12]"},
      {{"--firmware", m4, "--qemu", dir + "/no-qemu"}, "not found"},
  }));
  std::vector<std::string> a{scenario, "--out", out};
  a.insert(a.end(), args.begin(), args.end());
  const sim_test::CommandRun r = auvsimArgs(a);
  CAPTURE(args, r.err);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains(fragment));
  CHECK_FALSE(std::ifstream(out + "/log.csv").good());
  CHECK_FALSE(std::ifstream(out + "/summary.json").good());
}

TEST_CASE("a path-field scenario is refused before QEMU starts", "[fil][auvsim]") {
  const std::string dir = sim_test::freshDir("auvsim_fil_field");
  const std::string m4 = writeFile(dir, "m4.elf", armElf(13, 6));
  const sim_test::CommandRun r = auvsimArgs({sim_test::sourceDir() + "/scenarios/orbit_field.yaml", "--out", dir + "/out",
                                             "--firmware", m4, "--qemu", "/bin/true"});
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matchers::Contains("a path_field scenario cannot be flown over the link"));
}
#endif
