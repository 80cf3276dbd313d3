#include "mato/check/joint_checks.hpp"

#include <algorithm>
#include <cmath>

namespace mato::check {

JointResults check_joints(const CheckModel& cm, const motion::Trajectory& trajectory) {
  JointResults out;
  bool has_line = false;
  for (const auto& limit : cm.config.joint_limits)
    has_line = has_line || limit.torque_speed.has_value();
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const motion::TrajectoryKnot& knot = trajectory.knots[k];
    const int ik = static_cast<int>(k);
    const bool control = k + 1 < trajectory.size();
    for (int j = 0; j < kNumJoints; ++j) {
      const model::JointLimitConfig& limit =
          cm.config.joint_limits[static_cast<std::size_t>(j % kJointsPerLeg)];
      const std::string& name = cm.joint_name(j);
      const double q = knot.q[7 + j], w = knot.v[6 + j], tau = knot.tau[j];
      out.position.consider(std::max(q - limit.upper, limit.lower - q), 0.0, ik, knot.time, name);
      out.velocity.consider(std::abs(w), limit.velocity, ik, knot.time, name, limit.velocity);
      if (!control) continue;
      out.effort.consider(std::abs(tau), limit.effort, ik, knot.time, name, limit.effort);
      if (limit.torque_speed) {
        // Relative to effort, not to the (possibly zero) line value, so the ranking stays finite.
        out.torque_speed.consider(std::abs(tau), limit.max_torque(w), ik, knot.time, name,
                                  limit.effort);
      }
    }
  }
  if (!has_line) out.torque_speed.note = "the robot YAML has no torque-speed line";
  return out;
}

}  // namespace mato::check
