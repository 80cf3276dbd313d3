#pragma once
// The controller's view of the robot: what it measures and what it commands. Plain values in
// the project's conventions (q = [p, quaternion x y z w, joints], v = [base linear, base
// angular (world), joint rates]); the service converts them to and from DDS samples.
#include <array>

#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::control {

using motion::ConfigVector;
using motion::ContactSet;
using motion::JointVector;
using motion::LegVectors;
using motion::VelocityVector;

struct RobotState {
  ConfigVector q = motion::neutral_configuration();
  VelocityVector v = VelocityVector::Zero();
  ContactSet foot_contact{};     // contact sensing, where the robot has it
  bool contact_sensing = false;  // whether foot_contact means anything
};

// The Mini Cheetah spine's joint law, per joint:
//   tau = kp (q_des - q) + kd (qd_des - qd) + tau_ff      (then clamped by the spine).
struct JointCommand {
  JointVector q_des = JointVector::Zero();
  JointVector qd_des = JointVector::Zero();
  JointVector kp = JointVector::Zero();
  JointVector kd = JointVector::Zero();
  JointVector tau_ff = JointVector::Zero();

  bool all_finite() const {
    return q_des.allFinite() && qd_des.allFinite() && kp.allFinite() && kd.allFinite() &&
           tau_ff.allFinite();
  }
  // The torque the spine would apply at joint state (q, qd), before its clamps.
  JointVector torque_at(const JointVector& q, const JointVector& qd) const {
    return (kp.array() * (q_des - q).array() + kd.array() * (qd_des - qd).array()).matrix() +
           tau_ff;
  }
};

// Per-kind joint gains (abad, hip, knee), expanded to all twelve joints.
struct JointGains {
  std::array<double, kJointsPerLeg> kp{};
  std::array<double, kJointsPerLeg> kd{};
  double kp_of(int joint) const { return kp[static_cast<std::size_t>(joint % kJointsPerLeg)]; }
  double kd_of(int joint) const { return kd[static_cast<std::size_t>(joint % kJointsPerLeg)]; }
};

// Joint index of leg `leg`'s joint `kind` (0 abad, 1 hip, 2 knee).
inline constexpr int joint_index(int leg, int kind) { return kJointsPerLeg * leg + kind; }
inline constexpr int kKnee = 2;

}  // namespace mato::control
