// Orientation parameterisation and the equimomental ellipsoid, against independent formulas.
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "mato/centroidal/ellipsoid.hpp"
#include "mato/centroidal/rotation.hpp"
#include "mato/model/algorithms.hpp"
#include "mato/motion/motion_spec.hpp"
#include "test_support.hpp"

namespace mato::centroidal {
namespace {

constexpr double kPi = std::numbers::pi;

Vec3 random_angles(std::mt19937& rng, double pitch_limit = 1.3) {
  std::uniform_real_distribution<double> any(-kPi, kPi), pitch(-pitch_limit, pitch_limit);
  return Vec3(any(rng), pitch(rng), any(rng));
}

Mat3 skew(const Vec3& w) {
  Mat3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

TEST(Rotation, MatchesTheMotionSpecConvention) {
  std::mt19937 rng(1);
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = random_angles(rng);
    const Mat3 expected = motion::quaternion_from_rpy(a).toRotationMatrix();
    EXPECT_LT((rotation_from_rpy(a) - expected).cwiseAbs().maxCoeff(), 1e-14);
  }
}

TEST(Rotation, AngularVelocityMapIsTheDerivativeOfTheRotation) {
  // [omega]x = dR/dt R^T with dR/dt by central differences along the angle rates.
  std::mt19937 rng(2);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = random_angles(rng);
    const Vec3 rate(normal(rng), normal(rng), normal(rng));
    const double h = 1e-6;
    const Mat3 dR =
        (rotation_from_rpy(Vec3(a + h * rate)) - rotation_from_rpy(Vec3(a - h * rate))) / (2 * h);
    const Mat3 omega_hat = dR * rotation_from_rpy(a).transpose();
    EXPECT_LT((omega_hat - skew(angular_velocity_map(a) * rate)).cwiseAbs().maxCoeff(), 1e-8);
  }
}

TEST(Rotation, AnglesFromRotationRoundTripOnTheRequestedBranch) {
  std::mt19937 rng(3);
  for (int i = 0; i < 50; ++i) {
    const Vec3 a = random_angles(rng);
    EXPECT_LT((rpy_from_rotation(rotation_from_rpy(a), a) - a).norm(), 1e-10);
  }
  // A half turn stays pi (not -pi) next to pi, and windings survive.
  EXPECT_NEAR(rpy_from_rotation(rotation_from_rpy(Vec3(0, 0, kPi)), Vec3(0, 0, 3.0)).z(), kPi,
              1e-12);
  EXPECT_NEAR(rpy_from_rotation(rotation_from_rpy(Vec3(0, 0, 1.5 * kPi)), Vec3(0, 0, 4.5)).z(),
              1.5 * kPi, 1e-12);
  // The other Euler branch (roll + pi, pi - pitch, yaw + pi) when it is the closer one.
  const Vec3 b(kPi, kPi - 0.2, kPi + 0.1);
  EXPECT_LT((rpy_from_rotation(rotation_from_rpy(b), b) - b).norm(), 1e-10);
}

TEST(Rotation, RatesFromAngularVelocityInvertTheMap) {
  const Vec3 a(0.3, -0.4, 2.0), omega(0.5, -1.0, 2.0);
  EXPECT_LT((angular_velocity_map(a) * rpy_rates_from_angular_velocity(a, omega) - omega).norm(),
            1e-12);
  EXPECT_THROW(rpy_rates_from_angular_velocity(Vec3(0, kPi / 2, 0), omega), Error);
}

TEST(Ellipsoid, SolidSphereHasTwoFifthsMR2) {
  const double m = 3.0, a = 0.2;
  const Vec3 moments = ellipsoid_principal_moments(Vec3(a, a, a), m);
  EXPECT_NEAR(moments.x(), 0.4 * m * a * a, 1e-15);
  EXPECT_NEAR(moments.y(), 0.4 * m * a * a, 1e-15);
  EXPECT_NEAR(ellipsoid_mass(Vec3(a, a, a), 1000.0), 1000.0 * 4.0 / 3.0 * kPi * a * a * a, 1e-12);
}

TEST(Ellipsoid, FitRecoversSemiAxesOrientationAndDensity) {
  const double m = 9.0;
  const Vec3 e(0.35, 0.18, 0.1), gamma(0.1, -0.2, 2.5);
  const Mat3 I = ellipsoid_inertia(e, gamma, m);
  // Independent: the world inertia is R diag(moments) R^T with R from Eigen's angle-axis.
  const Mat3 R = motion::quaternion_from_rpy(gamma).toRotationMatrix();
  EXPECT_LT((I - R * ellipsoid_principal_moments(e, m).asDiagonal() * R.transpose()).norm(), 1e-14);
  const EllipsoidFit fit = fit_ellipsoid(I, m, R, gamma);
  EXPECT_LT((fit.semi_axes - e).norm(), 1e-10);
  EXPECT_LT((fit.rpy - gamma).norm(), 1e-8);
  // The density makes the ellipsoid as heavy as the robot (eq. 3b).
  EXPECT_NEAR(ellipsoid_mass(fit.semi_axes, fit.density), m, 1e-10);
  EXPECT_NEAR(density_from_inertia(I, m), m / (4.0 / 3.0 * kPi * e.prod()), 1e-8);
}

TEST(Ellipsoid, FitOfTheRobotReproducesItsCompositeInertia) {
  for (const std::string name : {"mini_cheetah", "a1"}) {
    const model::Robot& robot = test::robot(name);
    const RobotFacts facts = robot_facts(robot);
    const EllipsoidFit fit = fit_ellipsoid(facts.standing_inertia, facts.mass);
    EXPECT_LT(
        (ellipsoid_inertia(fit.semi_axes, fit.rpy, facts.mass) - facts.standing_inertia).norm(),
        1e-12)
        << name;
    // The trunk is long in x and flat in z: semi-axes ordered x > y > z, frame near the base.
    EXPECT_GT(fit.semi_axes.x(), fit.semi_axes.y()) << name;
    EXPECT_GT(fit.semi_axes.y(), fit.semi_axes.z()) << name;
    EXPECT_LT(fit.rpy.norm(), 0.1) << name;
  }
}

TEST(Ellipsoid, RefusesInertiasNoSolidHas) {
  EXPECT_NE(test::message_of([] {
              fit_ellipsoid(Vec3(1.0, 1.0, 3.0).asDiagonal().toDenseMatrix(), 1.0);
            }).find("triangle inequality"),
            std::string::npos);
  EXPECT_NE(test::message_of([] {
              fit_ellipsoid(Vec3(1.0, -1.0, 1.0).asDiagonal().toDenseMatrix(), 1.0);
            }).find("positive definite"),
            std::string::npos);
  Mat3 asymmetric = Mat3::Identity();
  asymmetric(0, 1) = 0.1;
  EXPECT_NE(test::message_of([&] { fit_ellipsoid(asymmetric, 1.0); }).find("symmetric"),
            std::string::npos);
}

TEST(Problem, RobotFactsOfTheStandingRobot) {
  for (const std::string name : {"mini_cheetah", "a1"}) {
    const model::Robot& robot = test::robot(name);
    const RobotFacts facts = robot_facts(robot);
    EXPECT_NEAR(facts.mass, model::total_mass(robot.model), 1e-12);
    // Standing feet rest on the ground: CoM height plus the nominal foothold height is zero.
    for (int j = 0; j < kNumLegs; ++j)
      EXPECT_NEAR(
          robot.config.standing_base_height + facts.standing_com.z() + facts.nominal_feet(2, j),
          0.0, 1e-3)
          << name << " leg " << j;
    // Left and right feet mirror each other.
    EXPECT_NEAR(facts.nominal_feet(1, 0), -facts.nominal_feet(1, 1), 2e-3) << name;
  }
}

TEST(Problem, KnotsContactsAndTargetsFollowTheSpec) {
  const CentroidalProblem p = test::problem("parkour");
  EXPECT_EQ(p.knots, 241);
  EXPECT_DOUBLE_EQ(p.time_step, 0.01);
  ASSERT_EQ(p.targets.size(), 4u);
  EXPECT_EQ(p.targets[0].knot, 0);
  EXPECT_EQ(p.targets[1].knot, 65);
  EXPECT_EQ(p.targets[2].knot, 145);
  EXPECT_EQ(p.targets[3].knot, 240);
  EXPECT_TRUE(p.in_contact(0, 0));
  EXPECT_FALSE(p.in_contact(40, 0));  // flight 0.40 - 0.65 s
  EXPECT_TRUE(p.in_contact(65, 3));
  EXPECT_TRUE(p.in_contact(240, 2));  // the last stance covers t = duration
  // The initial CoM is the model's CoM of the initial configuration.
  EXPECT_NEAR(p.initial_com.z(), 0.29 + p.robot.standing_com.z(), 1e-12);
  // Waypoint footholds sit exactly on the ramps (the YAML rounds them to 0.1 mm).
  for (int j = 0; j < kNumLegs; ++j) {
    const Vec3 foot = p.targets[1].pose.feet->col(j);
    EXPECT_DOUBLE_EQ(foot.z(), p.spec.terrain.height(foot.x(), foot.y()));
  }
}

TEST(Problem, RefusesAnotherRobotsModel) {
  const motion::MotionSpec s = test::spec("twisting_jump");
  EXPECT_NE(test::message_of([&] { make_problem(s, test::robot("a1")); }).find("mini_cheetah"),
            std::string::npos);
}

}  // namespace
}  // namespace mato::centroidal
