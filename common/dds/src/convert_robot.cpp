#include "mato/dds/convert_robot.hpp"

#include <cstring>

#include "convert_detail.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

using namespace detail;

namespace {

static_assert(mato_msg_NUM_JOINTS == kNumJoints && mato_msg_NUM_LEGS == kNumLegs,
              "idl/ and mato::core disagree on the robot's size");
static_assert(static_cast<int>(BaseSource::Unknown) == mato_msg_BASE_UNKNOWN &&
                  static_cast<int>(ForceSource::None) == mato_msg_FORCE_NONE,
              "the enums of convert_robot.hpp follow robot.idl's order");

}  // namespace

mato_msg_RobotState to_msg(const RobotStateData& state) {
  mato_msg_RobotState msg;
  std::memset(&msg, 0, sizeof msg);
  msg.header.stamp_ns = state.stamp;
  msg.header.seq = state.seq;
  msg.base_source = static_cast<mato_msg_BaseSource>(state.base_source);
  pack(state.q, state.v, state.tau, msg.base, msg.joints);
  const Quat& o = state.imu.orientation;
  msg.imu.orientation[0] = o.x();
  msg.imu.orientation[1] = o.y();
  msg.imu.orientation[2] = o.z();
  msg.imu.orientation[3] = o.w();
  copy_to(state.imu.angular_velocity, msg.imu.angular_velocity);
  copy_to(state.imu.linear_acceleration, msg.imu.linear_acceleration);
  copy_to(state.foot_contact, msg.foot_contact);
  msg.sim_time_ns = state.sim_time;
  copy_to(state.foot_force, msg.foot_force);
  msg.foot_force_source = static_cast<mato_msg_ForceSource>(state.foot_force_source);
  return msg;
}

RobotStateData from_msg(const mato_msg_RobotState& msg) {
  ensure_valid(msg);
  RobotStateData state;
  state.stamp = msg.header.stamp_ns;
  state.seq = msg.header.seq;
  state.base_source = static_cast<BaseSource>(msg.base_source);
  unpack(msg.base, msg.joints, state.q, state.v, state.tau);
  const double* o = msg.imu.orientation;
  state.imu.orientation = Quat(o[3], o[0], o[1], o[2]);  // Eigen takes w first
  state.imu.angular_velocity = vec3_of(msg.imu.angular_velocity);
  state.imu.linear_acceleration = vec3_of(msg.imu.linear_acceleration);
  state.foot_contact = contacts_of(msg.foot_contact);
  state.sim_time = msg.sim_time_ns;
  state.foot_force = legs_of(msg.foot_force);
  state.foot_force_source = static_cast<ForceSource>(msg.foot_force_source);
  return state;
}

// LegMode converts to and from the IDL's enum by value.
static_assert(static_cast<int>(LegMode::Disabled) == mato_msg_LEG_DISABLED &&
              static_cast<int>(LegMode::Enabled) == mato_msg_LEG_ENABLED &&
              static_cast<int>(LegMode::LowTorque) == mato_msg_LEG_LOW_TORQUE);

mato_msg_JointCommand to_msg(const JointCommandData& command) {
  mato_msg_JointCommand msg;
  std::memset(&msg, 0, sizeof msg);
  msg.header.stamp_ns = command.stamp;
  msg.header.seq = command.seq;
  msg.plan_id = command.plan_id;
  copy_to(command.q_des, msg.q_des);
  copy_to(command.qd_des, msg.qd_des);
  copy_to(command.kp, msg.kp);
  copy_to(command.kd, msg.kd);
  copy_to(command.tau_ff, msg.tau_ff);
  for (int leg = 0; leg < kNumLegs; ++leg)
    msg.leg_mode[leg] =
        static_cast<mato_msg_LegMode>(command.leg_mode[static_cast<std::size_t>(leg)]);
  return msg;
}

JointCommandData from_msg(const mato_msg_JointCommand& msg) {
  ensure_valid(msg);
  JointCommandData command;
  command.stamp = msg.header.stamp_ns;
  command.seq = msg.header.seq;
  command.plan_id = msg.plan_id;
  copy_from(msg.q_des, command.q_des);
  copy_from(msg.qd_des, command.qd_des);
  copy_from(msg.kp, command.kp);
  copy_from(msg.kd, command.kd);
  copy_from(msg.tau_ff, command.tau_ff);
  for (int leg = 0; leg < kNumLegs; ++leg)
    command.leg_mode[static_cast<std::size_t>(leg)] = static_cast<LegMode>(msg.leg_mode[leg]);
  return command;
}

}  // namespace mato::dds
