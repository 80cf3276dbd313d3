#pragma once
// Hand-made plans for the checker's tests: a Mini Cheetah standing in static balance, moved
// feet (inverse kinematics by Newton steps on the model's point Jacobian), simple specs.
#include <string>

#include <gtest/gtest.h>

#include "mato/check/check.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::check::test {

const model::Robot& mini_cheetah();
const model::Robot& a1();

// A spec of `knots` knots at dt 0.01 s with every leg in stance throughout (or none, if
// `stance` is false), flat ground at 0, friction 0.6.
motion::MotionSpec stand_spec(const model::Robot& robot, int knots, bool stance = true);

// The standing pose of the robot's YAML (feet spheres touching z = 0).
motion::ConfigVector standing_q(const model::Robot& robot);

// tau and the min-norm forces of the feet in `contacts` that hold q at rest under `gravity`:
// g(q) = [0; tau] + sum J^T f (least squares on the base rows, then the joint rows).
void balance(const model::Robot& robot, const motion::ConfigVector& q, const Vec3& gravity,
             const motion::ContactSet& contacts, motion::TrajectoryKnot& knot);

// `knots` identical knots of the standing robot in static balance, every foot in stance.
motion::Trajectory standing_plan(const model::Robot& robot, int knots);

// q with leg `leg`'s foot frame moved by `offset` (world), the base and other legs unchanged.
motion::ConfigVector move_foot(const model::Robot& robot, const motion::ConfigVector& q, int leg,
                               const Vec3& offset);

// Foot frame position at q.
Vec3 foot_position(const model::Robot& robot, const motion::ConfigVector& q, int leg);

// Sets v_k = (q_k (-) q_{k-1}) / dt for k >= 1 (v_0 unchanged): the planner's position update.
void velocities_from_positions(const model::Robot& robot, motion::Trajectory& plan);

}  // namespace mato::check::test
