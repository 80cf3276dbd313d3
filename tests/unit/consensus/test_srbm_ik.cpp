// The SRBM+IK baseline of Sec. V-A on the twisting jump: one rigid-body CEN solve with the
// constant inertia of the initial configuration, then inverse kinematics only.
#include <cstdio>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "mato/centroidal/problem.hpp"
#include "mato/model/algorithms.hpp"
#include "test_support.hpp"

namespace mato::consensus {
namespace {

TEST(SrbmIk, TwistingJumpIsOneRigidBodySolveAndAnIkFit) {
  const motion::MotionSpec s = test::spec("twisting_jump");
  const model::Robot& robot = test::robot("mini_cheetah");
  ConsensusOptions o = test::options(ConsensusPolicy::fixed(3));  // ignored: no consensus
  o.planner = PlannerKind::SrbmIk;
  const PlanResult p = plan(robot, s, o);
  ASSERT_EQ(p.status, PlanStatus::Done) << p.reason;
  EXPECT_EQ(p.planner, PlannerKind::SrbmIk);
  EXPECT_FALSE(p.ellipsoid);
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_EQ(p.iterations[0].wbd_solver_iterations, 0);  // no DDP
  EXPECT_NE(p.iterations[0].wbd_message.find("inverse kinematics"), std::string::npos);
  // Constant inertia: I_crb(q0) turning with the body (world axes), so the same principal moments
  // and one ellipsoid throughout.
  const centroidal::CentroidalProblem problem = centroidal::make_problem(s, robot);
  const Vec3 moments0 = Eigen::SelfAdjointEigenSolver<Mat3>(problem.initial_inertia).eigenvalues();
  ASSERT_EQ(p.centroidal.knots.size(), static_cast<std::size_t>(problem.knots));
  ASSERT_EQ(p.semi_axes.size(), p.centroidal.knots.size());
  for (std::size_t k = 0; k < p.centroidal.knots.size(); ++k) {
    const Vec3 moments =
        Eigen::SelfAdjointEigenSolver<Mat3>(p.centroidal.knots[k].inertia).eigenvalues();
    EXPECT_LT((moments - moments0).norm(), 1e-9 * moments0.norm()) << "knot " << k;
    EXPECT_LT((p.semi_axes[k] - p.semi_axes[0]).norm(), 1e-9);
  }
  // The IK fit follows the rigid body's CoM and lands turned, without dynamics.
  ASSERT_EQ(p.trajectory.size(), p.centroidal_trajectory.size());
  double com = 0.0, peak_lz = 0.0;
  for (std::size_t k = 0; k < p.trajectory.size(); ++k) {
    com = std::max(com, (p.trajectory.knots[k].com - p.centroidal_trajectory.knots[k].com).norm());
    peak_lz = std::max(peak_lz, std::abs(p.centroidal_trajectory.knots[k].h[5]));
  }
  std::printf(
      "SRBM+IK: CEN %.2f s, IK %.2f s, max CoM fit error %.1f mm, peak CEN l_z %.3f, residuals %.2f %.2f %.2f\n",
      p.iterations[0].cen_s, p.iterations[0].wbd_s, 1000 * com, peak_lz, p.final_residuals().com,
      p.final_residuals().ee, p.final_residuals().am);
  // The inertia residual: CEN's I_crb(q0) turning with its trunk (R I_crb(q0) R^T, the spec
  // starts level at yaw 0) against the IK fit's I_crb(q) per knot, the latter summed here body
  // by body (parallel-axis theorem about the whole robot's CoM).
  model::Data data(robot.model);
  const auto crb = [&](const VecX& q) {
    model::forward_kinematics(robot.model, data, q);
    double mass = 0.0;
    Vec3 centre = Vec3::Zero();
    for (std::size_t i = 0; i < robot.model.inertias.size(); ++i) {
      const auto& body = robot.model.inertias[i];
      mass += body.mass;
      centre += body.mass * data.oMi[i].act(body.lever);
    }
    centre /= mass;
    Mat3 inertia = Mat3::Zero();
    for (std::size_t i = 0; i < robot.model.inertias.size(); ++i) {
      const auto& body = robot.model.inertias[i];
      const Mat3& r = data.oMi[i].rotation;
      const Vec3 d = data.oMi[i].act(body.lever) - centre;
      inertia += r * body.rotational * r.transpose() +
                 body.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());
    }
    return inertia;
  };
  EXPECT_LT((crb(p.trajectory.knots[0].q) - problem.initial_inertia).norm(), 1e-6);
  double inertia = 0.0;
  for (std::size_t k = 0; k < p.trajectory.size(); ++k) {
    const Mat3 r = p.centroidal_trajectory.knots[k].orientation().toRotationMatrix();
    inertia += (r * problem.initial_inertia * r.transpose() - crb(p.trajectory.knots[k].q)).norm();
  }
  const double residual = inertia_residual(p.centroidal, p.trajectory, robot);
  EXPECT_NEAR(residual, inertia, 1e-6 * inertia);
  // The plan's own record carries the same residual (alternate() computes it per iteration).
  ASSERT_EQ(p.iterations.size(), 1u);
  EXPECT_NEAR(p.iterations[0].residuals.inertia, residual, 1e-9 * residual);
  EXPECT_NEAR(p.final_residuals().inertia, residual, 1e-9 * residual);
  EXPECT_GT(residual, 0.01);  // the legs move: a rigid body's inertia is not the robot's
  std::printf("SRBM+IK inertia residual %.4f kg m^2 over %zu knots\n", residual,
              p.trajectory.size());
  // 12.5 mm with CEN's former foot-velocity weight 1, 21 mm with 0.1 (its swing feet move faster
  // and the fit trades some CoM for the feet).
  EXPECT_LT(com, 0.03);
  EXPECT_NEAR(std::abs(test::yaw(p.trajectory.knots.back())), M_PI, 0.1);
}

}  // namespace
}  // namespace mato::consensus
