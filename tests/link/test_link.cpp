// The link's frame format (include/auvlos/link/link.h): round trips of every frame type, the
// CRC's guarantees checked exhaustively where they are stated, resynchronisation after
// garbage, and the parameter list of mission_link.hpp against MissionParams.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include "auvlos/link/link.h"
#include "auvlos/link/mission_link.hpp"

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes frame(std::uint8_t type, std::uint16_t seq, const Bytes& payload) {
  Bytes out(AUVLOS_LINK_MAX_FRAME);
  const std::size_t n = auvlos_link_encode(out.data(), out.size(), type, seq, payload.data(), payload.size());
  out.resize(n);
  return out;
}

/// Every frame the parser delivers from `stream`, fed in chunks of `chunk` bytes.
struct Parsed {
  std::vector<Bytes> frames;  ///< type, length, seq (LE) and payload of each
  auvlos_link_parser_t parser{};
};

Parsed parseAll(const Bytes& stream, std::size_t chunk = 1) {
  Parsed r;
  auvlos_link_parser_init(&r.parser);
  std::size_t at = 0;
  while (at < stream.size()) {
    const std::size_t n = std::min(chunk, stream.size() - at);
    const std::size_t taken = auvlos_link_parser_feed(&r.parser, stream.data() + at, n);
    at += taken;
    auvlos_link_frame_t f{};
    while (auvlos_link_parser_next(&r.parser, &f) == 1) {
      Bytes b{f.type, f.length, static_cast<std::uint8_t>(f.seq & 0xFFu), static_cast<std::uint8_t>(f.seq >> 8)};
      b.insert(b.end(), f.payload, f.payload + f.length);
      r.frames.push_back(b);
    }
  }
  return r;
}

Bytes navPayload(double base) {
  auvlos_link_nav_t m{};
  m.stamp = 123456789u;
  m.north_m = base;
  m.east_m = -base * 0.5;
  m.down_m = 12.25;
  m.roll_rad = -0.0;
  m.pitch_rad = std::numeric_limits<double>::denorm_min();
  m.heading_rad = 3.0;
  m.surge_mps = 1.3;
  m.sway_mps = -0.01;
  m.pitch_rate_radps = std::numeric_limits<double>::infinity();
  m.yaw_rate_radps = std::nan("0x5");
  Bytes p(AUVLOS_LINK_NAV_BYTES);
  auvlos_link_pack_nav(&m, p.data());
  return p;
}

std::uint64_t bitsOf(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

TEST_CASE("the CRC is CRC-16/CCITT-FALSE: check value 0x29B1 of the ASCII digits 1 to 9", "[link]") {
  // The catalogue's check value of CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no
  // reflection, no final XOR), independent of this implementation.
  const char* text = "123456789";
  CHECK(auvlos_link_crc16(0xFFFFu, reinterpret_cast<const std::uint8_t*>(text), 9) == 0x29B1u);
}

TEST_CASE("every frame type survives encode and parse with its fields bit for bit", "[link]") {
  auvlos_link_hello_t hello{};
  hello.version = AUVLOS_LINK_VERSION;
  hello.scalar_bytes = 8;
  hello.flags = AUVLOS_LINK_HELLO_FAULT_HOOK;
  hello.max_waypoints = 8;
  hello.param_count = AUVLOS_LINK_PARAM_COUNT;
  hello.boot_count = 0xDEADBEEFu;
  hello.cost_clock_hz = 25000000u;
  hello.cost_resolution = 40u;
  std::strncpy(hello.name, "auvlos-fw-m7", sizeof hello.name);
  Bytes p(AUVLOS_LINK_HELLO_BYTES);
  auvlos_link_pack_hello(&hello, p.data());
  const Parsed h = parseAll(frame(AUVLOS_LINK_HELLO, 0xBEEF, p));
  REQUIRE(h.frames.size() == 1);
  auvlos_link_hello_t back{};
  auvlos_link_unpack_hello(h.frames[0].data() + 4, &back);
  CHECK(back.version == hello.version);
  CHECK(back.scalar_bytes == 8);
  CHECK(back.flags == hello.flags);
  CHECK(back.max_waypoints == 8);
  CHECK(back.param_count == AUVLOS_LINK_PARAM_COUNT);
  CHECK(back.boot_count == 0xDEADBEEFu);
  CHECK(back.cost_clock_hz == 25000000u);
  CHECK(back.cost_resolution == 40u);
  CHECK(std::memcmp(back.name, hello.name, sizeof hello.name) == 0);
  CHECK(h.frames[0][2] == 0xEF);
  CHECK(h.frames[0][3] == 0xBE);

  const Parsed n = parseAll(frame(AUVLOS_LINK_NAV, 7, navPayload(-1234.5678)));
  REQUIRE(n.frames.size() == 1);
  auvlos_link_nav_t nav{};
  auvlos_link_unpack_nav(n.frames[0].data() + 4, &nav);
  auvlos_link_nav_t want{};
  auvlos_link_unpack_nav(navPayload(-1234.5678).data(), &want);
  CHECK(nav.stamp == 123456789u);
  for (const auto& [a, b] : {std::pair{nav.north_m, want.north_m}, std::pair{nav.roll_rad, want.roll_rad},
                             std::pair{nav.pitch_rad, want.pitch_rad}, std::pair{nav.pitch_rate_radps, want.pitch_rate_radps},
                             std::pair{nav.yaw_rate_radps, want.yaw_rate_radps}}) {
    CHECK(bitsOf(a) == bitsOf(b));  // -0, denormals, inf and NaN payloads included
  }
  CHECK(bitsOf(nav.roll_rad) == bitsOf(-0.0));

  auvlos_link_command_t cmd{};
  cmd.tick = 4000000000u;
  cmd.nav_stamp = AUVLOS_LINK_NO_STAMP;
  cmd.cost_instructions = 1825;
  cmd.status = 6;
  cmd.nav_health = 2;
  cmd.nav_action = 1;
  cmd.flags = AUVLOS_LINK_CMD_FINISHED | AUVLOS_LINK_CMD_RPM_SATURATED;
  cmd.segment = 65535;
  cmd.crc_errors = 1;
  cmd.header_errors = 2;
  cmd.late_samples = 3;
  cmd.skipped_bytes = 4;
  cmd.rudder_rad = -0.26179938779914941;
  cmd.rpm = 1525.0;
  cmd.nav_fix_age_s = 0.02;
  Bytes cp(AUVLOS_LINK_COMMAND_BYTES);
  auvlos_link_pack_command(&cmd, cp.data());
  const Parsed c = parseAll(frame(AUVLOS_LINK_COMMAND, 1, cp));
  REQUIRE(c.frames.size() == 1);
  auvlos_link_command_t cb{};
  auvlos_link_unpack_command(c.frames[0].data() + 4, &cb);
  CHECK(cb.tick == cmd.tick);
  CHECK(cb.nav_stamp == cmd.nav_stamp);
  CHECK(cb.cost_instructions == 1825u);
  CHECK(cb.status == 6);
  CHECK(cb.nav_health == 2);
  CHECK(cb.nav_action == 1);
  CHECK(cb.flags == cmd.flags);
  CHECK(cb.segment == 65535);
  CHECK(cb.crc_errors == 1u);
  CHECK(cb.header_errors == 2u);
  CHECK(cb.late_samples == 3u);
  CHECK(cb.skipped_bytes == 4u);
  CHECK(bitsOf(cb.rudder_rad) == bitsOf(cmd.rudder_rad));
  CHECK(cb.rpm == 1525.0);
  CHECK(cb.nav_fix_age_s == 0.02);

  auvlos_link_waypoint_t wp{3, 4, 550.0, 150.0, 15.0, 1.3};
  Bytes wpp(AUVLOS_LINK_WAYPOINT_BYTES);
  auvlos_link_pack_waypoint(&wp, wpp.data());
  auvlos_link_waypoint_t wb{};
  const Parsed w = parseAll(frame(AUVLOS_LINK_WAYPOINT, 2, wpp));
  REQUIRE(w.frames.size() == 1);
  auvlos_link_unpack_waypoint(w.frames[0].data() + 4, &wb);
  CHECK((wb.index == 3 && wb.count == 4 && wb.north_m == 550.0 && wb.east_m == 150.0 && wb.down_m == 15.0 &&
         wb.speed_mps == 1.3));

  auvlos_link_param_t prm{87, 1525.0};
  Bytes pp(AUVLOS_LINK_PARAM_BYTES);
  auvlos_link_pack_param(&prm, pp.data());
  auvlos_link_param_t pb{};
  auvlos_link_unpack_param(parseAll(frame(AUVLOS_LINK_PARAM, 3, pp)).frames.at(0).data() + 4, &pb);
  CHECK((pb.id == 87 && pb.value == 1525.0));

  auvlos_link_param_ack_t ack{87, AUVLOS_LINK_PARAM_BAD_VALUE};
  Bytes ap(AUVLOS_LINK_PARAM_ACK_BYTES);
  auvlos_link_pack_param_ack(&ack, ap.data());
  auvlos_link_param_ack_t ab{};
  auvlos_link_unpack_param_ack(parseAll(frame(AUVLOS_LINK_PARAM_ACK, 3, ap)).frames.at(0).data() + 4, &ab);
  CHECK((ab.id == 87 && ab.result == AUVLOS_LINK_PARAM_BAD_VALUE));

  auvlos_link_start_t st{0.02};
  Bytes sp(AUVLOS_LINK_START_BYTES);
  auvlos_link_pack_start(&st, sp.data());
  auvlos_link_start_t sb{};
  auvlos_link_unpack_start(parseAll(frame(AUVLOS_LINK_START, 4, sp)).frames.at(0).data() + 4, &sb);
  CHECK(sb.period_s == 0.02);

  auvlos_link_start_ack_t sa{12, AUVLOS_LINK_START_PARAMETERS, 4};
  Bytes sap(AUVLOS_LINK_START_ACK_BYTES);
  auvlos_link_pack_start_ack(&sa, sap.data());
  auvlos_link_start_ack_t sab{};
  auvlos_link_unpack_start_ack(parseAll(frame(AUVLOS_LINK_START_ACK, 4, sap)).frames.at(0).data() + 4, &sab);
  CHECK((sab.status == 12 && sab.stage == AUVLOS_LINK_START_PARAMETERS && sab.waypoints == 4));

  auvlos_link_tick_t tk{0xFFFFFFFEu};
  Bytes tp(AUVLOS_LINK_TICK_BYTES);
  auvlos_link_pack_tick(&tk, tp.data());
  auvlos_link_tick_t tb{};
  auvlos_link_unpack_tick(parseAll(frame(AUVLOS_LINK_TICK, 5, tp)).frames.at(0).data() + 4, &tb);
  CHECK(tb.tick == 0xFFFFFFFEu);

  auvlos_link_fault_t fl{AUVLOS_LINK_FAULT_HANG};
  Bytes fp(AUVLOS_LINK_FAULT_BYTES);
  auvlos_link_pack_fault(&fl, fp.data());
  auvlos_link_fault_t fb{};
  auvlos_link_unpack_fault(parseAll(frame(AUVLOS_LINK_FAULT, 6, fp)).frames.at(0).data() + 4, &fb);
  CHECK(fb.kind == AUVLOS_LINK_FAULT_HANG);
}

TEST_CASE("the encoder refuses an unknown type, a wrong payload length and a short buffer", "[link]") {
  std::array<std::uint8_t, AUVLOS_LINK_MAX_FRAME> out{};
  const Bytes nav = navPayload(1.0);
  CHECK(auvlos_link_encode(out.data(), out.size(), 0x7F, 0, nav.data(), nav.size()) == 0u);
  CHECK(auvlos_link_encode(out.data(), out.size(), AUVLOS_LINK_NAV, 0, nav.data(), nav.size() - 1) == 0u);
  CHECK(auvlos_link_encode(out.data(), AUVLOS_LINK_NAV_BYTES + 7, AUVLOS_LINK_NAV, 0, nav.data(), nav.size()) == 0u);
  CHECK(auvlos_link_encode(out.data(), AUVLOS_LINK_NAV_BYTES + 8, AUVLOS_LINK_NAV, 0, nav.data(), nav.size()) ==
        AUVLOS_LINK_NAV_BYTES + 8);
  // Every type's payload fits the stated maximum.
  for (int t = 0; t < 256; ++t) {
    CHECK(auvlos_link_payload_bytes(static_cast<std::uint8_t>(t)) <= static_cast<int>(AUVLOS_LINK_MAX_PAYLOAD));
  }
}

TEST_CASE("every corruption of one byte after the marker is refused, and so is every flipped bit", "[link][crc]") {
  // One corrupted byte is a burst of at most 8 bits (detected by the CRC), or it hits the type
  // or length (refused by the fixed length per type, else by the CRC). Through the parser, for
  // the longest frame type, every position after the marker and every one of the 255 wrong values.
  Bytes cp(AUVLOS_LINK_COMMAND_BYTES);
  for (std::size_t i = 0; i < cp.size(); ++i) {
    cp[i] = static_cast<std::uint8_t>(i * 37u + 11u);
  }
  const Bytes good = frame(AUVLOS_LINK_COMMAND, 0x1234, cp);
  REQUIRE(parseAll(good).frames.size() == 1);
  std::size_t refused = 0;
  std::size_t cases = 0;
  for (std::size_t pos = 2; pos < good.size(); ++pos) {
    for (int v = 0; v < 256; ++v) {
      if (v == good[pos]) {
        continue;
      }
      Bytes bad = good;
      bad[pos] = static_cast<std::uint8_t>(v);
      ++cases;
      refused += parseAll(bad, bad.size()).frames.empty() ? 1u : 0u;
    }
  }
  CHECK(refused == cases);
  // Flipped bits anywhere, the marker included (a corrupted marker hides the frame).
  std::size_t flips_refused = 0;
  for (std::size_t bit = 0; bit < 8 * good.size(); ++bit) {
    Bytes bad = good;
    bad[bit / 8] = static_cast<std::uint8_t>(bad[bit / 8] ^ (1u << (bit % 8)));
    flips_refused += parseAll(bad, bad.size()).frames.empty() ? 1u : 0u;
  }
  CHECK(flips_refused == 8 * good.size());
}

TEST_CASE("the CRC refuses every 2- and 3-bit error, every odd-weight error and every 16-bit burst", "[link][crc]") {
  // For frames of one length the CRC is affine in the bits: CRC(m ^ e) = CRC(m) ^ C0(e), where
  // C0 is the CRC with initial value 0. A bit error e of the covered bytes and the CRC field is
  // therefore undetected exactly when the XOR of the syndromes of its bits is 0, where the
  // syndrome of a covered bit is C0 of that bit alone and that of a CRC bit is the bit itself.
  // The syndromes are checked against the parser on sampled errors first, so the shortcut is
  // tested, then used for the exhaustive 2- and 3-bit checks (HD = 4 up to 32751 bits).
  const Bytes good = frame(AUVLOS_LINK_COMMAND, 0xABCD, Bytes(AUVLOS_LINK_COMMAND_BYTES, 0x5A));
  const std::size_t covered_bytes = good.size() - 2 - AUVLOS_LINK_CRC_BYTES;  // type .. payload
  const std::size_t nbits = 8 * (covered_bytes + AUVLOS_LINK_CRC_BYTES);
  std::vector<std::uint16_t> syndrome(nbits);
  for (std::size_t b = 0; b < nbits; ++b) {
    const std::size_t byte = b / 8;
    const auto mask = static_cast<std::uint8_t>(1u << (b % 8));
    if (byte < covered_bytes) {
      Bytes e(covered_bytes, 0);
      e[byte] = mask;
      syndrome[b] = auvlos_link_crc16(0, e.data(), e.size());
    } else {
      // The CRC is stored high byte first: byte 0 holds bits 8..15 of the value.
      syndrome[b] = static_cast<std::uint16_t>(static_cast<unsigned>(mask) << (8 * (1 - (byte - covered_bytes))));
    }
  }
  const auto apply = [&](const std::vector<std::size_t>& bits) {
    Bytes bad = good;
    for (const std::size_t b : bits) {
      bad[2 + b / 8] = static_cast<std::uint8_t>(bad[2 + b / 8] ^ (1u << (b % 8)));
    }
    return bad;
  };
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, nbits - 1);
  int agreements = 0;
  for (int k = 0; k < 2000; ++k) {
    // Random errors of 2..20 bits (detected or not): the syndrome rule must agree with the parser.
    std::vector<std::size_t> bits;
    const int weight = 2 + k % 19;
    while (static_cast<int>(bits.size()) < weight) {
      const std::size_t b = pick(rng);
      if (std::find(bits.begin(), bits.end(), b) == bits.end()) {
        bits.push_back(b);
      }
    }
    std::uint16_t s = 0;
    for (const std::size_t b : bits) {
      s = static_cast<std::uint16_t>(s ^ syndrome[b]);
    }
    const bool parser_refused = parseAll(apply(bits), good.size()).frames.empty();
    // A flipped type or length byte is refused before the CRC; only errors that keep those two
    // bytes must follow the CRC rule exactly.
    const bool header_hit = std::any_of(bits.begin(), bits.end(), [](std::size_t b) { return b < 16; });
    if (!header_hit) {
      agreements += parser_refused == (s != 0) ? 1 : 0;
    } else {
      agreements += parser_refused || s == 0 ? 1 : 0;
    }
  }
  CHECK(agreements == 2000);

  std::set<std::uint16_t> singles(syndrome.begin(), syndrome.end());
  CHECK(singles.count(0) == 0);                // every 1-bit error
  CHECK(singles.size() == syndrome.size());    // distinct: every 2-bit error
  std::size_t undetected3 = 0;
  for (std::size_t i = 0; i < nbits; ++i) {
    for (std::size_t j = i + 1; j < nbits; ++j) {
      const auto sij = static_cast<std::uint16_t>(syndrome[i] ^ syndrome[j]);
      for (std::size_t k = j + 1; k < nbits; ++k) {
        undetected3 += sij == syndrome[k] ? 1u : 0u;
      }
    }
  }
  CHECK(undetected3 == 0u);  // every 3-bit error
  // Every burst within 16 consecutive bits (first and last bit flipped, any bits between), in
  // the order the CRC reads them: byte by byte, most significant bit first.
  std::vector<std::uint16_t> in_order(nbits);
  for (std::size_t b = 0; b < nbits; ++b) {
    in_order[8 * (b / 8) + 7 - b % 8] = syndrome[b];
  }
  std::size_t undetected_bursts = 0;
  for (std::size_t start = 0; start < nbits; ++start) {
    for (std::size_t len = 1; len <= 16 && start + len <= nbits; ++len) {
      const std::size_t inner = len >= 2 ? len - 2 : 0;
      for (std::uint32_t mid = 0; mid < (1u << inner); ++mid) {
        std::uint16_t s = in_order[start];
        if (len >= 2) {
          s = static_cast<std::uint16_t>(s ^ in_order[start + len - 1]);
        }
        for (std::size_t q = 0; q < inner; ++q) {
          if ((mid >> q) & 1u) {
            s = static_cast<std::uint16_t>(s ^ in_order[start + 1 + q]);
          }
        }
        undetected_bursts += s == 0 ? 1u : 0u;
      }
    }
  }
  CHECK(undetected_bursts == 0u);
  // Odd-weight errors: the generator's factor x + 1 makes every syndrome of an odd number of
  // bits nonzero; sampled at weights 5..31.
  std::size_t undetected_odd = 0;
  for (int k = 0; k < 20000; ++k) {
    const int weight = 5 + 2 * (k % 14);
    std::uint16_t s = 0;
    std::vector<std::size_t> bits;
    while (static_cast<int>(bits.size()) < weight) {
      const std::size_t b = pick(rng);
      if (std::find(bits.begin(), bits.end(), b) == bits.end()) {
        bits.push_back(b);
        s = static_cast<std::uint16_t>(s ^ syndrome[b]);
      }
    }
    undetected_odd += s == 0 ? 1u : 0u;
  }
  CHECK(undetected_odd == 0u);
}

TEST_CASE("the parser resynchronises after garbage and finds every frame that follows", "[link][resync]") {
  const Bytes a = frame(AUVLOS_LINK_NAV, 1, navPayload(10.0));
  const Bytes b = frame(AUVLOS_LINK_TICK, 2, Bytes(AUVLOS_LINK_TICK_BYTES, 0x01));
  const Bytes c = frame(AUVLOS_LINK_COMMAND, 3, Bytes(AUVLOS_LINK_COMMAND_BYTES, 0xA5));  // markers inside
  std::vector<Bytes> garbages;
  for (int v = 0; v < 256; ++v) {
    garbages.emplace_back(7, static_cast<std::uint8_t>(v));  // a run of every byte value, markers too
  }
  garbages.push_back(Bytes(a.begin(), a.begin() + static_cast<long>(a.size() / 2)));  // a frame cut mid-way
  garbages.push_back(Bytes{0xA5, 0x5A, AUVLOS_LINK_COMMAND, AUVLOS_LINK_COMMAND_BYTES});  // a header that
  // claims 136 bytes and swallows the frames after it until its CRC fails
  garbages.push_back(Bytes{0xA5, 0x5A, 0x7E, 0x01, 0xA5});        // unknown type
  garbages.push_back(Bytes{0xA5, 0x5A, AUVLOS_LINK_TICK, 0x05});  // wrong length for the type
  Bytes wrong_crc = b;
  wrong_crc.back() ^= 0xFFu;
  garbages.push_back(wrong_crc);
  std::mt19937 rng(11);
  for (int k = 0; k < 50; ++k) {
    Bytes g(static_cast<std::size_t>(1 + k * 7));
    for (auto& x : g) {
      x = static_cast<std::uint8_t>(rng());
    }
    garbages.push_back(g);
  }
  for (const Bytes& g : garbages) {
    for (const std::size_t chunk : {std::size_t{1}, std::size_t{13}, std::size_t{4096}}) {
      Bytes stream = g;
      for (const Bytes* f : {&a, &b, &c}) {
        stream.insert(stream.end(), f->begin(), f->end());
      }
      const Parsed r = parseAll(stream, chunk);
      REQUIRE(r.frames.size() == 3);
      CHECK(r.frames[0][0] == AUVLOS_LINK_NAV);
      CHECK(r.frames[1][0] == AUVLOS_LINK_TICK);
      CHECK(r.frames[2][0] == AUVLOS_LINK_COMMAND);
      CHECK(r.parser.frames == 3u);
    }
  }
  // The counters say what was refused: a claimed-long header then its failed CRC.
  Bytes stream;
  stream.reserve(4 + 2 * a.size());  // (reserved first: GCC 12 misreads the insert into a 4-byte vector)
  for (const unsigned x : {0xA5u, 0x5Au, unsigned{AUVLOS_LINK_NAV}, unsigned{AUVLOS_LINK_NAV_BYTES}}) {
    stream.push_back(static_cast<std::uint8_t>(x));
  }
  stream.insert(stream.end(), a.begin(), a.end());
  stream.insert(stream.end(), a.begin(), a.end());  // the fake candidate ends inside this copy
  const Parsed r = parseAll(stream);
  CHECK(r.frames.size() == 2);
  CHECK(r.parser.crc_errors == 1u);
  CHECK(r.parser.skipped_bytes == 4u);
  const Parsed h = parseAll(Bytes{0xA5, 0x5A, 0x7E, 0x00, 0x00});
  CHECK(h.parser.header_errors == 1u);
  CHECK(h.frames.empty());
}

TEST_CASE("a full parser takes no byte until its frame is taken", "[link]") {
  auvlos_link_parser_t p;
  auvlos_link_parser_init(&p);
  const Bytes a = frame(AUVLOS_LINK_NAV, 1, navPayload(1.0));
  const Bytes b = frame(AUVLOS_LINK_NAV, 2, navPayload(2.0));
  Bytes both = a;
  both.insert(both.end(), b.begin(), b.end());
  const std::size_t taken = auvlos_link_parser_feed(&p, both.data(), both.size());
  CHECK(taken == AUVLOS_LINK_MAX_FRAME);
  auvlos_link_frame_t f{};
  REQUIRE(auvlos_link_parser_next(&p, &f) == 1);
  CHECK(f.seq == 1);
  CHECK(auvlos_link_parser_next(&p, &f) == 0);  // the second one is still incomplete
  const std::size_t rest = auvlos_link_parser_feed(&p, both.data() + taken, both.size() - taken);
  CHECK(rest == both.size() - taken);
  REQUIRE(auvlos_link_parser_next(&p, &f) == 1);
  CHECK(f.seq == 2);
  CHECK(auvlos_link_parser_next(&p, &f) == 0);
}

// --- mission parameters ---------------------------------------------------------------------

TEMPLATE_TEST_CASE("every field of MissionParams has exactly one parameter id", "[link][params]", float, double) {
  // The ids' fields must not overlap, and what they leave uncovered must be padding: in
  // MissionParams every 1-byte field (enums) is followed by a T-aligned one, so a field missing
  // from the list leaves a gap of at least alignof(T) bytes, which padding never is.
  using P = auvlos::MissionParams<TestType>;
  P p;
  const auto* base = reinterpret_cast<const unsigned char*>(&p);
  std::vector<std::pair<std::size_t, std::size_t>> ranges;  // offset, size
  std::vector<int> ids;
#define AUVLOS_TEST_FIELD(id, name, member, kind, last)                                                  \
  ranges.emplace_back(static_cast<std::size_t>(reinterpret_cast<const unsigned char*>(&p.member) - base), \
                      sizeof(p.member));                                                                  \
  ids.push_back(id);
  AUVLOS_LINK_PARAMS(AUVLOS_TEST_FIELD)
#undef AUVLOS_TEST_FIELD
  REQUIRE(ids.size() == AUVLOS_LINK_PARAM_COUNT);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    CHECK(ids[i] == static_cast<int>(i));  // dense, in order
  }
  std::sort(ranges.begin(), ranges.end());
  std::size_t at = 0;
  std::size_t largest_gap = 0;
  for (const auto& [offset, size] : ranges) {
    REQUIRE(offset >= at);  // no overlap
    largest_gap = std::max(largest_gap, offset - at);
    at = offset + size;
  }
  largest_gap = std::max(largest_gap, sizeof(P) - at);
  CHECK(largest_gap < alignof(TestType));
}

TEMPLATE_TEST_CASE("each parameter id sets and reads back its own field", "[link][params]", float, double) {
  using auvlos::link::ParamResult;
  for (std::uint16_t id = 0; id < auvlos::link::kParamCount; ++id) {
    auvlos::MissionParams<TestType> p;
    double before = 0.0;
    REQUIRE(auvlos::link::getParam(p, id, before));
    // 1 for an enum's first alternative or a count, else a distinctive real.
    const double value = before == 0.0 ? 1.0 : before + 1.0;
    CAPTURE(id, auvlos::link::paramName(id));
    REQUIRE(auvlos::link::setParam(p, id, value) == ParamResult::kTaken);
    double after = 0.0;
    REQUIRE(auvlos::link::getParam(p, id, after));
    CHECK(after == static_cast<double>(static_cast<TestType>(value)));
    // Every other id still reads its default.
    const auvlos::MissionParams<TestType> defaults;
    for (std::uint16_t other = 0; other < auvlos::link::kParamCount; ++other) {
      if (other == id) {
        continue;
      }
      double a = 0.0;
      double b = 0.0;
      REQUIRE(auvlos::link::getParam(p, other, a));
      REQUIRE(auvlos::link::getParam(defaults, other, b));
      CHECK((a == b || (std::isnan(a) && std::isnan(b))));
    }
  }
  auvlos::MissionParams<TestType> p;
  double v = 0.0;
  CHECK_FALSE(auvlos::link::getParam(p, auvlos::link::kParamCount, v));
  CHECK(auvlos::link::setParam(p, auvlos::link::kParamCount, 1.0) == ParamResult::kUnknown);
  CHECK(std::string(auvlos::link::paramName(AUVLOS_LINK_P_LOS_LOOKAHEAD_H_M)) == "guidance.lookahead_h_m");
  CHECK(std::string(auvlos::link::paramName(AUVLOS_LINK_P_LQR_GAIN_RATE)) == "control.heading_lqr.gain(1)");
}

TEST_CASE("enums and counts take whole numbers in their range only", "[link][params]") {
  using auvlos::link::ParamResult;
  auvlos::MissionParams<double> p;
  CHECK(auvlos::link::setParam(p, AUVLOS_LINK_P_LOS_SWITCH_RULE, 3.0) == ParamResult::kTaken);
  CHECK(p.guidance.switch_rule == auvlos::SwitchRule::kWheelOver);
  for (const double bad : {4.0, -1.0, 0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    CHECK(auvlos::link::setParam(p, AUVLOS_LINK_P_LOS_SWITCH_RULE, bad) == ParamResult::kBadValue);
    CHECK(auvlos::link::setParam(p, AUVLOS_LINK_P_NAV_CONFIRM_SAMPLES, bad == 4.0 ? 65536.0 : bad) ==
          ParamResult::kBadValue);
  }
  CHECK(p.guidance.switch_rule == auvlos::SwitchRule::kWheelOver);  // unchanged by the refusals
  CHECK(auvlos::link::setParam(p, AUVLOS_LINK_P_NAV_CONFIRM_SAMPLES, 65535.0) == ParamResult::kTaken);
  CHECK(p.navigation.confirm_samples == 65535);
  CHECK(auvlos::link::setParam(p, AUVLOS_LINK_P_LQR_MAX_ITERATIONS, 2147483648.0) == ParamResult::kBadValue);
}

TEMPLATE_TEST_CASE("a navigation sample and a tick's output cross the link unchanged", "[link]", float, double) {
  auvlos::NavState<double> n;
  n.pos_ned = auvlos::Vec3<double>(100.25, -3.5, 15.125);
  n.roll_rad = 0.01;
  n.pitch_rad = -0.02;
  n.heading_rad = 1.5;
  n.surge_mps = 1.3;
  n.sway_mps = 0.05;
  n.pitch_rate_radps = 0.001;
  n.yaw_rate_radps = -0.002;
  const auvlos_link_nav_t m = auvlos::link::navFrame(n, 42);
  const auvlos::NavState<TestType> r = auvlos::link::navState<TestType>(m);
  CHECK(m.stamp == 42u);
  CHECK(r.pos_ned.x() == static_cast<TestType>(100.25));
  CHECK(r.heading_rad == static_cast<TestType>(1.5));
  CHECK(r.yaw_rate_radps == static_cast<TestType>(-0.002));

  auvlos::MissionOutput<TestType> o;
  o.status = auvlos::Status::kFinished;
  o.navigation.health = auvlos::NavHealth::kStale;
  o.navigation.action = auvlos::NavAction::kDeadReckon;
  o.navigation.fix_age_s = TestType(1.25);
  o.guidance.segment = 2;
  o.guidance.finished = true;
  o.guidance.cross_track_m = TestType(-0.75);
  o.guidance.lyapunov = TestType(0.28125);
  o.reference.heading_rad = TestType(0.5);
  o.reference.speed_mps = TestType(1.3);
  o.command.rudder_rad = TestType(-0.1);
  o.command.pitch_cmd_rad = TestType(0.05);
  o.command.rpm_saturated = true;
  const auvlos::MissionOutput<double> back = auvlos::link::missionOutput(auvlos::link::commandFrame(o, 7, 6, 1500));
  CHECK(back.status == auvlos::Status::kFinished);
  CHECK(back.navigation.health == auvlos::NavHealth::kStale);
  CHECK(back.navigation.action == auvlos::NavAction::kDeadReckon);
  CHECK(back.navigation.fix_age_s == 1.25);
  CHECK(back.guidance.segment == 2u);
  CHECK(back.guidance.finished);
  CHECK_FALSE(back.guidance.switched);
  CHECK(back.guidance.cross_track_m == -0.75);
  CHECK(back.guidance.lyapunov == 0.28125);
  CHECK(back.reference.heading_rad == 0.5);
  CHECK(back.command.rudder_rad == static_cast<double>(TestType(-0.1)));  // widened exactly
  CHECK(back.command.pitch_cmd_rad == static_cast<double>(TestType(0.05)));
  CHECK(back.command.rpm_saturated);
  CHECK_FALSE(back.command.rudder_saturated);
  // Enum values no core type has read as defaults, never as out-of-range enums.
  auvlos_link_command_t junk{};
  junk.status = 200;
  junk.nav_health = 9;
  junk.nav_action = 9;
  const auvlos::MissionOutput<double> j = auvlos::link::missionOutput(junk);
  CHECK(j.status == auvlos::Status::kInvalidParameter);
  CHECK(j.navigation.health == auvlos::NavHealth::kOk);
  CHECK(j.navigation.action == auvlos::NavAction::kUse);
}
