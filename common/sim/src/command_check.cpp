#include "mato/sim/command_check.hpp"

#include <cmath>

#include <spdlog/fmt/fmt.h>

namespace mato::sim {

CommandLimits CommandLimits::from_config(const MotorConfig& config, int num_joints) {
  CommandLimits limits;
  limits.max_kp.resize(num_joints);
  limits.max_kd.resize(num_joints);
  for (int j = 0; j < num_joints; ++j) {
    limits.max_kp[j] = config.max_kp[static_cast<std::size_t>(j % kJointsPerLeg)];
    limits.max_kd[j] = config.max_kd[static_cast<std::size_t>(j % kJointsPerLeg)];
  }
  return limits;
}

namespace {

std::optional<std::string> check_field(const VecX& values, const char* name, int expected) {
  if (values.size() != expected)
    return fmt::format("{} has {} entries, expected {} (one per joint)", name, values.size(),
                       expected);
  for (int j = 0; j < expected; ++j) {
    if (std::isnan(values[j])) return fmt::format("{}[{}] is NaN", name, j);
    if (!std::isfinite(values[j])) return fmt::format("{}[{}] is infinite", name, j);
  }
  return std::nullopt;
}

std::optional<std::string> check_gain(const VecX& values, const char* name, const VecX& max) {
  for (Eigen::Index j = 0; j < values.size(); ++j) {
    if (values[j] < 0.0) return fmt::format("{}[{}] = {} is negative", name, j, values[j]);
    if (values[j] > max[j])
      return fmt::format("{}[{}] = {} is above the limit {}", name, j, values[j], max[j]);
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> check_command(const JointCommand& command, const CommandLimits& limits) {
  const int n = limits.size();
  for (const auto& [values, name] :
       {std::pair{&command.q_des, "q_des"}, std::pair{&command.qd_des, "qd_des"},
        std::pair{&command.kp, "kp"}, std::pair{&command.kd, "kd"},
        std::pair{&command.tau_ff, "tau_ff"}}) {
    if (auto error = check_field(*values, name, n)) return error;
  }
  if (auto error = check_gain(command.kp, "kp", limits.max_kp)) return error;
  if (auto error = check_gain(command.kd, "kd", limits.max_kd)) return error;
  for (std::size_t leg = 0; leg < command.leg_mode.size(); ++leg) {
    const auto mode = static_cast<int>(command.leg_mode[leg]);
    if (mode < 0 || mode > static_cast<int>(LegMode::LowTorque))
      return fmt::format("leg_mode[{}] = {} is not a leg mode", leg, mode);
  }
  return std::nullopt;
}

}  // namespace mato::sim
