// The alternation with its whole-body half as a parameter (mato-cen plugs in a DDS worker):
// every way a level can end an iteration (no answer, a cancel, an exception, an unusable
// answer, an answer on another time grid) stops the plan with the level's reason and keeps what
// the plan had. Real CEN solves. (That plan() is the loop of the step functions composed by
// hand is test_consensus_twisting_jump's.)
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <vector>

#include "mato/centroidal/problem.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

using Script = std::function<WholeBodyOutcome(int iteration, const CenStep& cen)>;

class ScriptedLevel final : public WholeBodyLevel {
 public:
  explicit ScriptedLevel(Script script) : script_(std::move(script)) {}
  WholeBodyOutcome solve(const WholeBodyTask& task, const CenStep& cen) override {
    iterations.push_back(task.iteration);
    continued.push_back(task.continued);
    return script_(task.iteration, cen);
  }
  std::vector<int> iterations;  // the iterations it was asked to solve
  std::vector<bool> continued;  // and whether a later one continues from each

 private:
  Script script_;
};

const motion::MotionSpec& jump() {
  static const motion::MotionSpec spec = test::spec("twisting_jump");
  return spec;
}
const model::Robot& cheetah() { return test::robot("mini_cheetah"); }

AlternationSettings settings(ConsensusPolicy policy) {
  return alternation_settings(test::options(policy));
}

PlanResult run(ScriptedLevel& level, ConsensusPolicy policy = ConsensusPolicy::hierarchical(),
               const std::atomic<bool>* cancel = nullptr) {
  const centroidal::CentroidalProblem problem = centroidal::make_problem(jump(), cheetah());
  return alternate(problem, cheetah(), settings(policy), level, {}, cancel);
}

void expect_stopped_after_cen(const PlanResult& p, const ScriptedLevel& level) {
  EXPECT_EQ(level.iterations, std::vector<int>{1});
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_FALSE(p.iterations[0].wbd_ran);
  EXPECT_GT(p.iterations[0].cen_solver_iterations, 0);
  EXPECT_FALSE(p.centroidal_trajectory.empty());  // what it had is kept
  EXPECT_TRUE(p.trajectory.empty());
}

TEST(Alternation, NoAnswerFailsWithTheLevelsReason) {
  ScriptedLevel level([](int iteration, const CenStep&) {
    WholeBodyOutcome out;
    out.reason =
        "iteration " + std::to_string(iteration) + ": no mato-wbd worker was free within 2 s";
    return out;
  });
  const PlanResult p = run(level);
  EXPECT_EQ(p.status, PlanStatus::Failed);
  EXPECT_EQ(p.reason, "iteration 1: no mato-wbd worker was free within 2 s");
  expect_stopped_after_cen(p, level);
}

TEST(Alternation, ACancelDuringTheWholeBodySolveCancels) {
  std::atomic<bool> cancel{false};
  ScriptedLevel level([&](int, const CenStep&) {
    cancel = true;
    WholeBodyOutcome out;
    out.cancelled = true;
    return out;
  });
  const PlanResult p = run(level, ConsensusPolicy::fixed(3), &cancel);
  EXPECT_EQ(p.status, PlanStatus::Cancelled);
  EXPECT_EQ(p.reason, "cancelled during the whole-body solve of iteration 1");
  expect_stopped_after_cen(p, level);
}

TEST(Alternation, ACancelDuringAUsableSolveStopsBeforeTheNextIteration) {
  std::atomic<bool> cancel{false};
  ScriptedLevel level([&](int, const CenStep& cen) {
    cancel = true;  // arrives while the worker solves; the solve still answers
    WholeBodyOutcome out;
    out.returned = true;
    out.usable = true;
    out.trajectory = cen.trajectory;
    return out;
  });
  const PlanResult p = run(level, ConsensusPolicy::fixed(3), &cancel);
  EXPECT_EQ(p.status, PlanStatus::Cancelled);
  EXPECT_EQ(p.reason, "cancelled before iteration 2");
  EXPECT_EQ(level.iterations, std::vector<int>{1});
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_TRUE(p.iterations[0].wbd_ran);
  EXPECT_EQ(p.trajectory.size(), p.centroidal_trajectory.size());  // the answer is kept
}

// A usable answer made from CEN's own trajectory, with the feedback CEN takes from a WBD one.
WholeBodyOutcome echo(const CenStep& cen) {
  WholeBodyOutcome out;
  out.returned = true;
  out.usable = true;
  out.trajectory = cen.trajectory;
  out.feedback = centroidal_feedback(cen.trajectory, cheetah(), jump());
  return out;
}

TEST(Alternation, OnlyAFixedCountSaysALaterIterationContinues) {
  ScriptedLevel fixed([](int, const CenStep& cen) { return echo(cen); });
  const PlanResult a = run(fixed, ConsensusPolicy::fixed(2));
  ASSERT_EQ(a.status, PlanStatus::Done) << a.reason;
  EXPECT_EQ(fixed.continued, (std::vector<bool>{true, false}));
  // With tolerances any iteration may be the last: none is said to continue. (The answer's CoM
  // is 1 cm off CEN's at knot 0, above the tolerances, so both iterations run.)
  ScriptedLevel until([](int, const CenStep& cen) {
    WholeBodyOutcome out = echo(cen);
    out.trajectory.knots.front().com.x() += 0.01;
    return out;
  });
  const PlanResult b = run(until, ConsensusPolicy::until({1e-6, 1e-6, 1e-6}, 2));
  ASSERT_EQ(b.status, PlanStatus::Done) << b.reason;
  EXPECT_EQ(until.iterations, (std::vector<int>{1, 2}));
  EXPECT_EQ(until.continued, (std::vector<bool>{false, false}));
}

// The first of two fixed iterations is continued: its CEN solve runs at the intermediate
// tolerances (the same Ipopt iterations as that solve on its own, fewer than at the final ones);
// the last runs at the final tolerances.
TEST(Alternation, AContinuedCentroidalSolveStopsAtTheIntermediateTolerances) {
  ScriptedLevel level([](int, const CenStep& cen) { return echo(cen); });
  const PlanResult p = run(level, ConsensusPolicy::fixed(2));
  ASSERT_EQ(p.status, PlanStatus::Done) << p.reason;
  const AlternationSettings s = settings(ConsensusPolicy::fixed(2));
  const centroidal::CentroidalProblem problem = centroidal::make_problem(jump(), cheetah());
  const CenStep loose =
      cen_step(problem, centroidal_options_for(s.centroidal, s.intermediate_centroidal, true),
               nullptr, nullptr);
  const CenStep tight = cen_step(problem, s.centroidal, nullptr, nullptr);
  // MUMPS's SCOTCH ordering is not bit-reproducible: the same solve may take one iteration more.
  EXPECT_NEAR(p.iterations[0].cen_solver_iterations, loose.result.stats.iterations, 1);
  EXPECT_LT(loose.result.stats.iterations + 1, tight.result.stats.iterations);
  EXPECT_LE(loose.result.stats.constraint_violation,
            s.intermediate_centroidal.constraint_tolerance);
  EXPECT_LE(tight.result.stats.constraint_violation, s.centroidal.solver.constraint_tolerance);
  // The last solve, from the first one and tracking the echo's feedback: the final tolerances.
  const centroidal::WholeBodyReference feedback =
      centroidal_feedback(loose.trajectory, cheetah(), jump());
  const CenStep last = cen_step(problem, s.centroidal, &feedback, &loose.result);
  EXPECT_NEAR(p.iterations[1].cen_solver_iterations, last.result.stats.iterations, 1);
  EXPECT_LE(last.result.stats.constraint_violation, s.centroidal.solver.constraint_tolerance);
}

TEST(Alternation, IntermediateCentroidalTolerancesOnlyLoosen) {
  centroidal::CentroidalOptions final_options;
  final_options.solver.tolerance = 1e-6;
  final_options.solver.constraint_tolerance = 1e-3;  // looser than the intermediate 1e-5: kept
  const IntermediateCentroidal intermediate;
  const centroidal::CentroidalOptions c = centroidal_options_for(final_options, intermediate, true);
  EXPECT_EQ(c.solver.tolerance, intermediate.tolerance);
  EXPECT_EQ(c.solver.constraint_tolerance, 1e-3);
  const centroidal::CentroidalOptions last =
      centroidal_options_for(final_options, intermediate, false);
  EXPECT_EQ(last.solver.tolerance, 1e-6);
  IntermediateCentroidal off;
  off.enabled = false;
  EXPECT_EQ(centroidal_options_for(final_options, off, true).solver.tolerance, 1e-6);
  IntermediateCentroidal bad;
  bad.constraint_tolerance = std::nan("");
  try {
    centroidal_options_for(final_options, bad, false);
    ADD_FAILURE() << "a NaN tolerance was taken";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("intermediate_centroidal.constraint_tolerance"),
              std::string::npos)
        << e.what();
  }
}

TEST(Alternation, ALevelThatThrowsFailsThePlan) {
  ScriptedLevel level(
      [](int, const CenStep&) -> WholeBodyOutcome { throw std::runtime_error("worker exploded"); });
  const PlanResult p = run(level);
  EXPECT_EQ(p.status, PlanStatus::Failed);
  EXPECT_EQ(p.reason, "iteration 1: the whole-body solve threw: worker exploded");
  expect_stopped_after_cen(p, level);
}

TEST(Alternation, AnUnusableAnswerStopsWithItsReasonAndKeepsItsTrajectory) {
  ScriptedLevel level([](int, const CenStep& cen) {
    WholeBodyOutcome out;
    out.returned = true;
    out.reason = "iteration 1: the whole-body solve ended no_descent (gaps 3.00e-01): scripted";
    out.trajectory = cen.trajectory;  // CEN against itself: every residual is zero
    return out;
  });
  const PlanResult p = run(level, ConsensusPolicy::fixed(3));
  EXPECT_EQ(p.status, PlanStatus::Failed);
  EXPECT_EQ(p.reason,
            "iteration 1: the whole-body solve ended no_descent (gaps 3.00e-01): scripted");
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_TRUE(p.iterations[0].wbd_ran);
  EXPECT_EQ(p.iterations[0].residuals.com, 0.0);
  EXPECT_EQ(p.iterations[0].residuals.ee, 0.0);
  EXPECT_EQ(p.iterations[0].residuals.am, 0.0);
  EXPECT_EQ(p.trajectory.size(), p.centroidal_trajectory.size());  // kept for a post-mortem
}

TEST(Alternation, AnAnswerOnAnotherTimeGridFailsNamingIt) {
  ScriptedLevel level([](int, const CenStep& cen) {
    WholeBodyOutcome out;
    out.returned = true;
    out.usable = true;
    out.trajectory = cen.trajectory;
    for (motion::TrajectoryKnot& k : out.trajectory.knots) k.time += 0.01;
    return out;
  });
  const PlanResult p = run(level, ConsensusPolicy::fixed(3));
  EXPECT_EQ(p.status, PlanStatus::Failed);
  EXPECT_NE(
      p.reason.find(
          "iteration 1: the whole-body trajectory cannot be compared with the centroidal one"),
      std::string::npos)
      << p.reason;
  EXPECT_NE(p.reason.find("knot 0"), std::string::npos) << p.reason;
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_TRUE(p.trajectory.empty());
}

// Iteration 1 tracks CEN with the spec's first-iteration weights where it sets them, every
// later iteration with its every-iteration weights: each solve is the one of a spec that sets
// those weights outright.
TEST(Alternation, OnlyTheFirstWholeBodySolveTracksWithTheFirstIterationWeights) {
  const centroidal::CentroidalProblem problem = centroidal::make_problem(jump(), cheetah());
  const CenStep cen = cen_step(problem, settings(ConsensusPolicy::fixed(3)).centroidal);
  ASSERT_TRUE(cen.usable()) << cen.result.stats.reason;
  motion::MotionSpec staged = jump();
  staged.options.wholebody_tracking[motion::TrackingTerm::BaseOrientation] = 50.0;
  staged.options.first_iteration_tracking[motion::TrackingTerm::FeetSwing] = 10.0;
  motion::MotionSpec first_alone = staged, later_alone = staged;
  first_alone.options.first_iteration_tracking = {};
  first_alone.options.wholebody_tracking[motion::TrackingTerm::FeetSwing] = 10.0;
  later_alone.options.first_iteration_tracking = {};
  const ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));
  const WbdStep first = wbd_iteration(cheetah(), staged, cen.reference, o, {1, false});
  const WbdStep later = wbd_iteration(cheetah(), staged, cen.reference, o, {2, false});
  const WbdStep first_expected = wbd_step(cheetah(), first_alone, cen.reference, o.wholebody);
  const WbdStep later_expected = wbd_step(cheetah(), later_alone, cen.reference, o.wholebody);
  ASSERT_TRUE(first.usable() && later.usable());
  EXPECT_EQ(first.solution.solver.cost, first_expected.solution.solver.cost);
  EXPECT_EQ(later.solution.solver.cost, later_expected.solution.solver.cost);
  EXPECT_EQ(later.solution.solver.iterations, later_expected.solution.solver.iterations);
  // The loose swing feet made a different plan: the weights reached the solve.
  EXPECT_GT(std::abs(first.solution.solver.cost - later.solution.solver.cost),
            1e-3 * later.solution.solver.cost);
}

// The paper-like weight policy: one set of weights for the whole plan. Every iteration's solve
// (iteration 1, i.e. a hierarchical plan's, and the later ones) is the solve of the same spec
// with no tracking weights of its own, whatever the spec sets.
TEST(Alternation, ThePaperWeightPolicyTracksWithTheSameWeightsInEveryIteration) {
  const centroidal::CentroidalProblem problem = centroidal::make_problem(jump(), cheetah());
  const CenStep cen = cen_step(problem, settings(ConsensusPolicy::fixed(3)).centroidal);
  ASSERT_TRUE(cen.usable()) << cen.result.stats.reason;
  motion::MotionSpec staged = jump();
  staged.options.wholebody_tracking[motion::TrackingTerm::BaseOrientation] = 50.0;
  staged.options.first_iteration_tracking[motion::TrackingTerm::FeetSwing] = 10.0;
  motion::MotionSpec plain = jump();
  plain.options.wholebody_tracking = {};
  plain.options.first_iteration_tracking = {};
  ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));
  o.weights = WeightPolicy::Paper;
  EXPECT_EQ(tracking_for(staged, WeightPolicy::Paper, 1), motion::WholeBodyTracking{});
  EXPECT_EQ(tracking_for(staged, WeightPolicy::Paper, 2), motion::WholeBodyTracking{});
  EXPECT_EQ(tracking_for(staged, WeightPolicy::Tuned, 1), staged.options.tracking_in_iteration(1));
  const WbdStep first = wbd_iteration(cheetah(), staged, cen.reference, o, {1, false});
  const WbdStep later = wbd_iteration(cheetah(), staged, cen.reference, o, {2, false});
  const WbdStep expected = wbd_step(cheetah(), plain, cen.reference, o.wholebody);
  ASSERT_TRUE(first.usable() && later.usable() && expected.usable());
  EXPECT_EQ(first.solution.solver.cost, expected.solution.solver.cost);
  EXPECT_EQ(later.solution.solver.cost, expected.solution.solver.cost);
  EXPECT_EQ(later.solution.solver.iterations, expected.solution.solver.iterations);
  // The tuned policy on the same spec solves another problem: the policy is what decides.
  o.weights = WeightPolicy::Tuned;
  const WbdStep tuned = wbd_iteration(cheetah(), staged, cen.reference, o, {2, false});
  ASSERT_TRUE(tuned.usable());
  EXPECT_GT(std::abs(tuned.solution.solver.cost - expected.solution.solver.cost),
            1e-3 * expected.solution.solver.cost);
  EXPECT_EQ(weight_policy_from_string("paper"), WeightPolicy::Paper);
  EXPECT_EQ(std::string(to_string(WeightPolicy::Tuned)), "tuned");
  EXPECT_NE(test::message_of([] { weight_policy_from_string("loose"); }).find("'loose'"),
            std::string::npos);
}

// The intermediate budget never fails a plan: a continued solve that stops at it with gaps left
// goes on to the full budget from where it stopped.
TEST(Alternation, ACappedWholeBodySolveWithGapsLeftGoesOnToTheFullBudget) {
  const centroidal::CentroidalProblem problem = centroidal::make_problem(jump(), cheetah());
  const CenStep cen = cen_step(problem, settings(ConsensusPolicy::fixed(3)).centroidal);
  ASSERT_TRUE(cen.usable()) << cen.result.stats.reason;
  ConsensusOptions o;
  o.intermediate_fddp_iterations = 1;
  o.wholebody.fddp.close_gaps_cost = -1.0;  // no gap-closing rollout at the limit
  const WbdStep capped = wbd_step(cheetah(), jump(), cen.reference, wholebody_options_for(o, true));
  ASSERT_FALSE(capped.usable())
      << "one FDDP iteration closed the warm start's gaps: the case is not exercised";
  const WbdStep step =
      wbd_iteration(cheetah(), jump(), cen.reference, o, {.iteration = 1, .continued = true});
  EXPECT_TRUE(step.usable()) << step.solution.solver.message;
  EXPECT_GT(step.solution.solver.iterations, 1);
  EXPECT_GE(step.seconds, capped.seconds * 0.5);  // both solves are counted
  // Not continued: the full budget from the start, the same plan as wbd_step's.
  const WbdStep last =
      wbd_iteration(cheetah(), jump(), cen.reference, o, {.iteration = 1, .continued = false});
  const WbdStep direct = wbd_step(cheetah(), jump(), cen.reference, o.wholebody);
  EXPECT_EQ(last.solution.solver.iterations, direct.solution.solver.iterations);
  EXPECT_EQ(last.solution.solver.cost, direct.solution.solver.cost);
}

// A final whole-body solve whose constraint rows are still violated when its FDDP budget runs
// out goes on once from its iterate, multipliers and penalty: the plan's last solve is not
// returned breaking limits by more than its margin only because the budget was spent.
TEST(Alternation, AFinalSolveLeftViolatingItsRowsGoesOnOnce) {
  const centroidal::CentroidalProblem problem = centroidal::make_problem(jump(), cheetah());
  const CenStep cen = cen_step(problem, settings(ConsensusPolicy::fixed(3)).centroidal);
  ASSERT_TRUE(cen.usable()) << cen.result.stats.reason;
  ConsensusOptions o;
  o.wholebody.fddp.max_iterations = 15;
  const WbdStep direct = wbd_step(cheetah(), jump(), cen.reference, o.wholebody);
  const double tolerance = o.wholebody.augmented_lagrangian.tolerance;
  ASSERT_GT(direct.solution.constraints.violation, tolerance)
      << "15 FDDP iterations made the rows hold: the case is not exercised";
  const WbdStep last =
      wbd_iteration(cheetah(), jump(), cen.reference, o, {.iteration = 1, .continued = false});
  EXPECT_GT(last.solution.solver.iterations, direct.solution.solver.iterations);
  EXPECT_LT(last.solution.constraints.violation, direct.solution.constraints.violation);
  EXPECT_GE(last.seconds, direct.seconds * 0.5);  // both solves are counted
}

}  // namespace
}  // namespace mato::consensus
