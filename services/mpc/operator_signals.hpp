#pragma once
// Operator requests to the running controller, until the IDL has a topic for them (a plan
// arriving on mato/trajectory is the only request the IDL carries):
//   SIGUSR1  start the waiting plan now (needed when control.supervisor.auto_start is false)
//   SIGUSR2  abort the plan: ramp back to the stand
// Read through a signalfd (services/common/user_signals.hpp). The signals must be blocked in
// every thread: call mato::service::block_user_signals() in main before any thread (DDS's too)
// exists.
#include "user_signals.hpp"

namespace mato::mpc_service {

enum class OperatorRequest { None, Start, Abort };

class OperatorSignals {
 public:
  OperatorRequest poll();  // never blocks

 private:
  service::UserSignals signals_;  // throws mato::Error if the signalfd cannot be made
};

}  // namespace mato::mpc_service
