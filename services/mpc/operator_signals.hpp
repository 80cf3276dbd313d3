#pragma once
// Operator requests to the running controller, until the IDL has a topic for them (a plan
// arriving on mato/trajectory is the only request the IDL carries):
//   SIGUSR1  start the waiting plan now (needed when control.supervisor.auto_start is false)
//   SIGUSR2  abort the plan: ramp back to the stand
// Read through a signalfd (no handler, no global flag). The signals must be blocked in every
// thread: call block_operator_signals() in main before any thread (DDS's too) exists.
namespace mato::mpc_service {

enum class OperatorRequest { None, Start, Abort };

void block_operator_signals();

class OperatorSignals {
 public:
  OperatorSignals();  // throws mato::Error if the signalfd cannot be made
  ~OperatorSignals();
  OperatorSignals(const OperatorSignals&) = delete;
  OperatorSignals& operator=(const OperatorSignals&) = delete;

  OperatorRequest poll();  // never blocks

 private:
  int fd_ = -1;
};

}  // namespace mato::mpc_service
