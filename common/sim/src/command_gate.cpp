#include "mato/sim/command_gate.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::sim {

CommandGate::CommandGate(CommandLimits limits, double timeout, JointCommand initial)
    : limits_(std::move(limits)), timeout_(timeout), command_(initial),
      initial_(std::move(initial)) {
  ensure(std::isfinite(timeout_) && timeout_ > 0.0, "command gate: timeout must be > 0 s, got {}",
         timeout_);
  if (auto error = check_command(command_, limits_))
    fail("command gate: the initial command is invalid: {}", *error);
}

bool CommandGate::arm() {
  if (estop_latched_) {
    ++arm_refusals_;
    return false;
  }
  armed_ = true;
  return true;
}

std::optional<std::string> CommandGate::offer(const JointCommand& command, double now) {
  if (auto error = check_command(command, limits_)) {
    ++rejected_;
    return error;
  }
  command_ = command;
  last_accepted_ = now;
  timed_out_ = false;
  if (!estop_latched_) awaiting_command_ = false;
  ++accepted_;
  return std::nullopt;
}

void CommandGate::set_estop(bool engaged) {
  if (engaged && !estop_latched_) ++estops_;
  estop_engaged_ = engaged;
  if (engaged) {
    estop_latched_ = true;
    armed_ = false;
    driven_ = true;  // the drives damped: back to `initial` would be a jump to the spawn pose
  }
}

bool CommandGate::clear_estop() {
  if (!estop_latched_ || estop_engaged_) return false;
  estop_latched_ = false;
  awaiting_command_ = true;
  return true;
}

MotorMode CommandGate::update(double now) {
  if (last_accepted_ && !timed_out_ && now - *last_accepted_ > timeout_) {
    timed_out_ = true;
    ++timeouts_;
  }
  if (estop_latched_) return MotorMode::Damping;
  if (!armed_) return driven_ ? MotorMode::Damping : MotorMode::Command;  // command() is `initial`
  if (awaiting_command_ || timed_out_) return MotorMode::Damping;
  if (last_accepted_) driven_ = true;
  return MotorMode::Command;
}

void CommandGate::reset(JointCommand initial) {
  if (auto error = check_command(initial, limits_))
    fail("command gate: the reset command is invalid: {}", *error);
  command_ = initial;
  initial_ = std::move(initial);
  last_accepted_.reset();
  timed_out_ = false;
  driven_ = false;
}

}  // namespace mato::sim
