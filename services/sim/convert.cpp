#include "convert.hpp"

namespace mato::sim_service {

dds::RobotStateData robot_state_of(const sim::SimState& state) {
  dds::RobotStateData out;
  out.base_source = dds::BaseSource::GroundTruth;
  out.q = state.q;
  out.v = state.v;
  out.tau = state.tau;
  out.imu.orientation = state.imu.orientation;
  out.imu.angular_velocity = state.imu.angular_velocity;
  out.imu.linear_acceleration = state.imu.linear_acceleration;
  out.foot_contact = state.foot_contact;
  out.sim_time = to_nanoseconds(state.time);
  out.foot_force = state.foot_force;
  out.foot_force_source = dds::ForceSource::GroundTruth;  // what ODE applied
  return out;
}

sim::JointCommand joint_command_of(const dds::JointCommandData& command) {
  sim::JointCommand out;
  out.q_des = command.q_des;
  out.qd_des = command.qd_des;
  out.kp = command.kp;
  out.kd = command.kd;
  out.tau_ff = command.tau_ff;
  out.leg_mode = command.leg_mode;
  return out;
}

}  // namespace mato::sim_service
