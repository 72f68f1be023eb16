/// @file
/// qemu-system-arm as a child process: started with an argument vector (never a shell), its
/// link on a socket pair, its standard error kept (the last few KiB) for error messages, and
/// ended on every path: by the destructor (SIGTERM, then SIGKILL), and by the kernel when the
/// host process dies in any way (PR_SET_PDEATHSIG).
#pragma once

#include <string>
#include <sys/types.h>
#include <vector>

namespace auvlos::sim::fil {

/// How the image's link reaches the host.
enum class QemuLink { kEthernet, kUart };

struct QemuCommand {
  std::string qemu;     ///< absolute path of qemu-system-arm
  std::string machine;  ///< -M
  std::string cpu;      ///< -cpu
  std::string image;    ///< -kernel
  QemuLink link{QemuLink::kEthernet};
};

/// The child's file descriptor of the link with the Ethernet link (the UART's is 0 and 1).
inline constexpr int kQemuNetFd = 3;

/// QEMU's argument vector (argv[0] included): no display, monitor, default devices or user
/// configuration; the sandbox denies spawning, privileges and obsolete calls; no semihosting
/// (an image cannot reach host files through QEMU); deterministic instruction counting
/// (-icount shift=0: 1 ns of virtual time per instruction; sleep=on: an idle core follows the
/// host's clock, so the image's housekeeping timer and watchdog keep their meaning).
std::vector<std::string> qemuArguments(const QemuCommand& c);

/// `name` if it is a path with a slash, else the first executable `name` in $PATH; "" if none.
std::string findProgram(const std::string& name);

class QemuProcess {
 public:
  /// Start QEMU. @throws std::runtime_error when the socket pair, the pipe or fork fails
  explicit QemuProcess(const QemuCommand& c);
  ~QemuProcess();
  QemuProcess(const QemuProcess&) = delete;
  QemuProcess& operator=(const QemuProcess&) = delete;

  /// The host's end of the link (a stream socket).
  [[nodiscard]] int linkFd() const { return link_fd_; }
  /// True once QEMU has exited (reaped); `status` then describes how.
  bool exited();
  /// How QEMU ended ("exit status 1", "killed by signal 9"), "" while it runs.
  [[nodiscard]] const std::string& exitDescription() const { return exit_; }
  /// The last few KiB QEMU wrote to its standard error (read now, without waiting).
  std::string diagnostics();
  /// End QEMU: SIGTERM, up to 2 s, then SIGKILL; reaped. Idempotent.
  void terminate() noexcept;

 private:
  void drain() noexcept;

  pid_t pid_{-1};
  int link_fd_{-1};
  int err_fd_{-1};
  std::string err_;   ///< tail of QEMU's standard error
  std::string exit_;  ///< how it ended
};

}  // namespace auvlos::sim::fil
