#include "mato/wholebody/joint_bounds.hpp"

#include "constraint_support.hpp"

namespace mato::wholebody {

namespace {

// The joints follow the base: 7 configuration entries (position, quaternion), 6 tangent columns.
constexpr int kBaseConfiguration = 7;
constexpr int kBaseTangent = 6;

int joint_count(const model::Model& m) { return m.nv - kBaseTangent; }

// A symmetric limit per joint from a per-dof vector, each > 0.
VecX positive_limits(const VecX& per_dof, int nj, const char* what) {
  const VecX limits = per_dof.segment(kBaseTangent, nj);
  for (int j = 0; j < nj; ++j) {
    ensure(limits[j] > 0.0, "joint bounds: dof {} has {} {}", kBaseTangent + j, what, limits[j]);
  }
  return limits;
}

}  // namespace

std::shared_ptr<const ocp::BoundConstraint> joint_position_bounds(const model::Model& m, int nu) {
  const int nj = joint_count(m);
  return std::make_shared<const ocp::BoundConstraint>(
      2 * m.nv, nu,
      ocp::BoundConstraint::Slice{ocp::BoundConstraint::Over::State, kBaseConfiguration,
                                  kBaseTangent},
      m.lower_position_limit.segment(kBaseConfiguration, nj),
      m.upper_position_limit.segment(kBaseConfiguration, nj),
      VecX::Constant(nj, detail::kAngleUnit));
}

std::shared_ptr<const ocp::BoundConstraint> joint_velocity_bounds(const model::Model& m, int nu) {
  const int nj = joint_count(m);
  const VecX limit = positive_limits(m.velocity_limit, nj, "speed limit");
  return std::make_shared<const ocp::BoundConstraint>(
      2 * m.nv, nu,
      ocp::BoundConstraint::Slice{ocp::BoundConstraint::Over::State, m.nq + kBaseTangent,
                                  m.nv + kBaseTangent},
      -limit, limit, limit);
}

std::shared_ptr<const ocp::BoundConstraint> torque_bounds(const model::Model& m) {
  const int nj = joint_count(m);
  const VecX effort = positive_limits(m.effort_limit, nj, "effort limit");
  return std::make_shared<const ocp::BoundConstraint>(
      2 * m.nv, nj, ocp::BoundConstraint::Slice{ocp::BoundConstraint::Over::Control, 0, 0}, -effort,
      effort, effort);
}

}  // namespace mato::wholebody
