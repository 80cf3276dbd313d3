#include "mato/dds/convert_trajectory.hpp"

#include "convert_detail.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

using namespace detail;

Sample<mato_msg_Trajectory> to_msg(const motion::Trajectory& trajectory, std::uint64_t plan_id,
                                   std::span<const std::string> joint_names) {
  ensure(trajectory.size() <= mato_msg_MAX_KNOTS, "trajectory of motion '{}' has {} knots, a message holds at most {}",
         trajectory.motion, trajectory.size(), mato_msg_MAX_KNOTS);
  ensure(joint_names.empty() || joint_names.size() == kNumJoints,
         "trajectory of motion '{}': {} joint names given, expected {} (or none)", trajectory.motion,
         joint_names.size(), kNumJoints);
  Sample<mato_msg_Trajectory> sample;
  mato_msg_Trajectory& msg = sample.get();
  msg.plan_id = plan_id;
  assign(msg.robot, trajectory.robot, "Trajectory.robot");
  assign(msg.motion, trajectory.motion, "Trajectory.motion");
  resize(msg.joint_names, static_cast<std::uint32_t>(joint_names.size()));
  for (std::size_t i = 0; i < joint_names.size(); ++i)
    assign(msg.joint_names._buffer[i], joint_names[i], "Trajectory.joint_names");
  resize(msg.knots, static_cast<std::uint32_t>(trajectory.size()));
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const motion::TrajectoryKnot& in = trajectory.knots[i];
    mato_msg_TrajectoryKnot& out = msg.knots._buffer[i];
    out.time_ns = ns_of(in.time);
    copy_to(in.q.head<3>(), out.base.position);
    copy_to(in.q.segment<4>(3), out.base.orientation);
    copy_to(in.v.head<3>(), out.base.linear_velocity);
    copy_to(in.v.segment<3>(3), out.base.angular_velocity);
    copy_to(in.q.tail<kNumJoints>(), out.joints.position);
    copy_to(in.v.tail<kNumJoints>(), out.joints.velocity);
    copy_to(in.tau, out.joints.effort);
    copy_to(in.forces, out.contact_force);
    copy_to(in.h.head<3>(), out.linear_momentum);
    copy_to(in.h.tail<3>(), out.angular_momentum);
    copy_to(in.com, out.com);
    copy_to(in.feet, out.foot_position);
    copy_to(in.contacts, out.in_contact);
  }
  return sample;
}

motion::Trajectory from_msg(const mato_msg_Trajectory& msg) {
  ensure_valid(msg);
  motion::Trajectory trajectory;
  trajectory.robot = text_of(msg.robot);
  trajectory.motion = text_of(msg.motion);
  trajectory.knots.resize(msg.knots._length);
  for (std::uint32_t i = 0; i < msg.knots._length; ++i) {
    const mato_msg_TrajectoryKnot& in = msg.knots._buffer[i];
    motion::TrajectoryKnot& out = trajectory.knots[i];
    out.time = seconds_of(in.time_ns);
    copy_from(in.base.position, out.q.head<3>());
    copy_from(in.base.orientation, out.q.segment<4>(3));
    copy_from(in.joints.position, out.q.tail<kNumJoints>());
    copy_from(in.base.linear_velocity, out.v.head<3>());
    copy_from(in.base.angular_velocity, out.v.segment<3>(3));
    copy_from(in.joints.velocity, out.v.tail<kNumJoints>());
    copy_from(in.joints.effort, out.tau);
    out.forces = legs_of(in.contact_force);
    copy_from(in.linear_momentum, out.h.head<3>());
    copy_from(in.angular_momentum, out.h.tail<3>());
    out.com = vec3_of(in.com);
    out.feet = legs_of(in.foot_position);
    out.contacts = contacts_of(in.in_contact);
  }
  return trajectory;
}

std::vector<std::string> joint_names_of(const mato_msg_Trajectory& msg) {
  std::vector<std::string> names;
  for (const auto& name : elements(msg.joint_names)) names.emplace_back(text_of(name));
  return names;
}

}  // namespace mato::dds
