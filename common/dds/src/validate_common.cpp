#include "validator.hpp"

namespace mato::dds::detail {

void check_header(Validator& v, const mato_msg_Header& header) {
  auto scope = v.field("header");
  v.non_negative_ns("stamp_ns", header.stamp_ns);
}

void check_base(Validator& v, const mato_msg_BaseState& base) {
  auto scope = v.field("base");
  v.finite("position", base.position);
  v.unit_quaternion("orientation", base.orientation);
  v.finite("linear_velocity", base.linear_velocity);
  v.finite("angular_velocity", base.angular_velocity);
}

void check_joints(Validator& v, const mato_msg_JointState& joints) {
  auto scope = v.field("joints");
  v.finite("position", joints.position);
  v.finite("velocity", joints.velocity);
  v.finite("effort", joints.effort);
}

void check_vec3s(Validator& v, std::string_view name,
                 const mato_msg_Vec3 (&values)[mato_msg_NUM_LEGS], double limit) {
  for (std::size_t leg = 0; leg < mato_msg_NUM_LEGS && v.ok(); ++leg) {
    auto scope = v.element(name, leg);
    v.bounded("", values[leg], limit);
  }
}

void check_symmetric(Validator& v, std::string_view name, const mato_msg_Mat3& m) {
  v.finite(name, m);
  if (!v.ok()) return;
  double scale = 0.0;
  for (double x : m) scale = std::max(scale, std::abs(x));
  for (int r = 0; r < 3 && v.ok(); ++r) {
    if (m[4 * r] < 0.0) v.fail(name, "has a negative diagonal entry ({}, {}) = {}", r, r, m[4 * r]);
    for (int c = r + 1; c < 3 && v.ok(); ++c)
      if (std::abs(m[3 * r + c] - m[3 * c + r]) > 1e-9 * std::max(scale, 1.0))
        v.fail(name, "is not symmetric: ({}, {}) = {} but ({}, {}) = {}", r, c, m[3 * r + c], c, r,
               m[3 * c + r]);
  }
}

}  // namespace mato::dds::detail
