#include "operator_signals.hpp"

#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "mato/core/error.hpp"

namespace mato::mpc_service {

namespace {
sigset_t operator_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGUSR1);
  sigaddset(&set, SIGUSR2);
  return set;
}
}  // namespace

void block_operator_signals() {
  const sigset_t set = operator_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

OperatorSignals::OperatorSignals() {
  const sigset_t set = operator_set();
  fd_ = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  ensure(fd_ >= 0, "signalfd for SIGUSR1/SIGUSR2: {}", std::strerror(errno));
}

OperatorSignals::~OperatorSignals() {
  if (fd_ >= 0) close(fd_);
}

OperatorRequest OperatorSignals::poll() {
  signalfd_siginfo info{};
  if (read(fd_, &info, sizeof info) != static_cast<ssize_t>(sizeof info)) return OperatorRequest::None;
  if (info.ssi_signo == SIGUSR1) return OperatorRequest::Start;
  if (info.ssi_signo == SIGUSR2) return OperatorRequest::Abort;
  return OperatorRequest::None;
}

}  // namespace mato::mpc_service
