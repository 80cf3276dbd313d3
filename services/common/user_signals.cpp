#include "user_signals.hpp"

#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>

#include "mato/core/error.hpp"

namespace mato::service {

namespace {

sigset_t user_signal_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGUSR1);
  sigaddset(&set, SIGUSR2);
  return set;
}

}  // namespace

void block_user_signals() {
  const sigset_t set = user_signal_set();
  const int error = pthread_sigmask(SIG_BLOCK, &set, nullptr);
  ensure(error == 0, "cannot block SIGUSR1/SIGUSR2: {}", std::strerror(error));
}

UserSignals::UserSignals() {
  const sigset_t set = user_signal_set();
  fd_ = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  ensure(fd_ >= 0, "signalfd for SIGUSR1/SIGUSR2: {}", std::strerror(errno));
}

UserSignals::~UserSignals() {
  if (fd_ >= 0) close(fd_);
}

UserSignal UserSignals::poll() {
  signalfd_siginfo info{};
  if (read(fd_, &info, sizeof info) != static_cast<ssize_t>(sizeof info)) return UserSignal::None;
  if (info.ssi_signo == SIGUSR1) return UserSignal::Usr1;
  if (info.ssi_signo == SIGUSR2) return UserSignal::Usr2;
  return UserSignal::None;
}

}  // namespace mato::service
