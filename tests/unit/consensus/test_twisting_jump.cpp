// The alternating scheme on the 180 deg twisting jump (real Ipopt, real FDDP): the residuals
// fall across iterations, the plan does the jump, the step functions composed by hand give the
// plan's result, and the plan reports progress and stops when cancelled.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <thread>

#include <gtest/gtest.h>

#include "mato/centroidal/problem.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

constexpr double kPi = std::numbers::pi;

struct JumpRun {
  PlanResult plan;
  std::vector<Progress> progress;
};

const JumpRun& alternating() {
  static const JumpRun run = [] {
    JumpRun r;
    ocp::ThreadPool pool(2);
    r.plan = plan(
        test::robot("mini_cheetah"), test::spec("twisting_jump"),
        test::options(ConsensusPolicy::fixed(3)),
        [&](const Progress& p) { r.progress.push_back(p); }, nullptr, &pool);
    for (const IterationRecord& i : r.plan.iterations)
      std::printf(
          "iteration %d: CEN %.2f s (%s), WBD %.2f s (%s, %d it), residuals CoM %.3f m, EE %.3f m, AM %.3f\n",
          i.iteration, i.cen_s, centroidal::to_string(i.cen_status), i.wbd_s,
          ocp::to_string(i.wbd_status), i.wbd_solver_iterations, i.residuals.com, i.residuals.ee,
          i.residuals.am);
    return r;
  }();
  return run;
}

TEST(TwistingJump, ThreeIterationsAreDone) {
  const PlanResult& p = alternating().plan;
  ASSERT_EQ(p.status, PlanStatus::Done) << p.reason;
  EXPECT_TRUE(p.reason.empty());
  ASSERT_EQ(p.iterations.size(), 3u);
  EXPECT_FALSE(p.ellipsoid);  // the spec does not ask for inertia shaping: I_crb from WBD
  for (const IterationRecord& i : p.iterations) {
    EXPECT_EQ(i.cen_status, centroidal::SolveStatus::Success) << i.cen_message;
    // An iteration the next one continues from stops at intermediate_fddp_iterations by design
    // (MaxIterations, feasible); every solve ends on a usable status.
    EXPECT_TRUE(i.wbd_status == ocp::SolveStatus::Converged ||
                i.wbd_status == ocp::SolveStatus::Acceptable ||
                i.wbd_status == ocp::SolveStatus::MaxIterations)
        << i.wbd_message;
    EXPECT_TRUE(i.wbd_ran);
  }
  // The plan is the last solve: its constraints (contacts, friction, limits) hold.
  EXPECT_NE(p.iterations.back().wbd_message.find("constraints hold"), std::string::npos)
      << p.iterations.back().wbd_message;
}

TEST(TwistingJump, ResidualsDecreaseAcrossIterations) {
  const PlanResult& p = alternating().plan;
  ASSERT_EQ(p.iterations.size(), 3u);
  const motion::ConsensusResiduals first = p.iterations.front().residuals,
                                   last = p.iterations.back().residuals;
  EXPECT_LT(last.ee, 0.9 * first.ee);
  EXPECT_LT(last.am, 0.75 * first.am);
  EXPECT_LE(last.com, 1.02 * first.com);  // the CoM is tracked tightly from the start
  // Table I's hierarchical column of the paper (4.15 m, 22.1 m, 47.1) is beaten by far.
  EXPECT_LT(last.com, 4.15);
  EXPECT_LT(last.ee, 22.1);
  EXPECT_LT(last.am, 47.1);
}

// Table I's definition, computed here from the two final trajectories: the sum over knots of the
// Euclidean norm of the CEN - WBD error (EE: also summed over the legs).
TEST(TwistingJump, ResidualsAreSumsOverKnotsOfEuclideanNorms) {
  const PlanResult& p = alternating().plan;
  ASSERT_EQ(p.trajectory.size(), p.centroidal_trajectory.size());
  double com = 0, ee = 0, am = 0;
  for (std::size_t k = 0; k < p.trajectory.size(); ++k) {
    const motion::TrajectoryKnot &w = p.trajectory.knots[k], &c = p.centroidal_trajectory.knots[k];
    EXPECT_DOUBLE_EQ(w.time, c.time);
    com += (w.com - c.com).norm();
    am += (w.h.tail<3>() - c.h.tail<3>()).norm();
    for (int leg = 0; leg < kNumLegs; ++leg) ee += (w.feet.col(leg) - c.feet.col(leg)).norm();
  }
  const motion::ConsensusResiduals r = p.final_residuals();
  EXPECT_NEAR(r.com, com, 1e-9 * com);
  EXPECT_NEAR(r.ee, ee, 1e-9 * ee);
  EXPECT_NEAR(r.am, am, 1e-9 * am);
}

TEST(TwistingJump, ThePlanTurnsByPiAndEndsAtRest) {
  const PlanResult& p = alternating().plan;
  ASSERT_FALSE(p.trajectory.empty());
  const motion::TrajectoryKnot& end = p.trajectory.knots.back();
  EXPECT_NEAR(std::abs(test::yaw(end)), kPi, 5.0 * kPi / 180);
  EXPECT_LT(end.v.head<6>().norm(), 0.2);
  EXPECT_NEAR(end.q[2], 0.29, 0.03);
  EXPECT_EQ(p.semi_axes.size(), p.trajectory.size());
}

TEST(TwistingJump, ProgressIsReportedAtEveryStartAndAfterEverySolve) {
  const JumpRun& run = alternating();
  ASSERT_EQ(run.progress.size(), 9u);
  const Progress::Stage order[] = {Progress::Stage::Starting, Progress::Stage::Centroidal,
                                   Progress::Stage::WholeBody};
  for (std::size_t i = 0; i < run.progress.size(); ++i) {
    const Progress& p = run.progress[i];
    EXPECT_EQ(p.record.iteration, static_cast<int>(i / 3) + 1);
    EXPECT_EQ(p.stage, order[i % 3]);
    EXPECT_EQ(p.record.wbd_ran, i % 3 == 2);
    EXPECT_EQ(p.record.cen_solver_iterations > 0, i % 3 != 0);  // a start has no solve yet
    EXPECT_EQ(p.max_iterations, 3);
    if (i > 0) {
      EXPECT_GE(p.elapsed_s, run.progress[i - 1].elapsed_s);
    }
  }
}

// What two processes would do: CEN and WBD steps exchanging references, by hand.
TEST(TwistingJump, StepsComposedByHandGiveThePlan) {
  const motion::MotionSpec s = test::spec("twisting_jump");
  const model::Robot& robot = test::robot("mini_cheetah");
  const ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));
  const centroidal::CentroidalProblem problem = centroidal::make_problem(s, robot);
  ocp::ThreadPool pool(2);
  std::optional<CenStep> cen;
  std::optional<WbdStep> wbd;
  const PlanResult& p = alternating().plan;
  ASSERT_EQ(p.iterations.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const bool continued = i + 1 < o.policy.max_iterations;  // a later iteration continues from it
    CenStep c = cen_step(problem,
                         centroidal_options_for(o.centroidal, o.intermediate_centroidal, continued),
                         wbd ? &wbd->feedback : nullptr, cen ? &cen->result : nullptr);
    ASSERT_TRUE(c.usable()) << c.result.stats.reason;
    WbdStep w = wbd_iteration(robot, s, c.reference, o, {i + 1, continued},
                              wbd ? &wbd->solution : nullptr, &pool);
    ASSERT_TRUE(w.usable()) << w.solution.solver.message;
    ASSERT_EQ(w.feedback.knots.size(), static_cast<std::size_t>(problem.knots));
    const motion::ConsensusResiduals r = residuals(c, w),
                                     expected = p.iterations[static_cast<std::size_t>(i)].residuals;
    EXPECT_NEAR(r.com, expected.com, 1e-6 * expected.com) << "iteration " << i + 1;
    EXPECT_NEAR(r.ee, expected.ee, 1e-6 * expected.ee) << "iteration " << i + 1;
    EXPECT_NEAR(r.am, expected.am, 1e-6 * expected.am) << "iteration " << i + 1;
    cen = std::move(c);
    wbd = std::move(w);
  }
  double worst = 0.0;
  for (std::size_t k = 0; k < p.trajectory.size(); ++k)
    worst = std::max(worst,
                     (wbd->trajectory.knots[k].q - p.trajectory.knots[k].q).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-6);
}

// Tolerances just above what one iteration at the final CEN tolerances reaches (the hierarchical
// plan's residuals, about 0.39 m, 0.89 m, 5.8): with tolerances every iteration may be the last,
// so its first iteration is that plan's, and it stops there, done.
TEST(TwistingJump, ToleranceMetStopsEarly) {
  const PlanResult reference = plan(test::robot("mini_cheetah"), test::spec("twisting_jump"),
                                    test::options(ConsensusPolicy::hierarchical()));
  ASSERT_EQ(reference.iterations.size(), 1u) << reference.reason;
  const motion::ConsensusResiduals first = reference.iterations.front().residuals;
  const Tolerances loose{1.01 * first.com, 1.01 * first.ee, 1.01 * first.am};
  const PlanResult p = plan(test::robot("mini_cheetah"), test::spec("twisting_jump"),
                            test::options(ConsensusPolicy::until(loose, 3)));
  ASSERT_EQ(p.status, PlanStatus::Done) << p.reason;
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_TRUE(within(p.final_residuals(), loose));
}

TEST(TwistingJump, CancelStopsBetweenSolves) {
  std::atomic<bool> cancel{false};
  std::vector<Progress::Stage> stages;
  const PlanResult p = plan(
      test::robot("mini_cheetah"), test::spec("twisting_jump"),
      test::options(ConsensusPolicy::fixed(3)),
      [&](const Progress& progress) {
        stages.push_back(progress.stage);
        cancel = true;  // as a DDS cancel arriving as iteration 1 starts
      },
      &cancel);
  EXPECT_EQ(p.status, PlanStatus::Cancelled);
  // The CEN solve reads the flag after its first Ipopt iteration.
  EXPECT_NE(p.reason.find("during the centroidal solve of iteration 1"), std::string::npos)
      << p.reason;
  EXPECT_EQ(stages, (std::vector{Progress::Stage::Starting, Progress::Stage::Centroidal}));
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_FALSE(p.iterations[0].wbd_ran);
  EXPECT_TRUE(p.trajectory.empty());
  EXPECT_FALSE(p.centroidal_trajectory.empty());  // what it had is kept
  // A flag already set: nothing runs.
  const PlanResult none =
      plan(test::robot("mini_cheetah"), test::spec("twisting_jump"), {}, {}, &cancel);
  EXPECT_EQ(none.status, PlanStatus::Cancelled);
  EXPECT_TRUE(none.iterations.empty());
}

// A plan of the twisting jump whose cancel flag is set `delay` after the progress callback
// first reports `stage`, and how long the plan took to return after that.
struct CancelledPlan {
  PlanResult plan;
  double seconds_to_return = 0.0;
};

CancelledPlan cancel_after(Progress::Stage stage, std::chrono::milliseconds delay) {
  std::atomic<bool> cancel{false};
  std::thread canceller;
  std::chrono::steady_clock::time_point set_at;
  CancelledPlan out;
  out.plan = plan(
      test::robot("mini_cheetah"), test::spec("twisting_jump"),
      test::options(ConsensusPolicy::fixed(3)),
      [&](const Progress& progress) {
        if (progress.stage != stage || canceller.joinable()) return;
        canceller = std::thread([&] {
          std::this_thread::sleep_for(delay);
          set_at = std::chrono::steady_clock::now();
          cancel = true;
        });
      },
      &cancel);
  const auto returned = std::chrono::steady_clock::now();
  canceller.join();
  out.seconds_to_return = std::chrono::duration<double>(returned - set_at).count();
  return out;
}

// A cancel arriving while the whole-body solve runs stops it within one FDDP iteration (a
// twisting-jump WBD solve takes 0.3-2 s here; one iteration a few ms).
TEST(TwistingJump, CancelStopsTheWholeBodySolveWithinAnIteration) {
  const CancelledPlan c = cancel_after(Progress::Stage::Centroidal, std::chrono::milliseconds(50));
  EXPECT_EQ(c.plan.status, PlanStatus::Cancelled);
  EXPECT_NE(c.plan.reason.find("during the whole-body solve of iteration 1"), std::string::npos)
      << c.plan.reason;
  ASSERT_EQ(c.plan.iterations.size(), 1u);
  EXPECT_EQ(c.plan.iterations[0].wbd_status, ocp::SolveStatus::Cancelled);
  // Cancelled inside the first augmented-Lagrangian outer iteration: no row was evaluated, and
  // the message does not claim they hold.
  EXPECT_NE(c.plan.iterations[0].wbd_message.find("constraints not evaluated"), std::string::npos)
      << c.plan.iterations[0].wbd_message;
  EXPECT_LT(c.seconds_to_return, 0.5);
}

// The same for the centroidal solve: Ipopt asks the flag after every iteration (a CEN solve
// takes 0.3-0.6 s here).
TEST(TwistingJump, CancelStopsTheCentroidalSolveWithinAnIteration) {
  const CancelledPlan c = cancel_after(Progress::Stage::Starting, std::chrono::milliseconds(20));
  EXPECT_EQ(c.plan.status, PlanStatus::Cancelled);
  EXPECT_NE(c.plan.reason.find("during the centroidal solve of iteration 1"), std::string::npos)
      << c.plan.reason;
  ASSERT_EQ(c.plan.iterations.size(), 1u);
  EXPECT_EQ(c.plan.iterations[0].cen_status, centroidal::SolveStatus::Cancelled);
  EXPECT_LT(c.seconds_to_return, 0.5);
}

}  // namespace
}  // namespace mato::consensus
