#pragma once
// RobotState and JointCommand samples <-> the project's vectors (DESIGN.md conventions:
// q = [p, quaternion x y z w, joints], v = [base linear, base angular (world), joint rates]).
#include <array>

#include "mato/core/clock.hpp"
#include "mato/core/leg_mode.hpp"
#include "mato/dds/messages.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::dds {

enum class BaseSource { GroundTruth, Estimated, Unknown };
// Where RobotStateData::foot_force came from (simulator, estimator, nowhere).
enum class ForceSource { GroundTruth, Estimated, None };

struct ImuData {
  Quat orientation = Quat::Identity();      // body to world
  Vec3 angular_velocity = Vec3::Zero();     // body frame
  Vec3 linear_acceleration = Vec3::Zero();  // body frame, includes gravity
};

struct RobotStateData {
  Nanoseconds stamp = 0;
  std::uint64_t seq = 0;
  BaseSource base_source = BaseSource::GroundTruth;
  motion::ConfigVector q = motion::neutral_configuration();
  motion::VelocityVector v = motion::VelocityVector::Zero();
  motion::JointVector tau = motion::JointVector::Zero();  // measured joint torques
  ImuData imu;
  motion::ContactSet foot_contact{};
  // The source's own clock: sim time since the last reset (mato-sim), loop time since start
  // (mato-gateway). Monotonic within a run; header stamps are the wall clock.
  Nanoseconds sim_time = 0;
  motion::LegVectors foot_force = motion::LegVectors::Zero();  // N, world, ground on each foot
  ForceSource foot_force_source = ForceSource::None;
};

struct JointCommandData {
  Nanoseconds stamp = 0;
  std::uint64_t seq = 0;
  std::uint64_t plan_id = 0;
  motion::JointVector q_des = motion::JointVector::Zero();
  motion::JointVector qd_des = motion::JointVector::Zero();
  motion::JointVector kp = motion::JointVector::Zero();
  motion::JointVector kd = motion::JointVector::Zero();
  motion::JointVector tau_ff = motion::JointVector::Zero();
  std::array<LegMode, kNumLegs> leg_mode{};  // all disabled
};

// to_msg copies stamp and seq as they are (Writer::publish overwrites them).
mato_msg_RobotState to_msg(const RobotStateData& state);
mato_msg_JointCommand to_msg(const JointCommandData& command);
// Validate first; a bad sample throws mato::Error naming the field.
RobotStateData from_msg(const mato_msg_RobotState& msg);
JointCommandData from_msg(const mato_msg_JointCommand& msg);

}  // namespace mato::dds
