// Zero-gravity reorientation ("inertia shaping", Sec. V-A and III-C): a rigid body with a
// constant inertia cannot turn without external torque; the equimomental ellipsoid, fed with
// the inertia of a whole-body reference, can.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mato/model/algorithms.hpp"
#include "test_support.hpp"

namespace mato::centroidal {
namespace {

constexpr double kPi = std::numbers::pi;

// What a whole-body solve of the reorientation could hand back: the trunk yaws 0 -> 90 deg
// (smoothstep) while the legs swing (hips +-0.4 rad, abads 0.2 rad, back to the stand at the
// end), the CoM held where it starts, zero momentum; I_crb and feet from the robot model.
motion::Trajectory turning_whole_body(const CentroidalProblem& p, const model::Robot& robot) {
  motion::Trajectory out;
  out.robot = robot.config.robot;
  out.motion = p.spec.name;
  model::Data data(robot.model);
  const double T = p.spec.duration;
  for (int k = 0; k < p.knots; ++k) {
    const double t = p.time(k), s = t / T;
    const double yaw = 0.5 * kPi * s * s * (3.0 - 2.0 * s);
    motion::JointVector joints = p.robot.standing_joints;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const double phase = std::sin(2.0 * kPi * s + leg * 0.5 * kPi);
      joints[3 * leg + 0] += 0.2 * std::sin(2.0 * kPi * s) * (leg % 2 ? 1.0 : -1.0);
      joints[3 * leg + 1] += 0.4 * phase * std::sin(kPi * s);
    }
    motion::TrajectoryKnot knot;
    knot.time = t;
    knot.q.segment<4>(3) = motion::quaternion_from_rpy(Vec3(0, 0, yaw)).coeffs();
    knot.q.tail<kNumJoints>() = joints;
    const VecX q0 = knot.q;
    const Vec3 com_at_origin = model::center_of_mass(robot.model, data, q0);
    knot.q.head<3>() = p.initial_com - com_at_origin;
    const VecX q = knot.q;
    knot.com = model::center_of_mass(robot.model, data, q);
    model::forward_kinematics(robot.model, data, q);
    for (int j = 0; j < kNumLegs; ++j)
      knot.feet.col(j) =
          model::frame_placement(robot.model, data, robot.foot_frames[static_cast<std::size_t>(j)])
              .translation;
    knot.contacts = p.contacts[static_cast<std::size_t>(k)];
    out.knots.push_back(knot);
  }
  return out;
}

// Without contacts nothing can create momentum: what is left of the CoM velocity and the
// angular momentum is the dynamics rows' own violation (Ipopt stops at constr_viol_tol 1e-8,
// not at zero), at most one violation per row and knot (knot 0 included, its momentum rows
// are constraints too; (1 + dt) for the rate rows), over the three components of each vector.
// The angular excursion integrates that momentum through the inertia, so it gets a fixed bound a
// torque leak would still break by orders of magnitude.
void expect_no_momentum(const CentroidalResult& r, double dt) {
  ASSERT_LE(r.stats.constraint_violation, 1e-7);  // else the bound below says little
  const double per_knot = std::sqrt(3.0) * r.stats.constraint_violation * (1.0 + dt);
  for (std::size_t i = 0; i < r.trajectory.knots.size(); ++i) {
    const CentroidalKnot& k = r.trajectory.knots[i];
    const double bound = 1e-10 + static_cast<double>(i + 1) * per_knot;
    EXPECT_LT(k.angular_momentum.norm(), bound) << "knot " << i;
    EXPECT_LT(k.com_velocity.norm(), bound) << "knot " << i;
    EXPECT_LT(k.theta.norm(), 1e-6) << "knot " << i;  // rad: the trunk cannot turn without torque
  }
}

TEST(ZeroGravity, RigidInertiaCannotTurn) {
  const CentroidalProblem p = test::problem("zero_g_reorientation");
  CentroidalOptions options = test::test_options();
  options.ellipsoid = false;  // constant inertia, no reference: a rigid body
  options.solver.max_iterations = 200;
  options.solver.max_cpu_time = 30.0;
  const CentroidalResult turn = solve(p, options);
  std::printf("rigid, 90 deg target: %s after %d iterations (%.2f s CPU): %s\n",
              to_string(turn.stats.status), turn.stats.iterations, turn.stats.cpu_time,
              turn.stats.reason.c_str());
  EXPECT_FALSE(turn.success());
  EXPECT_LE(turn.stats.iterations, 200);
  EXPECT_NE(turn.stats.reason.find("angular momentum"), std::string::npos) << turn.stats.reason;
  // Without the final orientation the same problem solves, and the trunk does not turn at all.
  CentroidalProblem free = p;
  free.targets.back().pose.rpy.reset();
  const CentroidalResult stay = solve(free, options);
  EXPECT_EQ(stay.stats.status, SolveStatus::Success) << stay.stats.reason;
  expect_no_momentum(stay, p.spec.options.time_step);
  std::printf("rigid, no target: yaw reached %.2e rad\n", stay.trajectory.knots.back().theta.z());
}

class ShippedReorientation : public ::testing::TestWithParam<std::string> {};

// The first alternating iteration of the shipped spec (ellipsoid on, no reference yet).
TEST_P(ShippedReorientation, FirstIterationSolvesWithTheEllipsoid) {
  const CentroidalResult result = test::solve_and_check(GetParam(), test::test_options());
  EXPECT_TRUE(result.trajectory.ellipsoid);
  EXPECT_EQ(result.stats.variables, 201 * 48);
  const CentroidalProblem p = test::problem(GetParam());
  expect_no_momentum(result, p.spec.options.time_step);
  for (const CentroidalKnot& k : result.trajectory.knots)  // (3b): the ellipsoid keeps the mass
    EXPECT_NEAR(ellipsoid_mass(k.semi_axes, p.initial_ellipsoid.density), p.robot.mass, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Centroidal, ShippedReorientation,
                         ::testing::Values("zero_g_reorientation", "zero_g_reorientation_a1"));

TEST(ZeroGravity, EllipsoidFollowsTheInertiaOfAWholeBodyReference) {
  const CentroidalProblem p = test::problem("zero_g_reorientation");
  const model::Robot& robot = test::robot("mini_cheetah");
  const motion::Trajectory wbd = turning_whole_body(p, robot);
  const WholeBodyReference reference = reference_from_trajectory(wbd, robot, p.spec.terrain);
  SolveInputs inputs;
  inputs.reference = &reference;
  const CentroidalResult result = solve(p, test::test_options(), inputs);
  std::printf("ellipsoid + reference: %s, %d iterations, %.2f s CPU, violation %.1e\n",
              to_string(result.stats.status), result.stats.iterations, result.stats.cpu_time,
              result.stats.constraint_violation);
  ASSERT_EQ(result.stats.status, SolveStatus::Success) << result.stats.reason;
  EXPECT_LE(result.stats.constraint_violation, 1e-6);
  test::expect_physical(result.trajectory, p);
  expect_no_momentum(result, p.spec.options.time_step);
  // The trunk (the ellipsoid frame) turns the reference's way, and the ellipsoid's inertia is
  // the reference's I_crb, at every knot.
  double yaw_error = 0.0, inertia_error = 0.0, feet_error = 0.0;
  for (std::size_t k = 0; k < wbd.knots.size(); ++k) {
    const CentroidalKnot& c = result.trajectory.knots[k];
    const Mat3 trunk = trunk_rotation(c, p, true);
    yaw_error = std::max(yaw_error, Eigen::AngleAxisd(trunk.transpose() *
                                                      wbd.knots[k].orientation().toRotationMatrix())
                                        .angle());
    inertia_error = std::max(inertia_error, (c.inertia - reference.knots[k].inertia).norm() /
                                                reference.knots[k].inertia.norm());
    feet_error =
        std::max(feet_error, (c.feet - reference.knots[k].feet).colwise().norm().maxCoeff());
  }
  std::printf(
      "tracking: trunk orientation within %.2f deg, inertia within %.1f %%, feet within %.1f mm\n",
      yaw_error * 180 / kPi, 100 * inertia_error, 1000 * feet_error);
  EXPECT_NEAR(trunk_rotation(result.trajectory.knots.back(), p, true).eulerAngles(2, 1, 0)[0],
              0.5 * kPi, 1e-6);
  EXPECT_LT(yaw_error, 5.0 * kPi / 180);
  EXPECT_LT(inertia_error, 0.05);
}

}  // namespace
}  // namespace mato::centroidal
