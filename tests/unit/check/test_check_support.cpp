#include "test_check_support.hpp"

#include <Eigen/QR>

#include "mato/model/configuration.hpp"
#include "mato/model/jacobian.hpp"
#include "mato/model/kinematics.hpp"
#include "mato/model/rnea.hpp"

namespace mato::check::test {

const model::Robot& mini_cheetah() {
  static const model::Robot robot =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  return robot;
}

const model::Robot& a1() {
  static const model::Robot robot =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/a1.yaml");
  return robot;
}

motion::MotionSpec stand_spec(const model::Robot& robot, int knots, bool stance) {
  motion::MotionSpec spec;
  spec.name = "hand_made";
  spec.robot = robot.config.robot;
  spec.options.time_step = 0.01;
  spec.options.friction = 0.6;
  spec.duration = 0.01 * (knots - 1);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  if (stance) {
    for (auto& leg : intervals) leg.push_back({0.0, spec.duration});
  }
  spec.contacts = motion::ContactSchedule(intervals, spec.duration, spec.options.time_step);
  spec.terrain = motion::Terrain::flat(0.0);
  return spec;
}

motion::ConfigVector standing_q(const model::Robot& robot) {
  motion::ConfigVector q = motion::neutral_configuration();
  q[2] = robot.config.standing_base_height;
  for (int j = 0; j < kNumJoints; ++j)
    q[7 + j] = robot.config.standing_joints[static_cast<std::size_t>(j)];
  return q;
}

Vec3 foot_position(const model::Robot& robot, const motion::ConfigVector& q, int leg) {
  model::Data data(robot.model);
  model::forward_kinematics(robot.model, data, q);
  return model::frame_placement(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)])
      .translation;
}

void balance(const model::Robot& robot, const motion::ConfigVector& q, const Vec3& gravity,
             const motion::ContactSet& contacts, motion::TrajectoryKnot& knot) {
  model::Model m = robot.model;
  m.gravity = gravity;
  model::Data data(m);
  const VecX g = model::gravity_terms(m, data, q);
  model::forward_kinematics(m, data, q);
  MatX Jt = MatX::Zero(m.nv, 12);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!contacts[static_cast<std::size_t>(leg)]) continue;
    MatX J = MatX::Zero(3, m.nv);
    model::frame_point_jacobian(m, data, robot.foot_frames[static_cast<std::size_t>(leg)], J);
    Jt.middleCols(3 * leg, 3) = J.transpose();
  }
  // The base is unactuated: its 6 rows fix the forces (minimum norm), the joints take the rest.
  const VecX f = Jt.topRows(6).completeOrthogonalDecomposition().solve(g.head(6));
  knot.q = q;
  knot.v.setZero();
  knot.tau = g.tail(kNumJoints) - Jt.bottomRows(kNumJoints) * f;
  for (int leg = 0; leg < kNumLegs; ++leg) knot.forces.col(leg) = f.segment<3>(3 * leg);
  knot.contacts = contacts;
}

motion::Trajectory standing_plan(const model::Robot& robot, int knots) {
  motion::Trajectory plan;
  plan.robot = robot.config.robot;
  plan.motion = "hand_made";
  motion::TrajectoryKnot knot;
  balance(robot, standing_q(robot), Vec3(0, 0, -9.81), {true, true, true, true}, knot);
  for (int k = 0; k < knots; ++k) {
    knot.time = 0.01 * k;
    plan.knots.push_back(knot);
  }
  return plan;
}

motion::ConfigVector move_foot(const model::Robot& robot, const motion::ConfigVector& q, int leg,
                               const Vec3& offset) {
  const Vec3 target = foot_position(robot, q, leg) + offset;
  motion::ConfigVector out = q;
  model::Data data(robot.model);
  const int first = 6 + 3 * leg;  // the leg's velocity columns
  for (int it = 0; it < 50; ++it) {
    model::forward_kinematics(robot.model, data, out);
    const Vec3 p =
        model::frame_placement(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)])
            .translation;
    if ((target - p).norm() < 1e-13) break;
    MatX J = MatX::Zero(3, robot.model.nv);
    model::frame_point_jacobian(robot.model, data, robot.foot_frames[static_cast<std::size_t>(leg)],
                                J);
    const Vec3 step = J.middleCols(first, 3).partialPivLu().solve(target - p);
    out.segment<3>(7 + 3 * leg) += step;
  }
  EXPECT_LT((foot_position(robot, out, leg) - target).norm(), 1e-12);
  return out;
}

void velocities_from_positions(const model::Robot& robot, motion::Trajectory& plan) {
  for (std::size_t k = 1; k < plan.size(); ++k) {
    const double dt = plan.knots[k].time - plan.knots[k - 1].time;
    plan.knots[k].v =
        model::difference(robot.model, VecX(plan.knots[k - 1].q), VecX(plan.knots[k].q)) / dt;
  }
}

}  // namespace mato::check::test
