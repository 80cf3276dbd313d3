#include "convert.hpp"

namespace mato::sim_service {

namespace {

sim::LegMode leg_mode_of(dds::LegMode mode) {
  switch (mode) {
    case dds::LegMode::disabled: return sim::LegMode::Disabled;
    case dds::LegMode::enabled: return sim::LegMode::Enabled;
    case dds::LegMode::low_torque: return sim::LegMode::LowTorque;
  }
  return sim::LegMode::Disabled;  // validated upstream; an unknown mode stays off
}

}  // namespace

dds::RobotStateData robot_state_of(const sim::SimState& state) {
  dds::RobotStateData out;
  out.base_source = dds::BaseSource::ground_truth;
  out.q = state.q;
  out.v = state.v;
  out.tau = state.tau;
  out.imu.orientation = state.imu.orientation;
  out.imu.angular_velocity = state.imu.angular_velocity;
  out.imu.linear_acceleration = state.imu.linear_acceleration;
  out.foot_contact = state.foot_contact;
  out.sim_time = to_nanoseconds(state.time);
  out.foot_force = state.foot_force;
  out.foot_force_source = dds::ForceSource::ground_truth;  // what ODE applied
  return out;
}

sim::JointCommand joint_command_of(const dds::JointCommandData& command) {
  sim::JointCommand out;
  out.q_des = command.q_des;
  out.qd_des = command.qd_des;
  out.kp = command.kp;
  out.kd = command.kd;
  out.tau_ff = command.tau_ff;
  for (std::size_t leg = 0; leg < out.leg_mode.size(); ++leg) out.leg_mode[leg] = leg_mode_of(command.leg_mode[leg]);
  return out;
}

}  // namespace mato::sim_service
