#pragma once
// Operator controls of the running simulator by signal, for a shell without DDS tools (the
// mato/sim_control topic can do the same and more):
//   SIGUSR1  reset to the spawn pose mato-sim started with (time back to 0)
//   SIGUSR2  pause / resume
// Read through a signalfd (services/common/user_signals.hpp). The signals must be blocked in
// every thread, i.e. in main before any thread (DDS's included) is started: call
// mato::service::block_user_signals() first thing.
#include "user_signals.hpp"

namespace mato::sim_service {

enum class ControlRequest { None, Reset, TogglePause };

class ControlSignals {
 public:
  // The next pending request, without blocking.
  ControlRequest poll();

 private:
  service::UserSignals signals_;  // throws mato::Error if the signalfd cannot be made
};

}  // namespace mato::sim_service
