// Fig. 4's WBD-only plan on the twisting jump: no CEN solve, one whole-body solve from its
// Ceres warm start tracking the spec's seed; its dynamics are judged by mato::check.
#include <cstdio>

#include <gtest/gtest.h>

#include "mato/centroidal/initial_guess.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/to_trajectory.hpp"
#include "mato/check/check.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

TEST(WbdOnly, TwistingJumpIsOneWholeBodySolveOfTheSpecsSeed) {
  const motion::MotionSpec s = test::spec("twisting_jump");
  const model::Robot& robot = test::robot("mini_cheetah");
  ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));  // ignored: no alternation
  o.planner = PlannerKind::WbdOnly;
  const PlanResult p = plan(robot, s, o);
  ASSERT_EQ(p.status, PlanStatus::Done) << p.reason;
  EXPECT_EQ(p.planner, PlannerKind::WbdOnly);
  EXPECT_EQ(std::string(to_string(p.planner)), "wbd_only");
  ASSERT_EQ(p.iterations.size(), 1u);
  const IterationRecord& r = p.iterations[0];
  EXPECT_EQ(r.cen_solver_iterations, 0);  // no Ipopt
  EXPECT_LT(r.cen_s, 0.5);
  EXPECT_TRUE(r.wbd_ran);
  EXPECT_GT(r.wbd_solver_iterations, 0);    // FDDP ran (unlike SRBM+IK's IK fit)
  EXPECT_TRUE(p.semi_axes.empty());         // no CEN solution, so no ellipsoid (a report record
  EXPECT_TRUE(p.centroidal.knots.empty());  // holds as many orientations as semi-axes)

  // What it tracked is the spec's seed, rebuilt here from mato::centroidal.
  const centroidal::CentroidalProblem problem = centroidal::make_problem(s, robot);
  const motion::Trajectory seed = centroidal::to_motion_trajectory(
      centroidal::guess_from_spec(
          problem, false,
          centroidal::with_motion_limits(o.centroidal, s.options).constraints.box_half_extent),
      problem);
  ASSERT_EQ(seed.size(), p.centroidal_trajectory.size());
  ASSERT_EQ(seed.size(), p.trajectory.size());
  double com = 0.0, am = 0.0;
  for (std::size_t k = 0; k < seed.size(); ++k) {
    EXPECT_LT((seed.knots[k].com - p.centroidal_trajectory.knots[k].com).norm(), 1e-12);
    com += (seed.knots[k].com - p.trajectory.knots[k].com).norm();
    am += (seed.knots[k].h.tail<3>() - p.trajectory.knots[k].h.tail<3>()).norm();
  }
  EXPECT_NEAR(p.final_residuals().com, com, 1e-9 * com);
  EXPECT_NEAR(p.final_residuals().am, am, 1e-9 * am);
  std::printf("WBD only: %d FDDP iterations, %.2f s, residuals against the seed %.3f %.3f %.3f\n",
              r.wbd_solver_iterations, r.wbd_s, p.final_residuals().com, p.final_residuals().ee,
              p.final_residuals().am);

  // A whole-body solution: its dynamics hold (mato check's integration and dynamics rows), and
  // it turns as the spec asks.
  const check::CheckReport report = check::check_plan(robot, s, p.trajectory);
  for (const check::CheckKind kind :
       {check::CheckKind::Schedule, check::CheckKind::Integration, check::CheckKind::DynamicsBase,
        check::CheckKind::DynamicsJoints}) {
    const check::CheckResult& c = report[kind];
    EXPECT_TRUE(c.applies()) << check::check_name(kind);
    EXPECT_TRUE(c.passed()) << check::check_name(kind) << ": " << c.worst << " " << c.unit
                            << " against " << c.bound << " at knot " << c.knot;
  }
  EXPECT_NEAR(std::abs(test::yaw(p.trajectory.knots.back())), M_PI, 0.2);
}

}  // namespace
}  // namespace mato::consensus
