// The iteration policy, the PlanResult bookkeeping, and the references exchanged between the
// levels, on hand-made data (no solver).
#include <gtest/gtest.h>

#include "mato/centroidal/problem.hpp"
#include "mato/consensus/consensus.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

TEST(Policy, FixedIterationsStopAfterTheCount) {
  const ConsensusPolicy p = ConsensusPolicy::fixed(3);
  const motion::ConsensusResiduals r{1.0, 1.0, 1.0};
  EXPECT_TRUE(another_iteration(p, 1, r));
  EXPECT_TRUE(another_iteration(p, 2, r));
  EXPECT_FALSE(another_iteration(p, 3, r));
  EXPECT_FALSE(another_iteration(ConsensusPolicy::hierarchical(), 1, r));
  EXPECT_EQ(ConsensusPolicy{}.max_iterations, 3);  // the paper's count
}

TEST(Policy, TolerancesStopEarlyOnlyWhenEveryResidualIsUnder) {
  const ConsensusPolicy p = ConsensusPolicy::until({0.5, 2.0, 5.0}, 10);
  EXPECT_TRUE(another_iteration(p, 1, {0.6, 1.0, 1.0}));
  EXPECT_TRUE(another_iteration(p, 1, {0.1, 2.5, 1.0}));
  EXPECT_TRUE(another_iteration(p, 1, {0.1, 1.0, 5.1}));
  EXPECT_FALSE(another_iteration(p, 1, {0.5, 2.0, 5.0}));   // at the bound counts as within
  EXPECT_FALSE(another_iteration(p, 10, {9.0, 9.0, 9.0}));  // budget used up
}

TEST(Policy, SpecGivesTheIterationCount) {
  motion::MotionSpec s = test::spec("twisting_jump");
  s.options.consensus_iterations = 5;
  EXPECT_EQ(ConsensusPolicy::from_spec(s).max_iterations, 5);
}

TEST(Policy, BadPoliciesAreRefused) {
  EXPECT_NE(
      test::message_of([] { check_policy(ConsensusPolicy::fixed(0)); }).find("max_iterations is 0"),
      std::string::npos);
  EXPECT_NE(test::message_of([] {
              check_policy(ConsensusPolicy::until({0.1, -1.0, 0.1}, 3));
            }).find("EE"),
            std::string::npos);
  EXPECT_NE(test::message_of([] {
              check_policy(ConsensusPolicy::until({0.1, 0.1, std::nan("")}, 3));
            }).find("AM"),
            std::string::npos);
  EXPECT_EQ(test::message_of([] { check_policy(ConsensusPolicy::until({0, 0, 0}, 1)); }), "");
}

// The consensus runs WBD with mato::wholebody's weights except the tracking of CEN: base
// orientation x100, CoM and swing feet x10, angular momentum x10; the rest (stance feet, linear
// Settled: each residual moved by at most the fraction of the larger of its two values; the
// zero-g's round-off AM (1e-13, changing by half) does not keep the alternation going.
TEST(Policy, ConvergedStopsOnceEveryResidualHasSettled) {
  const ConsensusPolicy p = ConsensusPolicy::converged(0.05, 8);
  EXPECT_TRUE(p.adaptive());
  const motion::ConsensusResiduals a{0.80, 0.40, 4.18}, b{0.78, 0.39, 4.03}, c{0.70, 0.39, 4.03};
  EXPECT_TRUE(another_iteration(p, 1, a));       // one iteration: nothing to compare
  EXPECT_FALSE(another_iteration(p, 2, b, &a));  // 2.5 %, 2.5 %, 3.6 %
  EXPECT_TRUE(another_iteration(p, 2, c, &b));   // CoM moved 10 %
  EXPECT_FALSE(another_iteration(p, 8, c, &b));  // budget used up
  EXPECT_TRUE(settled({0.01, 7.2, 1.5e-13}, {0.0104, 7.24, 7.0e-14}, 0.05));
  EXPECT_FALSE(settled({0.01, 12.0, 0.0}, {0.0104, 8.43, 0.0}, 0.05));
  EXPECT_NE(test::message_of([] {
              check_policy(ConsensusPolicy::converged(0.0, 3));
            }).find("relative_change"),
            std::string::npos);
  EXPECT_NE(test::message_of([] {
              check_policy(ConsensusPolicy::converged(1.5, 3));
            }).find("relative_change"),
            std::string::npos);
}

// momentum, regularisation, barriers, the solver) as mato::wholebody has them.
TEST(Options, WholeBodyDefaultsDifferOnlyInTheTrackingOfCen) {
  const wholebody::CostWeights ours = ConsensusOptions{}.wholebody.problem.weights, theirs;
  EXPECT_EQ(ours.base_orientation, 100.0 * theirs.base_orientation);
  EXPECT_EQ(ours.com, 10.0 * theirs.com);
  EXPECT_EQ(ours.feet_swing, 10.0 * theirs.feet_swing);
  EXPECT_EQ(ours.momentum.tail<3>(), 10.0 * theirs.momentum.tail<3>());
  EXPECT_EQ(ours.momentum.head<3>(), theirs.momentum.head<3>());
  EXPECT_EQ(ours.feet_stance, theirs.feet_stance);
  EXPECT_EQ(ours.feet_touchdown, theirs.feet_touchdown);
  EXPECT_EQ(ours.torque, theirs.torque);
  EXPECT_EQ(ours.joint_posture, theirs.joint_posture);
  EXPECT_EQ(ours.base_linear_velocity, theirs.base_linear_velocity);
  EXPECT_EQ(ours.base_angular_velocity, theirs.base_angular_velocity);
  EXPECT_EQ(ours.joint_velocity, theirs.joint_velocity);
  EXPECT_EQ(ours.joint_limits, theirs.joint_limits);
  EXPECT_EQ(ours.torque_limits, theirs.torque_limits);
  EXPECT_EQ(ours.friction, theirs.friction);
  EXPECT_EQ(ours.terminal_scale, theirs.terminal_scale);
  EXPECT_EQ(ours.terminal_velocity, theirs.terminal_velocity);
  EXPECT_EQ(ConsensusOptions{}.wholebody.fddp.max_iterations,
            wholebody::WholeBodyOptions{}.fddp.max_iterations);
}

TEST(PlanResult, SumsTimesAndReportsTheLastCompleteIteration) {
  PlanResult p;
  EXPECT_EQ(p.cen_seconds(), 0.0);
  EXPECT_EQ(p.final_residuals().ee, 0.0);
  IterationRecord a, b;
  a.cen_s = 1.5, a.wbd_s = 0.25, a.wbd_ran = true, a.residuals = {1, 2, 3};
  b.cen_s = 2.0, b.wbd_ran = false, b.residuals = {9, 9, 9};  // stopped after its CEN
  p.iterations = {a, b};
  EXPECT_DOUBLE_EQ(p.cen_seconds(), 3.5);
  EXPECT_DOUBLE_EQ(p.wbd_seconds(), 0.25);
  EXPECT_DOUBLE_EQ(p.final_residuals().am, 3.0);
}

// A CEN trajectory made by hand on the twisting jump's grid: the reference handed to WBD keeps
// the CoM, momentum, feet (moved out by the foot radius) and contacts, has no swing forces, and
// carries the CEN inertia only when CEN optimised the ellipsoid.
TEST(Exchange, WholeBodyReferenceFromACentroidalTrajectory) {
  const motion::MotionSpec s = test::spec("twisting_jump");
  const model::Robot& robot = test::robot("mini_cheetah");
  const centroidal::CentroidalProblem problem = centroidal::make_problem(s, robot);
  centroidal::CentroidalTrajectory cen;
  cen.robot = s.robot;
  cen.motion = s.name;
  cen.mass = problem.robot.mass;
  for (int k = 0; k < problem.knots; ++k) {
    centroidal::CentroidalKnot knot;
    knot.time = problem.time(k);
    knot.com = problem.initial_com + Vec3(0, 0, 0.01 * k / problem.knots);
    knot.com_velocity = Vec3(0, 0, 0.01);
    knot.angular_momentum = Vec3(0, 0, 0.5);
    knot.contacts = problem.contacts[static_cast<std::size_t>(k)];
    for (int leg = 0; leg < kNumLegs; ++leg) {
      knot.feet.col(leg) = Vec3(leg < 2 ? 0.19 : -0.19, leg % 2 ? 0.115 : -0.115, 0.0);
      knot.forces.col(leg) =
          knot.contacts[static_cast<std::size_t>(leg)] ? Vec3(0, 0, 20) : Vec3(0, 0, 1e-12);
    }
    knot.inertia = problem.initial_inertia * (1.0 + 0.1 * k / problem.knots);
    cen.knots.push_back(knot);
  }
  for (const bool ellipsoid : {false, true}) {
    cen.ellipsoid = ellipsoid;
    const wholebody::CentroidalReference ref = wholebody_reference(cen, problem);
    ASSERT_EQ(ref.knots.size(), cen.knots.size());
    EXPECT_NO_THROW(wholebody::check_reference(ref, s));
    for (std::size_t k = 0; k < ref.knots.size(); ++k) {
      const wholebody::CentroidalKnot& r = ref.knots[k];
      EXPECT_LT((r.com - cen.knots[k].com).norm(), 1e-12);
      EXPECT_NEAR(r.momentum[2], problem.robot.mass * 0.01, 1e-12);
      EXPECT_NEAR(r.momentum[5], 0.5, 1e-12);
      for (int leg = 0; leg < kNumLegs; ++leg) {
        // Flat ground: the foot-sphere centre is the foothold raised by the foot radius.
        EXPECT_NEAR(r.feet(2, leg), problem.robot.foot_radius, 1e-12);
        if (!r.contacts[static_cast<std::size_t>(leg)]) {
          EXPECT_TRUE(r.forces.col(leg).isZero(0.0));
        }
      }
      EXPECT_EQ(r.inertia.has_value(), ellipsoid);
      if (ellipsoid) {
        EXPECT_LT((*r.inertia - cen.knots[k].inertia).norm(), 1e-12);
      }
    }
  }
}

TEST(Options, AContinuedWholeBodySolveGetsTheIntermediateBudget) {
  ConsensusOptions o;
  const int full = o.wholebody.fddp.max_iterations;
  ASSERT_GT(full, o.intermediate_fddp_iterations);
  EXPECT_EQ(wholebody_options_for(o, true).fddp.max_iterations, o.intermediate_fddp_iterations);
  EXPECT_EQ(wholebody_options_for(o, false).fddp.max_iterations, full);
  // Everything else is the planner's: the tracking weights, the stop rules.
  EXPECT_EQ(wholebody_options_for(o, true).problem.weights.com, o.wholebody.problem.weights.com);
  EXPECT_EQ(wholebody_options_for(o, true).fddp.acceptable_iterations,
            o.wholebody.fddp.acceptable_iterations);
  o.intermediate_fddp_iterations = 0;  // the full budget
  EXPECT_EQ(wholebody_options_for(o, true).fddp.max_iterations, full);
  o.intermediate_fddp_iterations = full + 50;  // never more than the full budget
  EXPECT_EQ(wholebody_options_for(o, true).fddp.max_iterations, full);
  o.intermediate_fddp_iterations = -1;
  const std::string message = test::message_of([&] { wholebody_options_for(o, true); });
  EXPECT_NE(message.find("intermediate_fddp_iterations is -1"), std::string::npos) << message;
}

}  // namespace
}  // namespace mato::consensus
