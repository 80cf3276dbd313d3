// Zero-gravity 90 deg reorientation ("inertia shaping", Sec. V-A): the one shipped motion whose
// spec asks for the ellipsoid. The solves are those of a 3-iteration plan; its iteration 1 tracks
// like a hierarchical plan (the spec's first_iteration_tracking) but stops at the intermediate
// tolerances and budget.
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "../wholebody/rk4_reference.hpp"
#include "mato/centroidal/problem.hpp"
#include "mato/centroidal/to_trajectory.hpp"
#include "mato/model/centroidal.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(ZeroGravity, AlternatingFeedsTheWholeBodyInertiaBackAndLowersTheEeResidual) {
  const motion::MotionSpec s = test::spec("zero_g_reorientation");
  const model::Robot& robot = test::robot("mini_cheetah");
  const centroidal::CentroidalProblem problem = centroidal::make_problem(s, robot);
  ocp::ThreadPool pool(2);
  std::vector<centroidal::CentroidalTrajectory> cen;
  std::vector<motion::Trajectory> wbd;
  std::vector<motion::ConsensusResiduals> res;
  // Keep every iteration's trajectories to check the feedback between them.
  ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));
  std::optional<CenStep> c;
  std::optional<WbdStep> w;
  // The solves plan() runs: intermediate tolerances and budgets, the iteration's tracking weights.
  for (int i = 0; i < 3; ++i) {
    const bool continued = i + 1 < o.policy.max_iterations;
    CenStep cs = cen_step(
        problem, centroidal_options_for(o.centroidal, o.intermediate_centroidal, continued),
        w ? &w->feedback : nullptr, c ? &c->result : nullptr);
    ASSERT_TRUE(cs.usable()) << "iteration " << i + 1 << ": " << cs.result.stats.reason;
    EXPECT_TRUE(
        cs.result.trajectory.ellipsoid);  // hybrid choice: the spec asks for inertia shaping
    ASSERT_TRUE(cs.reference.knots[1].inertia.has_value());  // WBD is told the ellipsoid inertia
    WbdStep ws = wbd_iteration(robot, s, cs.reference, o, {i + 1, continued},
                               w ? &w->solution : nullptr, &pool);
    ASSERT_TRUE(ws.usable()) << "iteration " << i + 1 << ": " << ws.solution.solver.message;
    const motion::ConsensusResiduals r = residuals(cs, ws);
    std::printf(
        "iteration %d: CEN %.1f s, WBD %.1f s (%s), residuals CoM %.3f, EE %.3f, AM %.3f, final yaw %.1f deg\n",
        i + 1, cs.seconds, ws.seconds, ocp::to_string(ws.solution.solver.status), r.com, r.ee, r.am,
        test::yaw(ws.trajectory.knots.back()) * 180 / kPi);
    res.push_back(r);
    cen.push_back(cs.result.trajectory);
    wbd.push_back(ws.trajectory);
    c = std::move(cs);
    w = std::move(ws);
  }
  EXPECT_LT(res.back().ee, 0.9 * res.front().ee);  // iteration 1 against the last
  EXPECT_LT(res.back().ee, 12.9);                  // the paper's alternating EE residual (Table I)
  // The whole-body plans are physical: no contact and no gravity, so h = A(q) v (recomputed from
  // the knots) stays zero, the AM residual against CEN's zero momentum is ~0, and the trunk turns
  // ~90 deg by limb motion alone: as much as the plan's own joint path turns it when the base is
  // moved by exact momentum conservation (wholebody test reference, RK4 between the knots).
  model::Data hdata(robot.model);
  for (std::size_t i = 0; i < wbd.size(); ++i) {
    double h_max = 0.0, rate_max = 0.0, tau_max = 0.0, tau_jump = 0.0;
    std::vector<VecX> joints;
    for (std::size_t n = 0; n + 1 < wbd[i].knots.size(); ++n) {
      rate_max = std::max(rate_max, wbd[i].knots[n].v.tail<12>().lpNorm<Eigen::Infinity>());
      tau_max = std::max(tau_max, wbd[i].knots[n].tau.lpNorm<Eigen::Infinity>());
      if (n > 0)
        tau_jump = std::max(
            tau_jump, (wbd[i].knots[n].tau - wbd[i].knots[n - 1].tau).lpNorm<Eigen::Infinity>());
    }
    std::printf(
        "iteration %zu: WBD joint rates up to %.1f rad/s, torques up to %.1f N m, knot-to-knot torque change up to %.1f N m\n",
        i + 1, rate_max, tau_max, tau_jump);
    for (const auto& k : wbd[i].knots) {
      h_max = std::max(h_max,
                       model::centroidal_momentum(robot.model, hdata, VecX(k.q), VecX(k.v)).norm());
      joints.push_back(k.q.tail<12>());
    }
    const std::vector<VecX> path = wholebody::test::follow_joint_path(
        robot.model, wbd[i].knots.front().q, Vec6::Zero(), joints, s.options.time_step, 4);
    motion::TrajectoryKnot end = wbd[i].knots.back();
    end.q = path.back();
    const double yaw_plan = test::yaw(wbd[i].knots.back()) * 180 / kPi;
    const double yaw_path = test::yaw(end) * 180 / kPi;
    std::printf(
        "iteration %zu: WBD max |h| %.2e, final yaw %.2f deg, its joint path turns the trunk %.2f deg\n",
        i + 1, h_max, yaw_plan, yaw_path);
    EXPECT_LT(h_max, 1e-6);
    EXPECT_LT(res[i].am, 1e-3);
    // The alternation's plan turns by 90 +- 10 deg, and consensus keeps the turn the first
    // iteration found: that one tracks CEN's swing feet loosely (the spec's
    // first_iteration_tracking) and turned 82.6-83.1 deg; binding the feet to CEN's in the later
    // iterations costs about 1 deg of it (81.9-82.3 deg).
    if (i + 1 == wbd.size()) {
      EXPECT_NEAR(yaw_plan, 90.0, 10.0);
    }
    if (i > 0) {
      EXPECT_GE(yaw_plan, test::yaw(wbd[0].knots.back()) * 180 / kPi - 2.0);
    }
    EXPECT_NEAR(yaw_plan, yaw_path, 1.0);
  }
  // CEN itself turns the trunk (the ellipsoid frame) by 90 deg without angular momentum.
  for (const auto& t : cen) {
    EXPECT_NEAR(centroidal::trunk_rotation(t.knots.back(), problem, true).eulerAngles(2, 1, 0)[0],
                0.5 * kPi, 1e-4);
    for (const auto& k : t.knots) EXPECT_LT(k.angular_momentum.norm(), 1e-6);
  }
  // Inertia feedback: from iteration 2 on, the ellipsoid inertia of CEN follows the I_crb(q) of
  // the previous WBD solution (computed here from the robot model, not taken from the library).
  model::Data data(robot.model);
  for (std::size_t i = 1; i < cen.size(); ++i) {
    double error = 0.0, first_iteration = 0.0;  // mean relative Frobenius error over the knots
    const std::size_t n = cen[i].knots.size();
    for (std::size_t k = 1; k < n; ++k) {
      const VecX q = wbd[i - 1].knots[k].q;
      const Mat3 icrb = model::composite_inertia_at_com(robot.model, data, q);
      error += (cen[i].knots[k].inertia - icrb).norm() / icrb.norm() / static_cast<double>(n - 1);
      first_iteration +=
          (cen[0].knots[k].inertia - icrb).norm() / icrb.norm() / static_cast<double>(n - 1);
    }
    std::printf(
        "iteration %zu: ellipsoid inertia on average within %.1f %% of the WBD I_crb (iteration 1: %.1f %%)\n",
        i + 1, 100 * error, 100 * first_iteration);
    // Iteration 2 follows a first WBD solve far from CEN's feet (EE residual ~240): 1.7 %; the
    // last, whose inertia the plan keeps, 1.1 % (the plan is deterministic: the test below).
    // The last bound was 1 % (0.9 % measured) until the WBD tracked CEN's trunk orientation 10x
    // tighter (consensus_wholebody_options): the legs then sweep a little differently and the
    // ellipsoid lags I_crb by 1.1 %, while the plans' orientations agree better (residual
    // 23.8 -> 19.2 rad).
    EXPECT_LT(error, i + 1 == cen.size() ? 0.015 : 0.02);
    EXPECT_LT(error, first_iteration / 4);
  }
}

// The same request gives the same plan, to the last bit: a plan a user re-runs, a CI failure or
// a flight is reproducible. The whole chain is deterministic by construction (AMD ordering in
// MUMPS, FDDP's per-knot derivatives on any number of threads, single-threaded Ceres); a
// randomised fill-reducing ordering (SCOTCH, or METIS as Debian's SCOTCH emulates it) changed
// the KKT solves' round-off from run to run and the alternation amplified it to 0.2 % of the
// ellipsoid inertia error above.
TEST(ZeroGravity, PlanningTwiceGivesTheSamePlan) {
  const motion::MotionSpec s = test::spec("zero_g_reorientation");
  const model::Robot& robot = test::robot("mini_cheetah");
  ocp::ThreadPool pool(2);
  const ConsensusOptions o = test::options(ConsensusPolicy::hierarchical());
  const PlanResult first = plan(robot, s, o, {}, nullptr, &pool);
  const PlanResult second = plan(robot, s, o, {}, nullptr, &pool);
  ASSERT_EQ(first.status, PlanStatus::Done) << first.reason;
  ASSERT_EQ(second.status, PlanStatus::Done) << second.reason;
  ASSERT_EQ(first.trajectory.knots.size(), second.trajectory.knots.size());
  for (std::size_t k = 0; k < first.trajectory.knots.size(); ++k) {
    const motion::TrajectoryKnot& a = first.trajectory.knots[k];
    const motion::TrajectoryKnot& b = second.trajectory.knots[k];
    EXPECT_EQ(a.q, b.q) << "knot " << k;
    EXPECT_EQ(a.v, b.v) << "knot " << k;
    EXPECT_EQ(a.tau, b.tau) << "knot " << k;
  }
}

// SRBM+IK (a single rigid body with constant inertia) cannot turn without external torque: the
// plan fails in its centroidal solve and says why; it does not throw.
TEST(ZeroGravity, TheRigidBodyBaselineFailsWithAReason) {
  ConsensusOptions o = test::options(ConsensusPolicy::hierarchical());
  o.planner = PlannerKind::SrbmIk;
  o.centroidal.solver.max_iterations = 200;
  const PlanResult p = plan(test::robot("mini_cheetah"), test::spec("zero_g_reorientation"), o);
  EXPECT_EQ(p.status, PlanStatus::Failed);
  EXPECT_FALSE(p.ellipsoid);
  EXPECT_NE(p.reason.find("iteration 1: the centroidal solve ended"), std::string::npos)
      << p.reason;
  EXPECT_NE(p.reason.find("angular momentum"), std::string::npos) << p.reason;
  EXPECT_TRUE(p.trajectory.empty());
}

}  // namespace
}  // namespace mato::consensus
