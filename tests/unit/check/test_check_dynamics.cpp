// Dynamics, momentum and impulse checks against plans whose dynamics are known: static
// balance, free fall, a torque error of known size, and touchdowns solved by the model
// library's impulse dynamics (not by the checker's least squares).
#include <cmath>

#include "mato/check/dynamics_checks.hpp"
#include "mato/check/impulse_checks.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/contact_dynamics.hpp"
#include "mato/model/forward_dynamics.hpp"
#include "mato/model/rnea.hpp"
#include "test_check_support.hpp"

namespace mato::check::test {
namespace {

TEST(CheckDynamics, StandingInStaticBalancePassesEveryCheck) {
  const auto& robot = mini_cheetah();
  const motion::Trajectory plan = standing_plan(robot, 11);
  // The balance is independent of the checker: the vertical forces carry the weight.
  const double mass = model::total_mass(robot.model);
  EXPECT_NEAR(plan.knots[0].forces.row(2).sum(), mass * 9.81, 1e-9);
  const CheckReport report = check_plan(robot, stand_spec(robot, 11), plan);
  EXPECT_TRUE(report.passed()) << format_table(report);
  EXPECT_LT(report[CheckKind::DynamicsBase].worst, 1e-9);
  EXPECT_LT(report[CheckKind::DynamicsJoints].worst, 1e-9);
  EXPECT_LT(report[CheckKind::StanceDistance].worst, 1e-6);  // the YAML's pose: 1e-6 rad rounding
  EXPECT_EQ(report[CheckKind::DynamicsBase].samples, 10 * 6);
  EXPECT_FALSE(report[CheckKind::Momentum].applies());
  EXPECT_FALSE(report[CheckKind::ImpulseResidual].applies());
  EXPECT_FALSE(report[CheckKind::LiftoffForce].applies());
}

TEST(CheckDynamics, ResidualIsRneaWithTheContactForcesAsExternalForces) {
  // Identity: M a + b - [0; tau] - sum J^T f = rnea(q, v, a, forces at the feet) - [0; tau],
  // the second computed by the model's own external-force path.
  const auto& robot = mini_cheetah();
  const CheckModel cm = make_check_model(robot, stand_spec(robot, 2));
  CheckData data(cm);
  motion::TrajectoryKnot knot = standing_plan(robot, 1).knots[0];
  knot.v << 0.1, -0.2, 0.3, 0.5, -0.4, 0.2, 1, 2, -3, 0.5, 0.1, 0.7, -1, 2, 0.3, 0.4, -0.2, 0.1;
  knot.forces.col(1) += Vec3(3.0, -2.0, 5.0);
  VecX v_next = VecX(knot.v) * 0.9;
  const double dt = 0.01;
  const VecX r = euler_residual(cm, data, knot, v_next, dt);
  std::vector<model::PointForce> forces;
  for (int leg = 0; leg < kNumLegs; ++leg)
    forces.push_back({robot.foot_frames[leg], knot.forces.col(leg)});
  model::Data other(cm.model);
  VecX expected =
      model::rnea(cm.model, other, VecX(knot.q), VecX(knot.v), VecX((v_next - knot.v) / dt),
                  std::span<const model::PointForce>(forces));
  expected.tail(kNumJoints) -= knot.tau;
  EXPECT_LT((r - expected).norm(), 1e-9 * (1.0 + expected.norm()));
}

TEST(CheckDynamics, ATorqueErrorShowsAsThatJointsResidual) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[4].tau[5] += 1.5;  // FL_knee, N m; the bound is 1 % of 8.9 kg * 9.81 = 0.87 N m
  const CheckReport report = check_plan(robot, stand_spec(robot, 11), plan);
  const CheckResult& r = report[CheckKind::DynamicsJoints];
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.worst, 1.5, 1e-9);
  EXPECT_EQ(r.knot, 4);
  EXPECT_EQ(r.where, "FL_knee");
  EXPECT_NEAR(r.bound, 0.01 * model::total_mass(robot.model) * 9.81, 1e-12);
  EXPECT_TRUE(report[CheckKind::DynamicsBase].passed());
}

// Free fall from rest with zero torques: every body accelerates at g, nothing turns, so
// semi-implicit Euler gives v_{k+1} = v_k + dt g, p_{k+1} = p_k + dt v_{k+1}.
motion::Trajectory free_fall(const model::Robot& robot, int knots, double dt) {
  motion::Trajectory plan;
  plan.robot = robot.config.robot;
  plan.motion = "hand_made";
  motion::TrajectoryKnot knot;
  knot.q = standing_q(robot);
  knot.q[2] = 1.0;
  for (int k = 0; k < knots; ++k) {
    knot.time = dt * k;
    plan.knots.push_back(knot);
    knot.v[2] += dt * -9.81;
    knot.q[2] += dt * knot.v[2];
  }
  return plan;
}

TEST(CheckDynamics, FreeFallHasZeroResidualWithZeroForces) {
  const auto& robot = mini_cheetah();
  motion::MotionSpec spec = stand_spec(robot, 21, false);
  spec.terrain = motion::Terrain::none();
  const motion::Trajectory plan = free_fall(robot, 21, 0.01);
  // Contact-free spec: judged by momentum (linear momentum change = m g dt) and joint torques.
  const CheckReport report = check_plan(robot, spec, plan);
  EXPECT_TRUE(report.passed()) << format_table(report);
  EXPECT_LT(report[CheckKind::Momentum].worst, 1e-9);
  EXPECT_LT(report[CheckKind::DynamicsJoints].worst, 1e-9);
  EXPECT_FALSE(report[CheckKind::DynamicsBase].applies());
  // The Euler residual of the same intervals is zero too.
  const CheckModel cm = make_check_model(robot, spec);
  CheckData data(cm);
  EXPECT_LT(euler_residual(cm, data, plan.knots[3], VecX(plan.knots[4].v), 0.01).norm(), 1e-9);
}

TEST(CheckDynamics, FreeFallUnderAnotherGravityFailsMomentumByTheMissingWeight) {
  const auto& robot = mini_cheetah();
  motion::MotionSpec spec = stand_spec(robot, 21, false);
  spec.terrain = motion::Terrain::none();
  spec.gravity = Vec3::Zero();  // zero-g: the plan's fall is 9.81 m/s^2 too much
  const CheckReport report = check_plan(robot, spec, free_fall(robot, 21, 0.01));
  const CheckResult& r = report[CheckKind::Momentum];
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.worst, model::total_mass(robot.model) * 9.81, 1e-6);
  EXPECT_EQ(r.where, "force z");
}

// Semi-implicit Euler through the model's forward dynamics, torques +-amplitude flipped every
// knot on hips and knees: the Euler residual is zero by construction, the momentum is not kept.
motion::Trajectory whipping_flight(const model::Robot& robot, int knots, double dt,
                                   double amplitude) {
  motion::Trajectory plan = free_fall(robot, 1, dt);
  model::Data data(robot.model);
  for (int k = 0; k + 1 < knots; ++k) {
    motion::TrajectoryKnot& knot = plan.knots.back();
    for (int j = 0; j < kNumJoints; ++j) {
      knot.tau[j] = j % 3 == 0 ? 0.0 : ((k + j) % 2 == 0 ? amplitude : -amplitude);
    }
    VecX tau = VecX::Zero(robot.model.nv);
    tau.tail(kNumJoints) = knot.tau;
    motion::TrajectoryKnot next = knot;
    next.time = knot.time + dt;
    next.v =
        knot.v + dt * model::forward_dynamics(robot.model, data, VecX(knot.q), VecX(knot.v), tau);
    next.q = model::integrate(robot.model, VecX(knot.q), VecX(next.v), dt);
    plan.knots.push_back(next);
  }
  return plan;
}

TEST(CheckDynamics, EulerFlightThatWhipsTheLegsFailsMomentumNotTheEulerResidual) {
  const auto& robot = mini_cheetah();
  motion::MotionSpec spec = stand_spec(robot, 21, false);
  spec.terrain = motion::Terrain::none();
  const motion::Trajectory plan = whipping_flight(robot, 21, 0.01, 15.0);
  const CheckModel cm = make_check_model(robot, spec);
  CheckData data(cm);
  for (std::size_t k = 0; k + 1 < plan.size(); ++k) {
    EXPECT_LT(euler_residual(cm, data, plan.knots[k], VecX(plan.knots[k + 1].v), 0.01).norm(),
              1e-8);
  }
  const CheckReport report = check_plan(robot, spec, plan);
  EXPECT_FALSE(report[CheckKind::Momentum].passed()) << format_table(report);
  EXPECT_GT(report[CheckKind::Momentum].worst, report[CheckKind::Momentum].bound);
  EXPECT_TRUE(report[CheckKind::DynamicsJoints].passed()) << format_table(report);
}

// A landing: the robot falls freely for two knots onto its four feet at knot 2, arriving at
// drop_speed, and the plastic impact gives v+ (model::impulse_dynamics, the library's KKT solve).
motion::Trajectory landing_plan(const model::Robot& robot, double drop_speed, model::Data& data) {
  motion::Trajectory plan = standing_plan(robot, 5);
  const double dt = 0.01, g = 9.81;
  for (int k = 0; k < 2; ++k) {
    // v_k = -drop_speed + (2 - k) g dt, q_{k+1} = q_k + dt v_{k+1} (v_2 = v- = -drop_speed).
    plan.knots[k].v[2] = -drop_speed + (2 - k) * g * dt;
    plan.knots[k].q[2] += drop_speed * dt * (2 - k) - g * dt * dt * (2 - k) * (1 - k) / 2.0;
    plan.knots[k].contacts = {false, false, false, false};
    plan.knots[k].forces.setZero();
    plan.knots[k].tau = plan.knots[2].tau;
  }
  std::vector<model::FrameIndex> frames(robot.foot_frames.begin(), robot.foot_frames.end());
  VecX v_minus = VecX::Zero(robot.model.nv);
  v_minus[2] = -drop_speed;
  plan.knots[2].v =
      model::impulse_dynamics(robot.model, data, VecX(plan.knots[2].q), v_minus, frames);
  return plan;
}

motion::MotionSpec landing_spec(const model::Robot& robot) {
  motion::MotionSpec spec = stand_spec(robot, 5);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  for (auto& leg : intervals) leg.push_back({0.02, spec.duration});
  spec.contacts = motion::ContactSchedule(intervals, spec.duration, 0.01);
  return spec;
}

TEST(CheckImpulses, PlasticLandingHasZeroResidualAndTheLibrarysImpulses) {
  const auto& robot = mini_cheetah();
  model::Data data(robot.model);
  const motion::Trajectory plan = landing_plan(robot, 0.5, data);
  const CheckModel cm = make_check_model(robot, landing_spec(robot));
  CheckData cd(cm);
  compute_kinematics(cm, cd, plan);
  ASSERT_TRUE(cd.knots[2].touchdown);
  EXPECT_FALSE(cd.knots[3].touchdown);
  const TouchdownImpulse impulse = solve_touchdown_impulse(cm, cd, plan, 2);
  EXPECT_LT(impulse.residual.norm(), 1e-9);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT((impulse.impulses.col(leg) - data.contact_forces().segment<3>(3 * leg)).norm(), 1e-8)
        << leg;
    EXPECT_GT(impulse.impulses(2, leg), 0.0) << leg;
  }
  const ImpulseResults results = check_impulses(cm, cd, plan);
  EXPECT_TRUE(results.residual.passed());
  EXPECT_TRUE(results.normal.passed());
  EXPECT_EQ(results.residual.samples, 18);
  // The fall before it is a flight of a motion with contacts, judged by momentum: six rows of
  // the interval 0 -> 1 (1 -> 2 ends in the touchdown, whose v- carries the flight's momentum).
  const CheckReport report = check_plan(robot, landing_spec(robot), plan);
  const CheckResult& momentum = report[CheckKind::Momentum];
  EXPECT_EQ(momentum.samples, 6);
  EXPECT_LT(momentum.worst, 1e-6) << format_table(report);
}

TEST(CheckImpulses, ALandingThatStopsEverythingCannotBeExplainedByFootImpulses) {
  const auto& robot = mini_cheetah();
  model::Data data(robot.model);
  motion::Trajectory plan = landing_plan(robot, 0.5, data);
  plan.knots[2].v.setZero();  // arrests the joints too: not in the range of J^T
  const CheckReport report = check_plan(robot, landing_spec(robot), plan);
  EXPECT_FALSE(report[CheckKind::ImpulseResidual].passed()) << format_table(report);
  EXPECT_EQ(report[CheckKind::ImpulseResidual].knot, 2);
}

TEST(CheckImpulses, FeetLeavingTheGroundAtTouchdownNeedNegativeImpulses) {
  const auto& robot = mini_cheetah();
  model::Data data(robot.model);
  const motion::Trajectory plan = landing_plan(robot, -0.5, data);  // rising into the "landing"
  const CheckReport report = check_plan(robot, landing_spec(robot), plan);
  const CheckResult& r = report[CheckKind::ImpulseNormal];
  EXPECT_FALSE(r.passed());
  EXPECT_LT(r.worst, -0.1);  // N s; about a quarter of 8.9 kg * 0.5 m/s per foot
  EXPECT_TRUE(report[CheckKind::ImpulseResidual].passed());
}

}  // namespace
}  // namespace mato::check::test
