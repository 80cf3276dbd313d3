#pragma once
// What reaches the drives: the last command that passed check_command, unless an e-stop is
// engaged or the command stream went quiet for longer than the timeout, in which case the drives
// fall back to damping. Pure logic over a caller's clock (the simulator passes its sim time).
//
// Before the first command arrives the gate applies `initial` (e.g. holding the spawn pose)
// and no timeout runs: a simulator started before its controller keeps the robot standing.
// Once commands have been received, silence longer than `timeout` means damping until the
// next valid command.
#include <cstdint>
#include <optional>
#include <string>

#include "mato/sim/command_check.hpp"
#include "mato/sim/motor.hpp"

namespace mato::sim {

class CommandGate {
 public:
  CommandGate(CommandLimits limits, double timeout, JointCommand initial);

  // Accepts the command (returns nullopt) or rejects it with the reason; a rejected command
  // changes nothing: the last valid one holds.
  std::optional<std::string> offer(const JointCommand& command, double now);
  void set_estop(bool engaged) { estop_ = engaged; }
  // Counts a command refused before it could be offered (e.g. malformed on the wire).
  void note_rejected() { ++rejected_; }

  // The drive mode at `now`; counts each entry into the timeout.
  MotorMode update(double now);
  const JointCommand& command() const { return command_; }

  // Back to `initial`, as before any command (a simulator reset).
  void reset(JointCommand initial);

  bool estopped() const { return estop_; }
  bool timed_out() const { return timed_out_; }
  bool received_any() const { return last_accepted_.has_value(); }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t timeouts() const { return timeouts_; }
  double timeout() const { return timeout_; }

 private:
  CommandLimits limits_;
  double timeout_;
  JointCommand command_;
  std::optional<double> last_accepted_;  // time of the last valid command
  bool estop_ = false;
  bool timed_out_ = false;
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t timeouts_ = 0;
};

}  // namespace mato::sim
