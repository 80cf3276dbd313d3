#pragma once
// What reaches the drives: the last command that passed check_command, unless an e-stop is
// engaged or the command stream went quiet for longer than the timeout, in which case the drives
// fall back to damping. Pure logic over a caller's clock (the simulator passes its sim time).
//
// Before the first command arrives the gate applies `initial` (e.g. holding the spawn pose)
// and no timeout runs: a simulator started before its controller keeps the robot standing.
// Once commands have been received, silence longer than `timeout` means damping until the
// next valid command.
//
// The e-stop latches, as the gateway's does: once engaged, damping until an explicit clear
// while no source is engaged any more, and after the clear until the next valid command (a
// command accepted before the clear does not count: the controller must show it is there).
//
// Arming, as the gateway's safety layer: the gate starts disarmed, and disarmed it applies no
// controller command, whatever arrives (commands are still checked and counted, and the last
// valid one is what the drives follow once armed). Until a controller's command has been
// applied or an e-stop engaged since the start or the last reset, a disarmed gate applies
// `initial` (the robot keeps its spawn pose, as before any command); after that, it damps. An
// e-stop disarms, and arm() is refused while the e-stop is latched.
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
  // Whether any e-stop source is engaged now. Engaging latches; releasing alone does not clear.
  void set_estop(bool engaged);
  // An explicit clear: releases the latch if no source is engaged; returns whether it did.
  bool clear_estop();
  // Counts a command refused before it could be offered (e.g. malformed on the wire).
  void note_rejected() { ++rejected_; }
  // An operator's arm: from the next update the drives follow the commands. Refused (false, and
  // counted) while the e-stop is latched. disarm(): no controller command is applied any more.
  bool arm();
  void disarm() { armed_ = false; }

  // The drive mode at `now`; counts each entry into the timeout.
  MotorMode update(double now);
  // What the drives apply in MotorMode::Command: the last valid command once armed, `initial`
  // while disarmed.
  const JointCommand& command() const { return armed_ ? command_ : initial_; }

  // Back to `initial`, as before any command (a simulator reset). The e-stop and the arming
  // stay as they are.
  void reset(JointCommand initial);

  // Latched: from the first engagement to the clear.
  bool estopped() const { return estop_latched_; }
  bool estop_engaged() const { return estop_engaged_; }
  // After a clear, until the next valid command.
  bool awaiting_command() const { return awaiting_command_; }
  bool timed_out() const { return timed_out_; }
  bool armed() const { return armed_; }
  // Disarmed after a controller's command was applied: damping rather than `initial`.
  bool disarmed_after_driving() const { return !armed_ && driven_; }
  std::uint64_t arm_refusals() const { return arm_refusals_; }
  bool received_any() const { return last_accepted_.has_value(); }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t timeouts() const { return timeouts_; }
  std::uint64_t estops() const { return estops_; }  // engagements (entries into the latch)
  double timeout() const { return timeout_; }

 private:
  CommandLimits limits_;
  double timeout_;
  JointCommand command_;
  JointCommand initial_;
  bool armed_ = false;
  bool driven_ = false;  // a controller's command or an e-stop since the start or the last reset
  std::uint64_t arm_refusals_ = 0;
  std::optional<double> last_accepted_;  // time of the last valid command
  bool estop_engaged_ = false;
  bool estop_latched_ = false;
  bool awaiting_command_ = false;
  std::uint64_t estops_ = 0;
  bool timed_out_ = false;
  std::uint64_t accepted_ = 0;
  std::uint64_t rejected_ = 0;
  std::uint64_t timeouts_ = 0;
};

}  // namespace mato::sim
