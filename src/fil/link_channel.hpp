/// @file
/// The host's end of the auvlos link over QEMU's socket: link frames out, frames in within a
/// deadline. On the Ethernet port QEMU's socket network backend carries each packet as a
/// 4-byte big-endian length and the Ethernet frame; the link bytes are the payload of an
/// EtherType 0x88B5 packet. On the UART port the socket carries the byte stream as it is.
#pragma once

#include <array>
#include <csignal>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "auvlos/link/link.h"
#include "auvlos/sim/fil/qemu_process.hpp"

namespace auvlos::sim::fil {

/// One received frame, copied out of the parser.
struct LinkFrame {
  std::uint8_t type{0};
  std::uint16_t seq{0};
  std::array<std::uint8_t, AUVLOS_LINK_MAX_PAYLOAD> payload{};
};

/// How a wait ended.
enum class LinkWait { kFrame, kTimeout, kClosed, kStopped };

class LinkChannel {
 public:
  LinkChannel(int fd, QemuLink link);
  /// Frame a payload (its type's size) and append it to the outgoing batch.
  void add(std::uint8_t type, const std::uint8_t* payload, std::size_t n);
  /// Append bytes as they are (injected garbage).
  void addRaw(const std::vector<std::uint8_t>& bytes);
  /// The batch's bytes so far (to corrupt one of them before it goes).
  std::vector<std::uint8_t>& batch() { return batch_; }
  /// Send the batch: one packet on Ethernet, the bytes on the UART. @return false when the
  /// socket is closed (QEMU has gone)
  bool flush();
  /// The next frame, waiting until `deadline` at most; gives up early when *stop is set.
  LinkWait receive(LinkFrame& out, std::chrono::steady_clock::time_point deadline, const volatile std::sig_atomic_t* stop);

 private:
  bool readSome(std::chrono::steady_clock::time_point deadline, const volatile std::sig_atomic_t* stop, LinkWait& why);
  void consumeStream();

  int fd_;
  QemuLink link_;
  std::uint16_t seq_{0};
  std::vector<std::uint8_t> batch_;   ///< frames to send
  std::vector<std::uint8_t> stream_;  ///< received socket bytes not yet split into packets
  std::vector<std::uint8_t> pending_; ///< received link bytes not yet fed to the parser
  auvlos_link_parser_t parser_{};
};

}  // namespace auvlos::sim::fil
