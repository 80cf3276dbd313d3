#include "mato/control/state_bounds.hpp"

#include <cmath>

#include <spdlog/fmt/fmt.h>

#include "mato/core/error.hpp"

namespace mato::control {

void validate(const StateBounds& b) {
  const auto positive = [](double value, const char* name) {
    ensure(std::isfinite(value) && value > 0.0, "state bounds: {} must be finite and > 0, got {}",
           name, value);
  };
  positive(b.joint_position_margin, "joint_position_margin");
  positive(b.joint_velocity_factor, "joint_velocity_factor");
  positive(b.max_base_speed, "max_base_speed");
  positive(b.max_base_rate, "max_base_rate");
  positive(b.max_base_distance, "max_base_distance");
}

std::optional<std::string> check_state_bounds(const RobotState& state,
                                              const model::RobotConfig& robot,
                                              const StateBounds& b) {
  return check_state_bounds(state.q, state.v, robot, b, "RobotState");
}

std::optional<std::string> check_state_bounds(const ConfigVector& q_all,
                                              const VelocityVector& v_all,
                                              const model::RobotConfig& robot, const StateBounds& b,
                                              std::string_view field) {
  const double distance = q_all.head<3>().norm();
  if (distance > b.max_base_distance)
    return fmt::format("{}.base.position is {:.6g} m from the origin, beyond {:.6g} m", field,
                       distance, b.max_base_distance);
  const double speed = v_all.head<3>().norm();
  if (speed > b.max_base_speed)
    return fmt::format("{}.base.linear_velocity = {:.6g} m/s is beyond {:.6g} m/s", field, speed,
                       b.max_base_speed);
  const double rate = v_all.segment<3>(3).norm();
  if (rate > b.max_base_rate)
    return fmt::format("{}.base.angular_velocity = {:.6g} rad/s is beyond {:.6g} rad/s", field,
                       rate, b.max_base_rate);
  for (int j = 0; j < kNumJoints; ++j) {
    const model::JointLimitConfig& limit =
        robot.joint_limits[static_cast<std::size_t>(j % kJointsPerLeg)];
    const double q = q_all[7 + j];
    if (q < limit.lower - b.joint_position_margin || q > limit.upper + b.joint_position_margin)
      return fmt::format(
          "{}.joints.position[{}] = {:.6g} is beyond the limits [{:.6g}, {:.6g}] by more than "
          "{:.6g} rad",
          field, j, q, limit.lower, limit.upper, b.joint_position_margin);
    const double qd = v_all[6 + j];
    const double max_qd = b.joint_velocity_factor * limit.velocity;
    if (std::abs(qd) > max_qd)
      return fmt::format(
          "{}.joints.velocity[{}] = {:.6g} rad/s is beyond {:.6g} rad/s ({:.6g} x the limit "
          "{:.6g})",
          field, j, qd, max_qd, b.joint_velocity_factor, limit.velocity);
  }
  return std::nullopt;
}

}  // namespace mato::control
