#pragma once
// Operator controls of the running simulator by signal, for a shell without DDS tools (the
// mato/sim_control topic can do the same and more):
//   SIGUSR1  reset to the spawn pose mato-sim started with (time back to 0)
//   SIGUSR2  pause / resume
// Read through a signalfd, so there is no signal handler and no global flag. The signals must be
// blocked in every thread, i.e. in main before any thread (DDS's included) is started:
// call block_control_signals() first thing.
namespace mato::sim_service {

enum class ControlRequest { None, Reset, TogglePause };

void block_control_signals();

class ControlSignals {
 public:
  ControlSignals();  // throws mato::Error if the signalfd cannot be made
  ~ControlSignals();
  ControlSignals(const ControlSignals&) = delete;
  ControlSignals& operator=(const ControlSignals&) = delete;

  // The next pending request, without blocking.
  ControlRequest poll();

 private:
  int fd_ = -1;
};

}  // namespace mato::sim_service
