#include "mato/sim/command_gate.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::sim {

CommandGate::CommandGate(CommandLimits limits, double timeout, JointCommand initial)
    : limits_(std::move(limits)), timeout_(timeout), command_(std::move(initial)) {
  ensure(std::isfinite(timeout_) && timeout_ > 0.0, "command gate: timeout must be > 0 s, got {}", timeout_);
  if (auto error = check_command(command_, limits_)) fail("command gate: the initial command is invalid: {}", *error);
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
  if (engaged) estop_latched_ = true;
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
  return (estop_latched_ || awaiting_command_ || timed_out_) ? MotorMode::Damping : MotorMode::Command;
}

void CommandGate::reset(JointCommand initial) {
  if (auto error = check_command(initial, limits_)) fail("command gate: the reset command is invalid: {}", *error);
  command_ = std::move(initial);
  last_accepted_.reset();
  timed_out_ = false;
}

}  // namespace mato::sim
