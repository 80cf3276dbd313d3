#pragma once
// Contract: the joints against the robot YAML's operating limits (RobotConfig::joint_limits,
// per joint kind):
//   position  max(q - upper, lower - q) <= 0 (rad), every knot;
//   velocity  |qdot| <= velocity (rad/s), every knot (the post-impact one at a touchdown);
//   effort    |tau| <= effort (N m), knots 0 .. n-2 (the last knot's torque is a copy);
//   torque-speed  |tau_k| <= max_torque(qdot_k) = min(effort, stall (1 - |qdot| / no_load))
//             (N m), knots 0 .. n-2, only for robots whose YAML has the line.
// Velocity, effort and torque-speed samples are ranked relative to their bound (a knee and an
// abad with different limits are compared by how far past their own limit they are).
#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

struct JointResults {
  CheckResult position = make_result(CheckKind::JointPosition, Sense::AtMost, "rad");
  CheckResult velocity = make_result(CheckKind::JointVelocity, Sense::AtMost, "rad/s");
  CheckResult effort = make_result(CheckKind::JointEffort, Sense::AtMost, "N m");
  CheckResult torque_speed = make_result(CheckKind::TorqueSpeed, Sense::AtMost, "N m");
};

JointResults check_joints(const CheckModel& cm, const motion::Trajectory& trajectory);

}  // namespace mato::check
