// Forward kinematics, frame Jacobians and dJ/dt v, against hand-computed positions and
// finite differences of forward kinematics through integrate().
#include "test_support.hpp"

namespace mato::model::test {
namespace {

TEST(ForwardKinematics, MiniCheetahFeetAtZeroConfiguration) {
  // robots.md: legs straight down under the hips at q = 0. Foot = abad (+-0.19, +-0.049, 0)
  // + hip (0, +-0.062, 0) + knee (0, 0, -0.209) + foot (0, +-0.004, -0.195).
  const Robot& robot = mini_cheetah();
  Data data(robot.model);
  forward_kinematics(robot.model, data, neutral(robot.model));
  const double x[4] = {0.19, 0.19, -0.19, -0.19};
  const double y[4] = {-1, 1, -1, 1};
  for (int leg = 0; leg < 4; ++leg) {
    const Vec3 foot = frame_placement(robot.model, data, robot.foot_frames[leg]).translation;
    EXPECT_LT((foot - Vec3(x[leg], y[leg] * 0.115, -0.404)).norm(), 1e-12)
        << robot.config.legs[leg].name << ": " << foot.transpose();
  }
}

TEST(ForwardKinematics, MiniCheetahStandingPoseHasFeetOnTheGround) {
  // The YAML standing pose puts the feet (sphere centres) at z = foot_radius with the trunk
  // at base_height.
  const Robot& robot = mini_cheetah();
  VecX q = neutral(robot.model);
  q[2] = robot.config.standing_base_height;
  for (int i = 0; i < kNumJoints; ++i) q[7 + i] = robot.config.standing_joints[i];
  Data data(robot.model);
  forward_kinematics(robot.model, data, q);
  for (int leg = 0; leg < 4; ++leg) {
    const Vec3 foot = frame_placement(robot.model, data, robot.foot_frames[leg]).translation;
    EXPECT_NEAR(foot.z(), robot.config.foot_radius, 1e-5) << robot.config.legs[leg].name;
  }
}

class Kinematics : public ::testing::TestWithParam<std::string> {};

TEST_P(Kinematics, FrameJacobianMatchesFiniteDifferences) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(10);
  Data data(model);
  MatX J(6, model.nv), J3(3, model.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const VecX q = random_configuration(model, rng);
    forward_kinematics(model, data, q);
    for (const FrameIndex f : test_frames(model)) {
      frame_jacobian(model, data, f, J);
      frame_point_jacobian(model, data, f, J3);
      EXPECT_EQ(J3, J.topRows<3>());
      for (int k = 0; k < model.nv; ++k) {
        const VecX dir = VecX::Unit(model.nv, k);
        const Vec6 fd = placement_rate([&](double t) { return frame_at(model, q, dir, t, f); });
        EXPECT_LT((J.col(k) - fd).norm(), 1e-7) << model.frames[f].name << " column " << k << "\n"
                                                << J.col(k).transpose() << "\n"
                                                << fd.transpose();
      }
    }
  }
}

TEST_P(Kinematics, FrameVelocityIsJacobianTimesV) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(11);
  Data data(model);
  MatX J(6, model.nv);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv, 2.0);
  forward_kinematics(model, data, q, v);
  for (const FrameIndex f : test_frames(model)) {
    frame_jacobian(model, data, f, J);
    EXPECT_LT((frame_velocity(model, data, f).vector() - J * v).norm(), 1e-12);
  }
}

TEST_P(Kinematics, AccelerationBiasMatchesFiniteDifferenceOfJv) {
  // dJ/dt v = d/dt (J(q(t)) v) along q(t) = integrate(q, v t).
  const Model& model = model_named(GetParam());
  std::mt19937 rng(12);
  Data data(model), scratch(model);
  MatX Jp(6, model.nv), Jm(6, model.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const VecX q = random_configuration(model, rng);
    const VecX v = random_vector(rng, model.nv, 2.0);
    const double eps = 1e-6;
    for (const FrameIndex f : test_frames(model)) {
      const Vec6 bias = frame_acceleration_bias(model, data, q, v, f);
      forward_kinematics(model, scratch, integrate(model, q, v, eps));
      frame_jacobian(model, scratch, f, Jp);
      forward_kinematics(model, scratch, integrate(model, q, v, -eps));
      frame_jacobian(model, scratch, f, Jm);
      const Vec6 fd = (Jp - Jm) * v / (2 * eps);
      EXPECT_LT((bias - fd).norm(), 1e-6 * (1 + fd.norm())) << model.frames[f].name << "\n"
                                                            << bias.transpose() << "\n"
                                                            << fd.transpose();
    }
  }
}

TEST_P(Kinematics, ClassicalAccelerationIsJaPlusBias) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(13);
  Data data(model);
  MatX J(6, model.nv);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const VecX a = random_vector(rng, model.nv);
  for (const FrameIndex f : test_frames(model)) {
    const Vec6 bias = frame_acceleration_bias(model, data, q, v, f);
    forward_kinematics(model, data, q, v, a);
    frame_jacobian(model, data, f, J);
    EXPECT_LT((frame_classical_acceleration(model, data, f).vector() - (J * a + bias)).norm(),
              1e-11);
  }
}

TEST_P(Kinematics, FramePlacementsMatchUpdate) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(14);
  Data data(model);
  forward_kinematics(model, data, random_configuration(model, rng));
  update_frame_placements(model, data);
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const SE3 direct = frame_placement(model, data, static_cast<FrameIndex>(f));
    EXPECT_LT((direct.translation - data.oMf[f].translation).norm(), 1e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Kinematics, ::testing::ValuesIn(kModelNames));

}  // namespace
}  // namespace mato::model::test
