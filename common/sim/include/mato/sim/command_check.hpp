#pragma once
// Acceptance test of a joint command before it reaches the drives: right joint count, every
// number finite, gains inside [0, max] (sim config motors.max_kp / max_kd, per joint kind).
#include <optional>
#include <string>

#include "mato/sim/motor.hpp"

namespace mato::sim {

struct CommandLimits {
  VecX max_kp;  // per joint
  VecX max_kd;
  static CommandLimits from_config(const MotorConfig& config, int num_joints);
  int size() const { return static_cast<int>(max_kp.size()); }
};

// The first problem as one sentence naming the field and joint (e.g. "kp[4] = 900 is above
// the limit 500"), or nullopt if the command may be applied.
std::optional<std::string> check_command(const JointCommand& command, const CommandLimits& limits);

}  // namespace mato::sim
