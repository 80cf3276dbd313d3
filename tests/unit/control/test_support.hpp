#pragma once
// Shared by the control tests: the Mini Cheetah, and plans built by hand (the planner does not
// exist yet): a standing plan, a plan rolled out through the MPC's own discrete model written
// out independently here, and a ballistic twist integrated from the model.
#include <functional>
#include <string>

#include "mato/control/plan.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/trajectory.hpp"

namespace mato::control::testing {

const model::Robot& mini_cheetah();

// The standing configuration of the robot YAML, base at `height` with orientation rpy.
ConfigVector standing_configuration(const model::Robot& robot, const Vec3& rpy = Vec3::Zero(),
                                    double height = -1.0);

// A knot at (q, v) with everything derived from the model: h = A v, CoM, feet.
motion::TrajectoryKnot make_knot(const model::Robot& robot, double t, const ConfigVector& q,
                                 const VelocityVector& v, const LegVectors& forces,
                                 const ContactSet& contacts);

// Vertical foot forces that balance gravity and have zero moment about the CoM (least-norm
// solution of the three balance equations), for the legs in `contacts`.
LegVectors balancing_forces(const model::Robot& robot, const ConfigVector& q,
                            const ContactSet& contacts);

// A plan that stands still at q for `duration` s with knots every dt.
motion::Trajectory standing_trajectory(const model::Robot& robot, const ConfigVector& q,
                                       double duration, double dt);

// A flight phase integrated exactly from the model: the joints follow `joints(t)` (position,
// velocity) and the base follows from the momentum, which changes only by gravity
// (k = k0 + m g t, l = l0). RK4 on nu_b = A_b^-1 (h - A_j qd_j) with `substeps` per knot.
struct JointMotion {
  std::function<JointVector(double)> position;
  std::function<JointVector(double)> velocity;
};
motion::Trajectory ballistic_trajectory(const model::Robot& robot, const ConfigVector& q0,
                                        const Vec6& h0, const JointMotion& joints, double duration,
                                        double dt, int substeps = 20);

// The base twist (world) that gives momentum h at (q, qd_j).
Vec6 base_velocity_for_momentum(const model::Robot& robot, model::Data& data, const ConfigVector& q,
                                const Vec6& h, const JointVector& qd_j);

Plan make_plan(motion::Trajectory trajectory);

}  // namespace mato::control::testing
