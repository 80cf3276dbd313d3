// Trajectory.
#include <string_view>

#include "validator.hpp"

namespace mato::dds {

using detail::Validator;

std::optional<std::string> validate(const mato_msg_Trajectory& msg) {
  Validator v("Trajectory");
  detail::check_header(v, msg.header);
  v.terminated("robot", msg.robot);
  v.terminated("motion", msg.motion);
  const auto& names = msg.joint_names;
  v.at_most("joint_names", names, 32);
  if (v.ok() && names._length != 0 && names._length != mato_msg_NUM_JOINTS)
    v.fail("joint_names", "has {} entries, expected {} (or none)", names._length,
           mato_msg_NUM_JOINTS);
  for (std::uint32_t i = 0; i < names._length && v.ok(); ++i) {
    auto scope = v.element("joint_names", i);
    v.non_empty("", names._buffer[i]);
    for (std::uint32_t j = 0; j < i && v.ok(); ++j)
      if (std::string_view(names._buffer[i]) == std::string_view(names._buffer[j]))
        v.fail("", "'{}' repeats joint_names[{}]", names._buffer[i], j);
  }
  v.at_most("knots", msg.knots, mato_msg_MAX_KNOTS);
  if (v.ok() && msg.knots._length == 0) v.fail("knots", "is empty");
  detail::check_knot_times(v, msg.knots);
  for (std::uint32_t i = 0; i < msg.knots._length && v.ok(); ++i) {
    auto scope = v.element("knots", i);
    const mato_msg_TrajectoryKnot& k = msg.knots._buffer[i];
    detail::check_base(v, k.base);
    detail::check_joints(v, k.joints);
    detail::check_vec3s(v, "contact_force", k.contact_force);
    v.finite("linear_momentum", k.linear_momentum);
    v.finite("angular_momentum", k.angular_momentum);
    v.finite("com", k.com);
    detail::check_vec3s(v, "foot_position", k.foot_position);
  }
  return std::move(v).result();
}

}  // namespace mato::dds
