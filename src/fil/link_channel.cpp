/// @file
/// LinkChannel: framing, QEMU's packet stream, bounded waits; see link_channel.hpp.
#include "link_channel.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace auvlos::sim::fil {
namespace {

constexpr std::size_t kEthHeader = 14;
constexpr std::size_t kMaxPacket = 65536;   // QEMU's stream backend caps a packet well below this
constexpr int kPollSliceMs = 50;            // a wait looks at the stop flag this often
constexpr std::uint8_t kHostMac[6] = {0x02, 0x00, 0x00, 0x00, 0xA0, 0x02};

}  // namespace

LinkChannel::LinkChannel(int fd, QemuLink link) : fd_(fd), link_(link) { auvlos_link_parser_init(&parser_); }

void LinkChannel::add(std::uint8_t type, const std::uint8_t* payload, std::size_t n) {
  std::uint8_t out[AUVLOS_LINK_MAX_FRAME];
  const std::size_t total = auvlos_link_encode(out, sizeof out, type, seq_, payload, n);
  seq_ = static_cast<std::uint16_t>(seq_ + 1u);
  batch_.insert(batch_.end(), out, out + total);
}

void LinkChannel::addRaw(const std::vector<std::uint8_t>& bytes) { batch_.insert(batch_.end(), bytes.begin(), bytes.end()); }

bool LinkChannel::flush() {
  std::vector<std::uint8_t> wire;
  if (link_ == QemuLink::kEthernet) {
    const std::size_t len = kEthHeader + batch_.size();
    wire.reserve(4 + len);
    for (const int shift : {24, 16, 8, 0}) {
      wire.push_back(static_cast<std::uint8_t>((len >> shift) & 0xFFu));
    }
    wire.insert(wire.end(), 6, 0xFF);  // broadcast
    wire.insert(wire.end(), kHostMac, kHostMac + 6);
    wire.push_back(0x88);
    wire.push_back(0xB5);
    wire.insert(wire.end(), batch_.begin(), batch_.end());
  } else {
    wire.swap(batch_);
  }
  batch_.clear();
  std::size_t at = 0;
  while (at < wire.size()) {
    const ssize_t n = ::send(fd_, wire.data() + at, wire.size() - at, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) {
        continue;
      }
      return false;
    }
    at += static_cast<std::size_t>(n);
  }
  return true;
}

bool LinkChannel::readSome(std::chrono::steady_clock::time_point deadline, const volatile std::sig_atomic_t* stop, LinkWait& why) {
  for (;;) {
    if (stop != nullptr && *stop != 0) {
      why = LinkWait::kStopped;
      return false;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) {
      why = LinkWait::kTimeout;
      return false;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now).count();
    pollfd p{fd_, POLLIN, 0};
    const int r = ::poll(&p, 1, static_cast<int>(std::min<long long>(left + 1, kPollSliceMs)));
    if (r < 0 && errno != EINTR) {
      why = LinkWait::kClosed;
      return false;
    }
    if (r <= 0) {
      continue;
    }
    std::uint8_t buf[4096];
    const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
    if (n == 0 || (n < 0 && errno != EINTR && errno != EAGAIN)) {
      why = LinkWait::kClosed;
      return false;
    }
    if (n > 0) {
      stream_.insert(stream_.end(), buf, buf + n);
      return true;
    }
  }
}

void LinkChannel::consumeStream() {
  if (link_ == QemuLink::kUart) {
    pending_.insert(pending_.end(), stream_.begin(), stream_.end());
    stream_.clear();
    return;
  }
  // Ethernet: whole packets only; the link bytes of ours (EtherType 0x88B5) go on.
  while (stream_.size() >= 4) {
    const std::size_t len = (static_cast<std::size_t>(stream_[0]) << 24) | (static_cast<std::size_t>(stream_[1]) << 16) |
                            (static_cast<std::size_t>(stream_[2]) << 8) | stream_[3];
    if (len > kMaxPacket) {
      stream_.clear();  // not QEMU's packet stream: drop it
      return;
    }
    if (stream_.size() < 4 + len) {
      return;
    }
    const auto packet = stream_.begin() + 4;
    if (len >= kEthHeader && packet[12] == 0x88 && packet[13] == 0xB5) {
      pending_.insert(pending_.end(), packet + kEthHeader, packet + static_cast<std::ptrdiff_t>(len));
    }
    stream_.erase(stream_.begin(), packet + static_cast<std::ptrdiff_t>(len));
  }
}

LinkWait LinkChannel::receive(LinkFrame& out, std::chrono::steady_clock::time_point deadline, const volatile std::sig_atomic_t* stop) {
  for (;;) {
    consumeStream();
    std::size_t at = 0;
    auvlos_link_frame_t f{};
    bool got = false;
    while (!got) {
      if (auvlos_link_parser_next(&parser_, &f) == 1) {
        got = true;
        break;
      }
      if (at >= pending_.size()) {
        break;
      }
      at += auvlos_link_parser_feed(&parser_, pending_.data() + at, pending_.size() - at);
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(at));
    if (got) {
      out.type = f.type;
      out.seq = f.seq;
      std::memcpy(out.payload.data(), f.payload, f.length);
      return LinkWait::kFrame;
    }
    LinkWait why = LinkWait::kTimeout;
    if (!readSome(deadline, stop, why)) {
      return why;
    }
  }
}

}  // namespace auvlos::sim::fil
