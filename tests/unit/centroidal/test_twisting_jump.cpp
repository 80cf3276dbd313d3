// The paper's 180 deg twisting jump (Sec. V-A): solved to Ipopt's tolerances, physical, turning
// through the angular momentum gained in take-off; warm starts; the motion::Trajectory view.
#include <numbers>

#include <gtest/gtest.h>

#include "mato/model/algorithms.hpp"
#include "test_support.hpp"

namespace mato::centroidal {
namespace {

constexpr double kPi = std::numbers::pi;

class TwistingJump : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new CentroidalProblem(test::problem("twisting_jump"));
    result_ = new CentroidalResult(solve(*problem_, test::test_options()));
  }
  static void TearDownTestSuite() {
    delete result_;
    delete problem_;
  }
  static const CentroidalKnot& at(double t) {
    return result_->trajectory.knots[static_cast<std::size_t>(std::lround(t / 0.01))];
  }
  static CentroidalProblem* problem_;
  static CentroidalResult* result_;
};
CentroidalProblem* TwistingJump::problem_ = nullptr;
CentroidalResult* TwistingJump::result_ = nullptr;

TEST_F(TwistingJump, SolvesToIpoptSuccess) {
  const SolverStats& s = result_->stats;
  std::printf(
      "twisting jump (cold): %s, %d iterations, %.2f s wall, %.2f s CPU, violation %.1e, objective %.4f\n",
      to_string(s.status), s.iterations, s.solve_time, s.cpu_time, s.constraint_violation,
      s.objective);
  EXPECT_EQ(s.status, SolveStatus::Success) << s.reason;
  EXPECT_LE(s.constraint_violation, 1e-6);
  EXPECT_EQ(s.variables, 101 * 42);
  EXPECT_FALSE(result_->trajectory.ellipsoid);
}

TEST_F(TwistingJump, IsPhysical) { test::expect_physical(result_->trajectory, *problem_); }

TEST_F(TwistingJump, TurnsHalfARoundOnAngularMomentumGainedInTakeoff) {
  const auto& knots = result_->trajectory.knots;
  // Take-off ends at knot 30 (first flight knot); the momentum of the flight is the angular
  // impulse of the take-off forces about the CoM, computed here from the forces.
  Vec3 impulse = Vec3::Zero();
  for (int k = 0; k < 30; ++k)
    impulse += 0.5 * 0.01 *
               (test::total_moment(knots[static_cast<std::size_t>(k)]) +
                test::total_moment(knots[static_cast<std::size_t>(k + 1)]));
  const Vec3 l_flight = at(0.3).angular_momentum;
  EXPECT_LT((l_flight - impulse).norm(), 1e-6);
  EXPECT_GT(l_flight.z(), 1.0);  // kg m^2/s: a spin about the vertical
  // No torque in flight: the momentum holds until touchdown at 0.7 s.
  for (int k = 30; k < 70; ++k)
    EXPECT_LT((knots[static_cast<std::size_t>(k)].angular_momentum - l_flight).norm(), 1e-8);
  // The yaw gained in flight integrates the yaw rate of omega = I^-1 l (rigid inertia).
  double yaw_gain = 0.0;
  for (int k = 30; k < 70; ++k) {
    const auto yaw_rate = [&](int i) {
      const CentroidalKnot& c = knots[static_cast<std::size_t>(i)];
      const Mat3 R = motion::quaternion_from_rpy(c.theta).toRotationMatrix();
      const Vec3 omega =
          R * problem_->robot.standing_inertia.inverse() * R.transpose() * c.angular_momentum;
      return rpy_rates_from_angular_velocity(c.theta, omega).z();
    };
    yaw_gain += 0.5 * 0.01 * (yaw_rate(k) + yaw_rate(k + 1));
  }
  const double yaw_takeoff = at(0.3).theta.z(), yaw_touchdown = at(0.7).theta.z(),
               yaw_final = at(1.0).theta.z();
  std::printf(
      "yaw at take-off %.1f deg, at touchdown %.1f deg, final %.1f deg; flight l_z %.3f kg m^2/s\n",
      yaw_takeoff * 180 / kPi, yaw_touchdown * 180 / kPi, yaw_final * 180 / kPi, l_flight.z());
  EXPECT_NEAR(yaw_touchdown - yaw_takeoff, yaw_gain, 1e-6);
  EXPECT_GT(yaw_touchdown - yaw_takeoff, 0.5 * kPi);  // most of the turn is airborne
  EXPECT_GT(yaw_touchdown, 0.75 * kPi);
  EXPECT_NEAR(yaw_final, kPi, 1e-9);
  EXPECT_LT(at(1.0).angular_momentum.norm(), 1e-9);
  // Level and back in place at the end.
  EXPECT_LT(std::abs(at(1.0).theta.x()) + std::abs(at(1.0).theta.y()), 1e-9);
}

TEST_F(TwistingJump, WarmStartFromThePreviousSolution) {
  SolveInputs inputs;
  inputs.warm_start = result_;
  const CentroidalResult again = solve(*problem_, test::test_options(), inputs);
  std::printf("twisting jump (warm): %s, %d iterations, %.2f s CPU\n",
              to_string(again.stats.status), again.stats.iterations, again.stats.cpu_time);
  EXPECT_TRUE(again.stats.warm_started);
  EXPECT_EQ(again.stats.status, SolveStatus::Success) << again.stats.reason;
  EXPECT_LE(again.stats.iterations, 5);
}

TEST_F(TwistingJump, SecondIterationTracksAWholeBodyReference) {
  // The reference a whole-body solve would hand back, here made from this solution itself:
  // tracking it keeps the solution, with I_crb in l = I omega.
  const motion::Trajectory wbd = to_motion_trajectory(result_->trajectory, *problem_);
  const WholeBodyReference reference =
      reference_from_trajectory(wbd, test::robot("mini_cheetah"), problem_->spec.terrain);
  SolveInputs inputs;
  inputs.reference = &reference;
  inputs.warm_start = result_;
  const CentroidalResult second = solve(*problem_, test::test_options(), inputs);
  std::printf(
      "twisting jump (2nd iteration, reference + warm start): %s, %d iterations, %.2f s CPU\n",
      to_string(second.stats.status), second.stats.iterations, second.stats.cpu_time);
  EXPECT_EQ(second.stats.status, SolveStatus::Success) << second.stats.reason;
  test::expect_physical(second.trajectory, *problem_);
  double com = 0.0;
  for (std::size_t k = 0; k < second.trajectory.knots.size(); ++k)
    com = std::max(com, (second.trajectory.knots[k].com - result_->trajectory.knots[k].com).norm());
  EXPECT_LT(com, 0.02);
}

TEST_F(TwistingJump, MotionTrajectoryAgreesWithTheRobotModel) {
  const motion::Trajectory t = to_motion_trajectory(result_->trajectory, *problem_);
  ASSERT_EQ(t.size(), result_->trajectory.knots.size());
  const model::Robot& robot = test::robot("mini_cheetah");
  model::Data data(robot.model);
  for (std::size_t k = 0; k < t.size(); k += 5) {
    const motion::TrajectoryKnot& w = t.knots[k];
    const CentroidalKnot& c = result_->trajectory.knots[k];
    const VecX q = w.q, v = w.v;
    // The model's CoM of the base pose (standing joints) is the CEN CoM, and its centroidal
    // momentum with the joints still is [m dr/dt; l]: the rigid inertia of CEN is the model's.
    EXPECT_LT((model::center_of_mass(robot.model, data, q) - c.com).norm(), 1e-9) << "knot " << k;
    const Vec6 h = model::centroidal_momentum(robot.model, data, q, v);
    EXPECT_LT((h - w.h).norm(), 1e-8) << "knot " << k;
    EXPECT_EQ(w.contacts, c.contacts);
    for (int j = 0; j < kNumLegs; ++j)
      EXPECT_LT((w.feet.col(j) - c.feet.col(j) - Vec3(0, 0, robot.config.foot_radius)).norm(),
                1e-12);
  }
  EXPECT_NO_THROW(motion::check_trajectory(t));
}

}  // namespace
}  // namespace mato::centroidal
