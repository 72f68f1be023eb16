/// @file
/// Firmware in the loop: a Cortex-M image under qemu-system-arm computes the control ticks of
/// a run (`auvsim SCENARIO.yaml --firmware IMAGE.elf`, docs/firmware-in-the-loop.md).
///
/// The host starts QEMU (an argument vector, never a shell; the child dies with the host),
/// waits for the image's HELLO, sends the scenario's mission parameters and waypoints over
/// the auvlos link (include/auvlos/link/link.h) and starts the mission. Each control tick it
/// sends the navigation sample (NAV) and the lockstep clock (TICK), and waits a bounded time
/// for the COMMAND, whose actuator commands the plant then flies as in a host run. Beside it,
/// a host Mission in the image's scalar runs on the same samples: the per-tick distance of
/// the commands in ULPs is logged. Faults of a vehicle bus are injected from here (LinkFault).
#pragma once

#include <csignal>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "auvlos/sim/log/summary.hpp"
#include "auvlos/sim/scenario/tick_source.hpp"

namespace auvlos::sim::fil {

/// A fault of the vehicle bus, injected by the host at a time of the run.
struct LinkFault {
  enum class Kind : std::uint8_t {
    kDrop,     ///< the NAV frame of the tick is lost: the image ticks on its previous sample
    kLate,     ///< the NAV frame arrives after the tick's TICK: the tick runs on the previous one
    kCorrupt,  ///< one byte of the NAV frame is corrupted on the way (its CRC fails)
    kStuck,    ///< the bus carries nothing for duration_s (NAV lost, COMMAND lost; the clock
               ///< runs), then a NAV frame cut in half before the next whole one
    kReset,    ///< the image hangs (FAULT frame) until its watchdog resets it; the host then sets
               ///< up the rest of the mission again, from the leg it was on
  };
  Kind kind{Kind::kDrop};
  double t_s{0.0};         ///< when [s] (the tick nearest to it)
  double duration_s{0.0};  ///< kStuck only, > 0 [s]
};

const char* toString(LinkFault::Kind k) noexcept;

/// Parse `KIND@T` or, for stuck, `stuck@T+D` (seconds), e.g. "drop@30", "stuck@60+5".
/// @throws std::invalid_argument naming what is wrong
LinkFault parseLinkFault(const std::string& text);

/// The interface of the board the link uses.
enum class LinkPort : std::uint8_t {
  kEthernet,  ///< the MPS2 board's LAN9118 (QEMU -nic socket): a frame per packet
  kUart,      ///< UART0 (QEMU -serial): a byte stream; slow under QEMU 7.2 (see the docs)
};

const char* toString(LinkPort p) noexcept;

/// How to run the image.
struct FirmwareOptions {
  std::string image;                 ///< the ELF file
  std::string qemu;                  ///< qemu-system-arm (an absolute path, or a name searched in PATH)
  std::string machine;               ///< QEMU machine; empty: from the image's CPU (Cortex-M4: mps2-an386, M7: mps2-an500)
  std::string cpu;                   ///< QEMU CPU; empty: from the image
  LinkPort port{LinkPort::kEthernet};
  double clock_hz{25e6};             ///< the stated clock of the default budget: one instruction per cycle [Hz]
  double budget_instructions{0.0};   ///< a tick over this is flagged; 0: dt_s * clock_hz
  double timeout_s{10.0};            ///< longest wait for any answer of the image (wall clock) [s]
  std::vector<LinkFault> faults;     ///< injected faults, any order
  const volatile std::sig_atomic_t* stop{nullptr};  ///< non-zero: a wait gives up at once (SIGINT, SIGTERM)
};

/// The link's record of one tick (the firmware columns of log.csv).
struct FirmwareTickRecord {
  bool ran{false};                ///< the image ran the tick and its COMMAND arrived
  std::uint32_t instructions{0};  ///< the image's count of the tick's instructions
  bool over_budget{false};        ///< instructions > the budget
  std::int64_t command_ulps{0};   ///< largest distance of the three commands from the host's, in ULPs of the image's scalar
  std::int64_t nav_age_ticks{0};  ///< how many ticks old the sample the image ran on was (0: this tick's)
  std::string event;              ///< what happened on the link this tick ("" when nothing)
};

/// The firmware-in-the-loop tick source (see the file comment).
class FirmwareTickSource final : public TickSource {
 public:
  /// Check the options and the image (an ARM ELF file; machine and CPU from it or given).
  /// @throws std::invalid_argument naming what is wrong
  explicit FirmwareTickSource(FirmwareOptions options);
  ~FirmwareTickSource() override;
  FirmwareTickSource(const FirmwareTickSource&) = delete;
  FirmwareTickSource& operator=(const FirmwareTickSource&) = delete;

  /// Start QEMU and set the mission up on the image.
  /// @throws std::invalid_argument when the image refuses the scenario (a parameter, the path,
  ///         its capacity, a path field) or does not answer; QEMU is stopped again
  void start(const Scenario& scenario, const SimPath& path) override;
  MissionOutput<double> update(const NavState<double>& nav, double t_s, double dt_s) override;
  [[nodiscard]] bool logTick() const override;
  [[nodiscard]] bool lost() const override;

  /// The record of the last tick.
  [[nodiscard]] const FirmwareTickRecord& lastRecord() const;
  /// The run's firmware summary so far.
  [[nodiscard]] FirmwareSummary summary() const;
  /// Why the link was lost ("" while it is not).
  [[nodiscard]] const std::string& lostReason() const;
  /// Stop QEMU now (also what the destructor does).
  void stop() noexcept;

  /// Names of the firmware columns of log.csv, in order, and a record's values for them.
  static std::vector<std::string> columns();
  static std::string columnValues(const FirmwareTickRecord& r);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvlos::sim::fil
