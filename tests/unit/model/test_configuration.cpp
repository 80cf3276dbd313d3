// integrate / difference on the configuration manifold and the quaternion policy.
#include "test_support.hpp"

namespace mato::model::test {
namespace {

class Configuration : public ::testing::TestWithParam<std::string> {};

TEST_P(Configuration, DifferenceInvertsIntegrate) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = random_configuration(model, rng);
    const VecX v = random_vector(rng, model.nv, 1.0);  // |omega| < pi: short way round
    const VecX q1 = integrate(model, q, v, 1.0);
    EXPECT_NEAR(q1.segment<4>(3).norm(), 1.0, 1e-14);
    EXPECT_LT((difference(model, q, q1) - v).norm(), 1e-12);
    EXPECT_LT(difference(model, q, q).norm(), 1e-14);
  }
}

TEST_P(Configuration, IntegrateUsesWorldFrameBaseVelocity) {
  // d/dt of the base placement along integrate(q, v, t) is (dp/dt, omega) in the world frame.
  const Model& model = model_named(GetParam());
  std::mt19937 rng(2);
  const VecX q = random_configuration(model, rng);
  const VecX v = random_vector(rng, model.nv);
  const Vec6 rate = placement_rate([&](double t) {
    Data data(model);
    forward_kinematics(model, data, integrate(model, q, v, t));
    return data.oMi[0];
  });
  EXPECT_LT((rate - v.head<6>()).norm(), 1e-8) << rate.transpose();
}

TEST_P(Configuration, RandomConfigurationsRespectLimits) {
  const Model& model = model_named(GetParam());
  std::mt19937 rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const VecX q = random_configuration(model, rng);
    EXPECT_NEAR(q.segment<4>(3).norm(), 1.0, 1e-12);
    for (int i = 7; i < model.nq; ++i) {
      const double lo = model.lower_position_limit[i], hi = model.upper_position_limit[i];
      EXPECT_GE(q[i], std::isfinite(lo) ? lo : -M_PI);
      EXPECT_LE(q[i], std::isfinite(hi) ? hi : M_PI);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, Configuration, ::testing::ValuesIn(kModelNames));

TEST(QuaternionPolicy, NormalisesWithinToleranceAndRejectsBeyond) {
  const Model& model = mini_cheetah().model;
  Data data(model);
  std::mt19937 rng(4);
  const VecX q = random_configuration(model, rng);
  forward_kinematics(model, data, q);
  const SE3 reference = data.oMi[5];

  VecX slightly_off = q;
  slightly_off.segment<4>(3) *= 1.0 + 0.5 * kQuaternionTolerance;
  forward_kinematics(model, data, slightly_off);
  EXPECT_LT((data.oMi[5].rotation - reference.rotation).norm(), 1e-14);
  EXPECT_LT((data.oMi[5].translation - reference.translation).norm(), 1e-14);

  VecX far_off = q;
  far_off.segment<4>(3) *= 1.01;
  const std::string msg = message_of([&] { forward_kinematics(model, data, far_off); });
  EXPECT_NE(msg.find("quaternion"), std::string::npos) << msg;
  EXPECT_NE(msg.find("norm 1.01"), std::string::npos) << msg;
}

TEST(QuaternionPolicy, WrongSizesAreErrors) {
  const Model& model = mini_cheetah().model;
  Data data(model);
  const VecX q = VecX::Zero(model.nq - 1);
  const std::string msg = message_of([&] { forward_kinematics(model, data, q); });
  EXPECT_NE(msg.find("q has 18 entries, expected 19"), std::string::npos) << msg;
}

TEST(Neutral, IsIdentityBaseAndZeroJoints) {
  const Model& model = tree();
  const VecX q = neutral(model);
  EXPECT_EQ(q.size(), model.nq);
  EXPECT_EQ(q[6], 1.0);
  EXPECT_EQ(q.norm(), 1.0);
}

}  // namespace
}  // namespace mato::model::test
