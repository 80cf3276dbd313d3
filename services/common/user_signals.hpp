#pragma once
// SIGUSR1 and SIGUSR2 as an operator's requests to a running service (each service says what
// they mean: services/mpc/operator_signals.hpp, services/sim/control_signals.hpp). Read through
// a signalfd, so there is no signal handler and no global flag. The signals must be blocked in
// every thread: call block_user_signals() first thing in main, before any thread (DDS's
// included) is started.
namespace mato::service {

enum class UserSignal { None, Usr1, Usr2 };

// Throws mato::Error if the signals cannot be blocked.
void block_user_signals();

class UserSignals {
 public:
  UserSignals();  // throws mato::Error if the signalfd cannot be made
  ~UserSignals();
  UserSignals(const UserSignals&) = delete;
  UserSignals& operator=(const UserSignals&) = delete;

  // The next pending signal, without blocking.
  UserSignal poll();

 private:
  int fd_ = -1;
};

}  // namespace mato::service
