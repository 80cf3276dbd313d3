#pragma once
// Bit-for-bit comparison of received samples, field by field: the generated structs have
// padding (after an enum, after bool arrays) whose bytes the deserializer leaves undefined, so
// a memcmp of whole structs could fail on identical content.
#include <cstring>

#include "mato/dds/messages.hpp"

namespace mato::dds::test {

template <typename T> bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;  // only for padding-free members
}

inline bool same_content(const mato_msg_TrajectoryKnot& a, const mato_msg_TrajectoryKnot& b) {
  return a.time_ns == b.time_ns && same_bits(a.base, b.base) && same_bits(a.joints, b.joints) &&
         same_bits(a.contact_force, b.contact_force) &&
         same_bits(a.linear_momentum, b.linear_momentum) &&
         same_bits(a.angular_momentum, b.angular_momentum) && same_bits(a.com, b.com) &&
         same_bits(a.foot_position, b.foot_position) && same_bits(a.in_contact, b.in_contact);
}

inline bool same_content(const mato_msg_Trajectory& a, const mato_msg_Trajectory& b) {
  if (a.plan_id != b.plan_id || !same_bits(a.header, b.header) ||
      std::strcmp(a.robot, b.robot) != 0 || std::strcmp(a.motion, b.motion) != 0 ||
      a.joint_names._length != b.joint_names._length || a.knots._length != b.knots._length)
    return false;
  for (std::uint32_t i = 0; i < a.joint_names._length; ++i)
    if (std::strcmp(a.joint_names._buffer[i], b.joint_names._buffer[i]) != 0) return false;
  for (std::uint32_t i = 0; i < a.knots._length; ++i)
    if (!same_content(a.knots._buffer[i], b.knots._buffer[i])) return false;
  return true;
}

inline bool same_content(const mato_msg_RobotState& a, const mato_msg_RobotState& b) {
  return same_bits(a.header, b.header) && a.base_source == b.base_source &&
         same_bits(a.base, b.base) && same_bits(a.joints, b.joints) && same_bits(a.imu, b.imu) &&
         same_bits(a.foot_contact, b.foot_contact);
}

}  // namespace mato::dds::test
