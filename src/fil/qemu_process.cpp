/// @file
/// fork + execv of qemu-system-arm with PR_SET_PDEATHSIG; see qemu_process.hpp.
#include "auvlos/sim/fil/qemu_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace auvlos::sim::fil {
namespace {

constexpr std::size_t kKeptStderr = 4096;  // tail of QEMU's stderr kept for messages [bytes]

std::runtime_error systemError(const std::string& what) {
  return std::runtime_error(what + ": " + std::strerror(errno));
}

}  // namespace

std::vector<std::string> qemuArguments(const QemuCommand& c) {
  std::vector<std::string> a{c.qemu,
                             "-M",
                             c.machine,
                             "-cpu",
                             c.cpu,
                             "-nodefaults",
                             "-no-user-config",
                             "-display",
                             "none",
                             "-monitor",
                             "none",
                             "-sandbox",
                             "on,obsolete=deny,elevateprivileges=deny,spawn=deny,resourcecontrol=deny",
                             "-icount",
                             "shift=0,sleep=on"};
  if (c.link == QemuLink::kEthernet) {
    a.insert(a.end(), {"-serial", "null", "-nic", "socket,fd=" + std::to_string(kQemuNetFd)});
  } else {
    a.insert(a.end(), {"-serial", "stdio", "-nic", "none"});
  }
  a.insert(a.end(), {"-kernel", c.image});
  return a;
}

std::string findProgram(const std::string& name) {
  const auto executable = [](const std::string& p) {
    struct stat st {};
    return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
  };
  if (name.find('/') != std::string::npos) {
    return executable(name) ? name : std::string();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t at = 0;
  while (at <= dirs.size()) {
    const std::size_t colon = dirs.find(':', at);
    const std::string dir = dirs.substr(at, colon == std::string::npos ? std::string::npos : colon - at);
    if (!dir.empty() && dir[0] == '/') {  // relative PATH entries are not searched
      std::string p = dir + "/" + name;
      if (executable(p)) {
        return p;
      }
    }
    if (colon == std::string::npos) {
      break;
    }
    at = colon + 1;
  }
  return {};
}

QemuProcess::QemuProcess(const QemuCommand& c) {
  int sv[2] = {-1, -1};
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
    throw systemError("socketpair");
  }
  int errp[2] = {-1, -1};
  if (::pipe2(errp, O_CLOEXEC) != 0) {
    const int e = errno;
    ::close(sv[0]);
    ::close(sv[1]);
    errno = e;
    throw systemError("pipe");
  }
  const int devnull = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  const std::vector<std::string> args = qemuArguments(c);
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const std::string& s : args) {
    argv.push_back(const_cast<char*>(s.c_str()));  // execv does not modify them
  }
  argv.push_back(nullptr);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Child: only async-signal-safe calls until execv.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with the host, however the host ends
    if (::getppid() != parent) {
      ::_exit(127);  // the host is already gone
    }
    const struct rlimit no_core {0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);  // an aborting QEMU leaves no core file behind
    const int child_link = sv[1];
    if (c.link == QemuLink::kEthernet) {
      ::dup2(devnull, 0);
      ::dup2(devnull, 1);
      ::dup2(child_link, kQemuNetFd);
    } else {
      ::dup2(child_link, 0);
      ::dup2(child_link, 1);
    }
    ::dup2(errp[1], 2);
    ::close_range(c.link == QemuLink::kEthernet ? kQemuNetFd + 1 : 3, ~0u, 0);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  const int fork_errno = errno;
  ::close(sv[1]);
  ::close(errp[1]);
  if (devnull >= 0) {
    ::close(devnull);
  }
  if (pid < 0) {
    ::close(sv[0]);
    ::close(errp[0]);
    errno = fork_errno;
    throw systemError("fork");
  }
  pid_ = pid;
  link_fd_ = sv[0];
  err_fd_ = errp[0];
  ::fcntl(err_fd_, F_SETFL, ::fcntl(err_fd_, F_GETFL) | O_NONBLOCK);
}

QemuProcess::~QemuProcess() { terminate(); }

void QemuProcess::drain() noexcept {
  if (err_fd_ < 0) {
    return;
  }
  char buf[1024];
  for (;;) {
    const ssize_t n = ::read(err_fd_, buf, sizeof buf);
    if (n <= 0) {
      break;
    }
    err_.append(buf, static_cast<std::size_t>(n));
    if (err_.size() > kKeptStderr) {
      err_.erase(0, err_.size() - kKeptStderr);
    }
  }
}

std::string QemuProcess::diagnostics() {
  drain();
  std::string s = err_;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) {
    s.pop_back();
  }
  return s;
}

bool QemuProcess::exited() {
  if (pid_ < 0) {
    return true;
  }
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    pid_ = -1;
    exit_ = WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                              : "killed by signal " + std::to_string(WTERMSIG(status));
    return true;
  }
  return false;
}

void QemuProcess::terminate() noexcept {
  if (pid_ > 0 && !exited()) {
    ::kill(pid_, SIGTERM);
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!exited() && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (pid_ > 0) {
      ::kill(pid_, SIGKILL);
      int status = 0;
      while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      exit_ = "killed by signal 9";
    }
  }
  drain();
  for (int* fd : {&link_fd_, &err_fd_}) {
    if (*fd >= 0) {
      ::close(*fd);
      *fd = -1;
    }
  }
}

}  // namespace auvlos::sim::fil
