#include "control_signals.hpp"

#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "mato/core/error.hpp"

namespace mato::sim_service {

namespace {

sigset_t control_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGUSR1);
  sigaddset(&set, SIGUSR2);
  return set;
}

}  // namespace

void block_control_signals() {
  const sigset_t set = control_set();
  const int error = pthread_sigmask(SIG_BLOCK, &set, nullptr);
  ensure(error == 0, "mato-sim: cannot block SIGUSR1/SIGUSR2: {}", std::strerror(error));
}

ControlSignals::ControlSignals() {
  const sigset_t set = control_set();
  fd_ = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  ensure(fd_ >= 0, "mato-sim: signalfd failed: {}", std::strerror(errno));
}

ControlSignals::~ControlSignals() {
  if (fd_ >= 0) close(fd_);
}

ControlRequest ControlSignals::poll() {
  signalfd_siginfo info{};
  const ssize_t n = read(fd_, &info, sizeof info);
  if (n != static_cast<ssize_t>(sizeof info)) return ControlRequest::None;
  if (info.ssi_signo == SIGUSR1) return ControlRequest::Reset;
  if (info.ssi_signo == SIGUSR2) return ControlRequest::TogglePause;
  return ControlRequest::None;
}

}  // namespace mato::sim_service
