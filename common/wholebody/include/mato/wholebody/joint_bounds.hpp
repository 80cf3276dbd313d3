#pragma once
// The knot's box-bound constraint terms (knot_constraints.hpp), each an ocp::BoundConstraint over
// the joints' slice of the state or the controls, with the robot YAML's limits (2 rows per joint:
// upper, lower):
//
//   joint_position  lower_j <= q_j <= upper_j, in units of 1 rad, over the joint angles
//   joint_velocity  -limit_j <= v_j <= limit_j (the operating speed limit), in units of the limit
//   torque          -effort_j <= u_j <= effort_j, in units of the effort; running knots (u are
//                   the joint torques, nu = nv - 6)
#include <memory>

#include "mato/model/model.hpp"
#include "mato/ocp/bound_constraint.hpp"

namespace mato::wholebody {

// nu: the knot's controls (the terms do not depend on them).
std::shared_ptr<const ocp::BoundConstraint> joint_position_bounds(const model::Model& model,
                                                                  int nu);
std::shared_ptr<const ocp::BoundConstraint> joint_velocity_bounds(const model::Model& model,
                                                                  int nu);
std::shared_ptr<const ocp::BoundConstraint> torque_bounds(const model::Model& model);

}  // namespace mato::wholebody
