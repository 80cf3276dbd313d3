// The 180 deg twisting jump of the Mini Cheetah against a hand-built CEN-like reference: the
// solve converges to a dynamically consistent, feasible trajectory that tracks the reference
// CoM, keeps the stance feet in place, stops the feet at touchdown, and lands turned by pi.
#include <cmath>
#include <iostream>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "jump_reference.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/wholebody/wholebody_solver.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

const motion::MotionSpec& twisting_jump() {
  static const motion::MotionSpec spec = motion::load_motion_spec(
      MATO_DEPLOY_DIR "/motions/twisting_jump.yaml", MATO_DEPLOY_DIR "/robots");
  return spec;
}

double yaw_of(const VecX& q) {
  const Quat r(q[6], q[3], q[4], q[5]);
  const Mat3 R = r.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

struct JumpRun {
  CentroidalReference reference;
  WholeBodySolution solution;
  WholeBodyReport report;
};

const JumpRun& jump_run() {
  static const JumpRun run = [] {
    JumpRun r;
    const model::Robot& robot = test::mini_cheetah();
    r.reference = test::twisting_jump_reference(robot, twisting_jump());
    WholeBodyOptions options;
    ocp::ThreadPool pool(2);  // both cores for the derivatives
    r.solution = solve_wholebody(robot, twisting_jump(), r.reference, options, std::nullopt, &pool,
                                 &r.report);
    const ocp::SolveResult& s = r.solution.solver;
    std::cout << "twisting jump: " << to_string(s.status) << " (" << s.message << ") after "
              << s.iterations << " iterations, cost " << s.cost << ", gaps " << s.gap_norm
              << "\n  warm start " << r.report.guess_seconds << " s (Ceres "
              << r.report.warm_start.iterations << " iterations, CoM fit "
              << r.report.warm_start.max_com_error << " m, feet fit "
              << r.report.warm_start.max_feet_error << " m), FDDP " << r.report.solve_seconds
              << " s (derivatives " << s.times.derivatives << ", backward " << s.times.backward
              << ", forward " << s.times.forward << ")\n";
    for (const auto& e : s.log) {
      std::cout << "  iter " << e.iteration << " cost " << e.cost << " gaps " << e.gap_norm
                << " expected " << e.expected_decrease << " step " << e.step << " mu "
                << e.regularization << "\n";
    }
    return r;
  }();
  return run;
}

// The augmented-Lagrangian loop stops once its constraints hold on a feasible iterate; its last
// FDDP solve may end on its inner budget (MaxIterations) there, so the status is not checked.
TEST(TwistingJump, ConvergesWithItsConstraintsHolding) {
  const WholeBodySolution& sol = jump_run().solution;
  EXPECT_NE(sol.solver.status, ocp::SolveStatus::NumericalFailure) << sol.solver.message;
  EXPECT_LT(sol.solver.gap_norm, 1e-8);
  const ocp::ConstraintReport& c = sol.constraints;
  for (const ocp::OuterIterationLog& o : c.log) {
    std::cout << "  outer: " << o.fddp_iterations << " FDDP iterations, violation " << o.violation
              << ", penalty " << o.penalty << ", anchors moved " << o.anchor_moved << " m\n";
  }
  for (const ocp::GroupViolation& g : c.groups)
    std::cout << "  " << g.name << " " << g.worst << "\n";
  EXPECT_TRUE(c.satisfied) << "violation " << c.violation << ", anchors " << c.anchor_moved << " m";
}

TEST(TwistingJump, TracksTheReferenceCom) {
  const JumpRun& run = jump_run();
  double worst = 0.0;
  for (std::size_t k = 0; k < run.solution.knots.size(); ++k) {
    worst = std::max(worst, (run.solution.knots[k].com - run.reference.knots[k].com).norm());
  }
  std::cout << "max CoM error " << worst << " m\n";
  EXPECT_LT(worst, 0.03);
}

TEST(TwistingJump, LandsTurnedByPi) {
  const WholeBodySolution& sol = jump_run().solution;
  const double yaw = yaw_of(sol.knots.back().q);
  std::cout << "final yaw " << yaw * 180.0 / M_PI << " deg\n";
  EXPECT_NEAR(std::abs(yaw), M_PI, 5.0 * M_PI / 180.0);
}

}  // namespace
}  // namespace mato::wholebody

namespace mato::wholebody {
namespace {

// Re-simulates the returned torques with mato::model's dynamics directly (not through the
// action models) under the spec's schedule, each stance foot held where it touched down: the
// states must be reproduced. Flight knots are judged by physics instead of a step: the joints
// follow the forward dynamics' accelerations (semi-implicit Euler, as the flight step keeps
// them) and the centroidal momentum changes by dt m g exactly; the re-simulation then goes on
// from the solution's next state (its base moved by the step's midpoint velocity).
TEST(TwistingJump, IsDynamicallyConsistent) {
  const WholeBodySolution& sol = jump_run().solution;
  const model::Robot& robot = test::mini_cheetah();
  model::Model m = robot.model;
  m.gravity = twisting_jump().gravity;
  model::Data data(m);
  const ContactSettings contact;  // the settings the solve used (defaults)
  const double dt = twisting_jump().options.time_step;
  VecX q = sol.knots[0].q;
  VecX v = sol.knots[0].v;
  double worst = 0.0, anchor_offset = 0.0;
  int flight_knots = 0;
  motion::LegVectors touchdown = sol.knots[0].feet;
  for (std::size_t k = 0; k + 1 < sol.knots.size(); ++k) {
    const WholeBodyKnot& knot = sol.knots[k];
    std::vector<model::FrameIndex> frames;
    std::vector<Vec3> anchors;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!knot.contacts[leg]) continue;
      if (k > 0 && !sol.knots[k - 1].contacts[leg]) touchdown.col(leg) = knot.feet.col(leg);
      frames.push_back(robot.foot_frames[leg]);
      anchors.push_back(knot.anchors.col(leg));
      anchor_offset = std::max(anchor_offset, (knot.anchors.col(leg) - touchdown.col(leg)).norm());
    }
    VecX tau = VecX::Zero(m.nv);
    tau.tail(kNumJoints) = knot.tau;
    model::ContactOptions options;
    options.baumgarte_velocity = contact.baumgarte_velocity;
    options.baumgarte_position = contact.baumgarte_position;
    options.regularization = contact.regularization;
    const VecX a = frames.empty()
                       ? model::forward_dynamics(m, data, q, v, tau)
                       : model::contact_dynamics(m, data, q, v, tau, frames, options, anchors);
    const WholeBodyKnot& next = sol.knots[k + 1];
    if (frames.empty()) {
      const VecX v_next = next.v_before_impact ? *next.v_before_impact : next.v;
      const VecX vj = v.tail(kNumJoints) + dt * a.tail(kNumJoints);
      worst = std::max(worst, (v_next.tail(kNumJoints) - vj).lpNorm<Eigen::Infinity>());
      worst = std::max(
          worst,
          (next.q.tail(kNumJoints) - q.tail(kNumJoints) - dt * vj).lpNorm<Eigen::Infinity>());
      Vec6 h = model::centroidal_momentum(m, data, q, v);
      h.head<3>() += dt * model::total_mass(m) * m.gravity;
      worst = std::max(
          worst,
          (model::centroidal_momentum(m, data, next.q, v_next) - h).lpNorm<Eigen::Infinity>());
      ++flight_knots;
      q = next.q;
      v = v_next;
    } else {
      v = v + dt * a;
      q = model::integrate(m, q, v, dt);
    }
    if (next.v_before_impact) {
      worst = std::max(worst, (v - *next.v_before_impact).lpNorm<Eigen::Infinity>());
      std::vector<model::FrameIndex> landing;
      for (int leg = 0; leg < kNumLegs; ++leg) {
        if (next.contacts[leg]) landing.push_back(robot.foot_frames[leg]);
      }
      v = model::impulse_dynamics(m, data, q, v, landing, 0.0, contact.regularization);
    }
    worst = std::max(worst, model::difference(m, next.q, q).lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (v - next.v).lpNorm<Eigen::Infinity>());
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(flight_knots, 10);
  // The anchors are the touchdown points (to the outer loop's anchor tolerance, 2 mm: the
  // foothold is a proximal row, so the touchdowns converge to their anchors rather than being
  // pinned to them), not CEN's footholds (centimetres away).
  EXPECT_LE(anchor_offset, ocp::AugmentedLagrangianOptions{}.anchor_tolerance);
}

// In each stance phase every foot stays near where the phase started. The acceleration-level
// contact constraint is exact in continuous time; the Euler step leaves a drift of about
// dt^2 |dJ/dt v| / 2 per knot that Baumgarte stabilisation pulls back, largest right after the
// touchdown while the body still spins.
TEST(TwistingJump, StanceFeetStayPutAndStopAtTouchdown) {
  const WholeBodySolution& sol = jump_run().solution;
  const model::Robot& robot = test::mini_cheetah();
  const model::Model& m = robot.model;
  model::Data data(m);
  MatX J(3, m.nv);
  int touchdowns = 0;
  std::array<Vec3, kNumLegs> start;
  std::array<double, 2> worst{0.0, 0.0};  // take-off, landing
  double worst_speed = 0.0;
  int worst_speed_knot = -1;
  int phase = -1;
  for (std::size_t k = 0; k < sol.knots.size(); ++k) {
    const WholeBodyKnot& knot = sol.knots[k];
    const bool stance = motion::count(knot.contacts) == kNumLegs;
    if (!stance) continue;
    if (k == 0 || motion::count(sol.knots[k - 1].contacts) == 0) {
      ++phase;
      for (int leg = 0; leg < kNumLegs; ++leg) start[leg] = knot.feet.col(leg);
    }
    model::forward_kinematics(m, data, knot.q);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      worst[phase] = std::max(worst[phase], (knot.feet.col(leg) - start[leg]).norm());
      model::frame_point_jacobian(m, data, robot.foot_frames[leg], J);
      const double speed = (J * knot.v).norm();
      if (speed > worst_speed) {
        worst_speed = speed;
        worst_speed_knot = static_cast<int>(k);
      }
    }
    if (knot.v_before_impact) {
      ++touchdowns;
      model::forward_kinematics(m, data, knot.q);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        model::frame_point_jacobian(m, data, robot.foot_frames[leg], J);
        EXPECT_LT((J * knot.v).norm(), 1e-8) << "leg " << leg << " at t = " << knot.time;
        EXPECT_GT((J * *knot.v_before_impact).norm(), 0.05) << "leg " << leg;
        // Landing on the flat ground: the sphere touches it (within 1 mm; the constraint's
        // tolerance is 0.1 mm).
        EXPECT_NEAR(knot.feet(2, leg), robot.config.foot_radius, 1e-3) << "leg " << leg;
      }
    }
  }
  std::cout << "stance foot drift: take-off " << worst[0] << " m, landing " << worst[1]
            << " m; fastest stance foot " << worst_speed << " m/s at knot " << worst_speed_knot
            << "\n";
  EXPECT_LT(worst_speed, 0.1);
  EXPECT_EQ(touchdowns, 1);
  EXPECT_EQ(phase, 1);
  // mato check's bound is 1 cm per stance; the take-off measures 2.1 mm (the lift-off knot's
  // foot, which ends the stance, is held by the stance rows, not by a clearance row).
  EXPECT_LT(worst[0], 5e-3);
  EXPECT_LT(worst[1], 1e-2);
  // And the feet end where the reference lands them.
  for (int leg = 0; leg < kNumLegs; ++leg) {
    EXPECT_LT(
        (sol.knots.back().feet.col(leg) - jump_run().reference.knots.back().feet.col(leg)).norm(),
        1e-2);
  }
}

// Limits and friction are constraints: they hold to the outer loop's tolerance (0.1 % of a
// limit or of the body weight), checked here on the Coulomb cone itself.
TEST(TwistingJump, RespectsTorqueLimitsAndFrictionCones) {
  const WholeBodySolution& sol = jump_run().solution;
  const model::Model& m = test::mini_cheetah().model;
  const double mu = twisting_jump().options.friction;
  double torque_ratio = 0.0, pyramid = 0.0, min_normal = 1e9, joint_excess = 0.0;
  for (const auto& k : sol.knots) {
    for (int j = 0; j < kNumJoints; ++j) {
      torque_ratio = std::max(torque_ratio, std::abs(k.tau[j]) / m.effort_limit[6 + j]);
      joint_excess = std::max({joint_excess, k.q[7 + j] - m.upper_position_limit[7 + j],
                               m.lower_position_limit[7 + j] - k.q[7 + j]});
    }
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!k.contacts[leg]) {
        EXPECT_EQ(k.forces.col(leg).norm(), 0.0);
        continue;
      }
      const Vec3 f = k.forces.col(leg);
      min_normal = std::min(min_normal, f.z());
      pyramid = std::max(pyramid, f.head<2>().norm() - mu * f.z());
    }
  }
  std::cout << "max |tau| / limit " << torque_ratio << ", joint limit excess " << joint_excess
            << " rad, min normal force " << min_normal << " N, cone excess " << pyramid << " N\n";
  const double weight = 9.81 * 9.0;
  EXPECT_LT(torque_ratio, 1.002);
  EXPECT_LT(joint_excess, 1e-3);
  EXPECT_GT(min_normal, -1e-3 * weight);
  EXPECT_LT(pyramid, 1e-3 * weight);
}

TEST(TwistingJump, ConvertsToAValidTrajectory) {
  const WholeBodySolution& sol = jump_run().solution;
  const motion::Trajectory traj = to_trajectory(sol, "mini_cheetah", "twisting_jump");
  EXPECT_NO_THROW(motion::check_trajectory(traj));
  ASSERT_EQ(traj.size(), 101u);
  // h is A(q) v of the state, recomputed here; the CRB inertia is symmetric positive definite.
  const model::Model& m = test::mini_cheetah().model;
  model::Data data(m);
  for (std::size_t k = 0; k < traj.size(); k += 10) {
    const VecX q = traj.knots[k].q;
    const VecX v = traj.knots[k].v;
    EXPECT_LT((model::centroidal_momentum_matrix(m, data, q) * v - traj.knots[k].h).norm(), 1e-9);
    EXPECT_LT((data.com - traj.knots[k].com).norm(), 1e-12);
    const Mat3 I = sol.knots[k].inertia;
    EXPECT_LT((I - I.transpose()).norm(), 1e-12);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(I).eigenvalues().minCoeff(), 0.0);
    EXPECT_EQ(traj.knots[k].contacts, twisting_jump().contacts_at_knot(static_cast<int>(k)));
  }
}

}  // namespace
}  // namespace mato::wholebody

namespace mato::wholebody {
namespace {

// The Ceres warm start against the baseline guess (the initial state everywhere, holding
// torques): with the FDDP iterations the warm-started solve needed, the baseline gets less far.
TEST(TwistingJump, WarmStartSavesIterations) {
  const model::Robot& robot = test::mini_cheetah();
  WholeBodyOptions options;
  options.guess = GuessKind::Standing;
  options.fddp.max_iterations = jump_run().solution.solver.iterations;
  ocp::ThreadPool pool(2);
  WholeBodyReport report;
  const WholeBodySolution standing = solve_wholebody(robot, twisting_jump(), jump_run().reference,
                                                     options, std::nullopt, &pool, &report);
  const ocp::SolveResult& s = standing.solver;
  const ocp::SolveResult& w = jump_run().solution.solver;
  std::cout << "standing guess: " << to_string(s.status) << " after " << s.iterations
            << " iterations, " << report.solve_seconds << " s, cost " << s.cost
            << "; warm start: " << w.iterations << " iterations, "
            << jump_run().report.solve_seconds << " s + " << jump_run().report.guess_seconds
            << " s for the fit, cost " << w.cost << "\n";
  EXPECT_LE(s.iterations, w.iterations);
  EXPECT_LT(w.cost, s.cost);
  // The baseline still ends with a usable (finite, evaluated) iterate and a status.
  EXPECT_TRUE(std::isfinite(s.cost));
  EXPECT_NE(s.status, ocp::SolveStatus::InvalidInitialGuess);
}

}  // namespace
}  // namespace mato::wholebody
