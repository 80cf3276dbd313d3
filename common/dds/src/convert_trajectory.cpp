#include "mato/dds/convert_trajectory.hpp"

#include "convert_detail.hpp"
#include "mato/dds/validate.hpp"

namespace mato::dds {

using namespace detail;

Sample<mato_msg_Trajectory> to_msg(const motion::Trajectory& trajectory, std::uint64_t plan_id,
                                   std::span<const std::string> joint_names) {
  ensure(trajectory.size() <= mato_msg_MAX_KNOTS,
         "trajectory of motion '{}' has {} knots, a message holds at most {}", trajectory.motion,
         trajectory.size(), mato_msg_MAX_KNOTS);
  ensure(joint_names.empty() || joint_names.size() == kNumJoints,
         "trajectory of motion '{}': {} joint names given, expected {} (or none)",
         trajectory.motion, joint_names.size(), kNumJoints);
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
    knot_to_msg(trajectory.knots[i], msg.knots._buffer[i]);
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
    knot_from_msg(msg.knots._buffer[i], trajectory.knots[i]);
  }
  return trajectory;
}

std::vector<std::string> joint_names_of(const mato_msg_Trajectory& msg) {
  std::vector<std::string> names;
  for (const auto& name : elements(msg.joint_names)) names.emplace_back(text_of(name));
  return names;
}

}  // namespace mato::dds
