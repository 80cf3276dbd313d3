// Malformed input gives one clear mato::Error; a spec that cannot be solved gives a failed plan
// with a reason, never an exception.
#include <gtest/gtest.h>

#include "mato/centroidal/problem.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

TEST(BadInput, SpecForAnotherRobot) {
  const motion::MotionSpec a1 = test::spec("zero_g_reorientation_a1");
  const std::string message = test::message_of([&] { plan(test::robot("mini_cheetah"), a1); });
  EXPECT_NE(message.find("'zero_g_reorientation_a1' is for robot 'a1'"), std::string::npos)
      << message;
  EXPECT_NE(message.find("'mini_cheetah'"), std::string::npos) << message;
  wholebody::CentroidalReference empty;
  const std::string wbd =
      test::message_of([&] { wbd_step(test::robot("mini_cheetah"), a1, empty, {}); });
  EXPECT_NE(wbd.find("is for robot 'a1'"), std::string::npos) << wbd;
}

TEST(BadInput, BadPolicy) {
  ConsensusOptions o;
  o.policy.max_iterations = 0;
  const std::string message =
      test::message_of([&] { plan(test::robot("mini_cheetah"), test::spec("twisting_jump"), o); });
  EXPECT_NE(message.find("max_iterations is 0"), std::string::npos) << message;
}

TEST(BadInput, ReferencesOfTheWrongSize) {
  const motion::MotionSpec s = test::spec("twisting_jump");
  const model::Robot& robot = test::robot("mini_cheetah");
  const centroidal::CentroidalProblem problem = centroidal::make_problem(s, robot);
  // A WBD reference two knots short of the spec's grid.
  wholebody::CentroidalReference short_reference;
  short_reference.knots.resize(static_cast<std::size_t>(s.knot_count() - 2));
  const std::string wbd = test::message_of([&] { wbd_step(robot, s, short_reference, {}); });
  EXPECT_NE(wbd.find("knots"), std::string::npos) << wbd;
  // CEN feedback with a non-finite CoM at knot 7.
  centroidal::WholeBodyReference feedback;
  feedback.knots.resize(static_cast<std::size_t>(problem.knots));
  for (auto& k : feedback.knots) k.inertia = problem.initial_inertia;
  feedback.knots[7].com.x() = std::nan("");
  const std::string cen = test::message_of([&] { cen_step(problem, {}, &feedback); });
  EXPECT_NE(cen.find("knot 7"), std::string::npos) << cen;
}

TEST(BadInput, AnUnsolvableSpecFailsWithAReason) {
  // The twisting jump asked to land 3 m away: no stance push within the force limits reaches it.
  motion::MotionSpec s = test::spec("twisting_jump");
  s.final.position = Vec3(3.0, 0.0, 0.29);
  ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));
  o.centroidal.solver.max_iterations = 150;
  PlanResult p;
  EXPECT_NO_THROW(p = plan(test::robot("mini_cheetah"), s, o));
  EXPECT_EQ(p.status, PlanStatus::Failed);
  EXPECT_NE(p.reason.find("iteration 1: the centroidal solve ended"), std::string::npos)
      << p.reason;
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_FALSE(p.iterations[0].wbd_ran);
  EXPECT_TRUE(p.trajectory.empty());
}

}  // namespace
}  // namespace mato::consensus
