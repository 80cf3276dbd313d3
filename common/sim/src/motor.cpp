#include "mato/sim/motor.hpp"

#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"

namespace mato::sim {

const char* to_string(MotorMode mode) {
  switch (mode) {
    case MotorMode::Command: return "command";
    case MotorMode::Damping: return "damping";
    case MotorMode::Off: return "off";
  }
  return "unknown";
}

JointCommand JointCommand::zero(int num_joints) {
  JointCommand c;
  c.q_des = VecX::Zero(num_joints);
  c.qd_des = VecX::Zero(num_joints);
  c.kp = VecX::Zero(num_joints);
  c.kd = VecX::Zero(num_joints);
  c.tau_ff = VecX::Zero(num_joints);
  return c;
}

JointCommand JointCommand::hold(const VecX& q, const VecX& kp, const VecX& kd) {
  ensure(kp.size() == q.size() && kd.size() == q.size(),
         "JointCommand::hold: {} positions but {} kp and {} kd", q.size(), kp.size(), kd.size());
  JointCommand c = zero(static_cast<int>(q.size()));
  c.q_des = q;
  c.kp = kp;
  c.kd = kd;
  return c;
}

DriveLimits DriveLimits::from_config(const MotorConfig& config, const VecX& effort_limit) {
  const Eigen::Index n = effort_limit.size();
  DriveLimits limits;
  limits.effort = effort_limit;
  limits.damping_kd.resize(n);
  limits.low_torque = config.low_torque_limit;
  for (Eigen::Index j = 0; j < n; ++j) limits.damping_kd[j] = config.damping_kd[j % kJointsPerLeg];
  if (config.torque_speed) {
    limits.stall_torque.resize(n);
    limits.no_load_velocity.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      limits.stall_torque[j] = config.torque_speed->stall_torque[j % kJointsPerLeg];
      limits.no_load_velocity[j] = config.torque_speed->no_load_velocity[j % kJointsPerLeg];
    }
  }
  return limits;
}

double available_torque(const DriveLimits& limits, int joint, double qd, double direction) {
  double limit = limits.effort[joint];
  const bool motoring = direction * qd > 0.0;  // torque along the motion: the back-EMF limits it
  if (motoring && limits.stall_torque.size() > 0) {
    const double line =
        limits.stall_torque[joint] * (1.0 - std::abs(qd) / limits.no_load_velocity[joint]);
    limit = std::min(limit, std::max(0.0, line));
  }
  return limit;
}

void drive_torques(const DriveLimits& limits, MotorMode mode, const JointCommand& command,
                   const VecX& q, const VecX& qd, VecX& tau) {
  const Eigen::Index n = limits.effort.size();
  ensure(q.size() == n && qd.size() == n && tau.size() == n,
         "drive_torques: {} joints, but q has {}, qd {}, tau {}", n, q.size(), qd.size(),
         tau.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    double wanted = 0.0;
    double mode_limit = limits.effort[j];
    switch (mode) {
      case MotorMode::Command: {
        const LegMode leg = command.leg_mode[static_cast<std::size_t>(j / kJointsPerLeg)];
        if (leg == LegMode::Disabled) {
          mode_limit = 0.0;
        } else {
          wanted = command.kp[j] * (command.q_des[j] - q[j]) +
                   command.kd[j] * (command.qd_des[j] - qd[j]) + command.tau_ff[j];
          if (leg == LegMode::LowTorque) mode_limit = std::min(mode_limit, limits.low_torque);
        }
        break;
      }
      case MotorMode::Damping: wanted = -limits.damping_kd[j] * qd[j]; break;
      case MotorMode::Off: mode_limit = 0.0; break;
    }
    const double limit =
        std::min(mode_limit, available_torque(limits, static_cast<int>(j), qd[j], wanted));
    tau[j] = std::clamp(wanted, -limit, limit);
  }
}

}  // namespace mato::sim
