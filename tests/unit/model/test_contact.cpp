// Contact-constrained and impulse dynamics, checked against the equations they solve (with
// M, h, J and dJ/dt v from the separate algorithms) and against momentum conservation.
#include "test_support.hpp"

namespace mato::model::test {
namespace {

VecX standing(const Robot& robot, std::mt19937& rng, double jitter) {
  VecX q = neutral(robot.model);
  q[2] = robot.config.standing_base_height;
  for (int i = 0; i < kNumJoints; ++i) q[7 + i] = robot.config.standing_joints[i];
  const VecX dq = random_vector(rng, robot.model.nv, jitter);
  return integrate(robot.model, q, dq, 1.0);
}

std::vector<FrameIndex> feet(const Robot& robot, int count) {
  return {robot.foot_frames.begin(), robot.foot_frames.begin() + count};
}

MatX stacked_jacobian(const Model& model, const VecX& q, const std::vector<FrameIndex>& frames) {
  Data data(model);
  forward_kinematics(model, data, q);
  MatX J(3 * frames.size(), model.nv), Jk(3, model.nv);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    frame_point_jacobian(model, data, frames[k], Jk);
    J.middleRows(3 * k, 3) = Jk;
  }
  return J;
}

VecX stacked_bias(const Model& model, const VecX& q, const VecX& v,
                  const std::vector<FrameIndex>& frames) {
  Data data(model);
  VecX out(3 * frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k) {
    out.segment<3>(3 * k) = frame_acceleration_bias(model, data, q, v, frames[k]).head<3>();
  }
  return out;
}

class ContactDynamics : public ::testing::TestWithParam<int> {};

TEST_P(ContactDynamics, SatisfiesConstraintAndEquationsOfMotion) {
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  const int count = GetParam();
  std::mt19937 rng(50 + count);
  Data data(model), check(model);
  for (int trial = 0; trial < 5; ++trial) {
    const VecX q = standing(robot, rng, 0.1);
    const VecX v = random_vector(rng, model.nv, 1.0);
    VecX tau = VecX::Zero(model.nv);
    tau.tail(kNumJoints) = random_vector(rng, kNumJoints, 5.0);
    const std::vector<FrameIndex> contacts = feet(robot, count);
    const VecX ddq = contact_dynamics(model, data, q, v, tau, contacts);
    const VecX lambda = data.contact_forces();
    ASSERT_EQ(lambda.size(), 3 * count);

    const MatX J = stacked_jacobian(model, q, contacts);
    const VecX bias = stacked_bias(model, q, v, contacts);
    const MatX M = crba(model, check, q);
    const VecX h = nonlinear_effects(model, check, q, v);
    EXPECT_LT((J * ddq + bias).norm(), 1e-9) << (J * ddq + bias).transpose();
    EXPECT_LT((M * ddq + h - tau - J.transpose() * lambda).norm(), 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Feet, ContactDynamics, ::testing::Values(1, 2, 3, 4));

TEST(ContactDynamicsOptions, BaumgarteTermsEnterTheConstraint) {
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  std::mt19937 rng(60);
  Data data(model);
  const VecX q = standing(robot, rng, 0.1);
  const VecX v = random_vector(rng, model.nv, 1.0);
  const VecX tau = VecX::Zero(model.nv);
  const std::vector<FrameIndex> contacts = feet(robot, 4);
  std::vector<Vec3> anchors;
  for (int k = 0; k < 4; ++k) anchors.push_back(random_vector(rng, 3, 0.3));
  const ContactOptions options{.baumgarte_velocity = 20.0, .baumgarte_position = 100.0};
  const VecX ddq = contact_dynamics(model, data, q, v, tau, contacts, options, anchors);
  const MatX J = stacked_jacobian(model, q, contacts);
  VecX expected = -stacked_bias(model, q, v, contacts) - 20.0 * J * v;
  forward_kinematics(model, data, q);
  for (int k = 0; k < 4; ++k) {
    expected.segment<3>(3 * k) -=
        100.0 * (frame_placement(model, data, contacts[k]).translation - anchors[k]);
  }
  EXPECT_LT((J * ddq - expected).norm(), 1e-9);
}

TEST(ContactDynamicsOptions, ContactForcesObeyTheLinearMomentumBalance) {
  // From rest: m d2c/dt2 = m Jcom ddq = sum of contact forces + m g (eq. 2).
  const Robot& robot = mini_cheetah();
  std::mt19937 rng(61);
  Data data(robot.model), check(robot.model);
  const VecX q = standing(robot, rng, 0.05);
  const VecX zero = VecX::Zero(robot.model.nv);
  VecX tau = zero;
  tau.tail(kNumJoints) = random_vector(rng, kNumJoints, 3.0);
  const VecX ddq = contact_dynamics(robot.model, data, q, zero, tau, feet(robot, 4));
  Vec3 total = Vec3::Zero();
  for (int k = 0; k < 4; ++k) total += data.contact_forces().segment<3>(3 * k);
  const double m = total_mass(robot.model);
  const Vec3 expected = m * com_jacobian(robot.model, check, q) * ddq - m * robot.model.gravity;
  EXPECT_LT((total - expected).norm(), 1e-9) << total.transpose() << " vs " << expected.transpose();
}

TEST(ContactDynamicsOptions, SingularContactJacobianIsAnErrorUnlessRegularised) {
  // The same foot twice: the stacked Jacobian has dependent rows, J M^-1 J^T is singular.
  const Robot& robot = mini_cheetah();
  Data data(robot.model);
  const VecX q = neutral(robot.model);
  const VecX zero = VecX::Zero(robot.model.nv);
  const std::vector<FrameIndex> contacts = {robot.foot_frames[0], robot.foot_frames[0]};
  const std::string msg =
      message_of([&] { contact_dynamics(robot.model, data, q, zero, zero, contacts); });
  EXPECT_NE(msg.find("rank deficient"), std::string::npos) << msg;
  EXPECT_NO_THROW(contact_dynamics(robot.model, data, q, zero, zero, contacts,
                                   ContactOptions{.regularization = 1e-8}));
  EXPECT_TRUE(data.ddq.allFinite());
}

TEST(ContactDynamicsOptions, TooManyContactsForTheWorkspaceIsAnError) {
  const Robot& robot = mini_cheetah();
  Data data(robot.model, 2);
  const VecX q = neutral(robot.model);
  const VecX zero = VecX::Zero(robot.model.nv);
  const std::string msg =
      message_of([&] { contact_dynamics(robot.model, data, q, zero, zero, feet(robot, 3)); });
  EXPECT_NE(msg.find("at most 2"), std::string::npos) << msg;
}

TEST(ImpulseDynamics, StopsTheContactPointsAndObeysTheImpulseBalance) {
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  std::mt19937 rng(70);
  Data data(model), check(model);
  for (int count = 1; count <= 4; ++count) {
    const VecX q = standing(robot, rng, 0.1);
    const VecX v_minus = random_vector(rng, model.nv, 1.0);
    const std::vector<FrameIndex> contacts = feet(robot, count);
    const VecX v_plus = impulse_dynamics(model, data, q, v_minus, contacts);
    const VecX impulse = data.contact_forces();
    const MatX J = stacked_jacobian(model, q, contacts);
    const MatX M = crba(model, check, q);
    EXPECT_LT((J * v_plus).norm(), 1e-10);
    EXPECT_LT((M * (v_plus - v_minus) - J.transpose() * impulse).norm(), 1e-10);
    // Linear momentum jumps by the total impulse.
    const Vec6 h_minus = centroidal_momentum(model, check, q, v_minus);
    const Vec6 h_plus = centroidal_momentum(model, check, q, v_plus);
    Vec3 total = Vec3::Zero();
    for (int k = 0; k < count; ++k) total += impulse.segment<3>(3 * k);
    EXPECT_LT((h_plus.head<3>() - h_minus.head<3>() - total).norm(), 1e-10);
    // A plastic impact cannot create kinetic energy.
    EXPECT_LE(v_plus.dot(M * v_plus), v_minus.dot(M * v_minus) + 1e-12);
  }
}

TEST(ImpulseDynamics, ConservesAngularMomentumAboutASingleContactPoint) {
  const Robot& robot = mini_cheetah();
  Model model = robot.model;
  model.gravity.setZero();
  std::mt19937 rng(71);
  Data data(model), check(model);
  const VecX q = standing(robot, rng, 0.2);
  const VecX v_minus = random_vector(rng, model.nv, 1.5);
  const std::vector<FrameIndex> contact = {robot.foot_frames[2]};
  const VecX v_plus = impulse_dynamics(model, data, q, v_minus, contact);
  forward_kinematics(model, check, q);
  const Vec3 p = frame_placement(model, check, contact[0]).translation;
  auto about_contact = [&](const VecX& v) {
    const Vec6 h = centroidal_momentum(model, check, q, v);
    return Vec3(h.tail<3>() + (check.com - p).cross(Vec3(h.head<3>())));
  };
  const Vec3 before = about_contact(v_minus);
  EXPECT_LT((about_contact(v_plus) - before).norm(), 1e-10 * (1 + before.norm()));
  EXPECT_GT((v_plus - v_minus).norm(), 1e-3);  // the impact did something
}

TEST(ImpulseDynamics, RestitutionReversesTheNormalVelocity) {
  const Robot& robot = mini_cheetah();
  const Model& model = robot.model;
  std::mt19937 rng(72);
  Data data(model);
  const VecX q = standing(robot, rng, 0.1);
  const VecX v_minus = random_vector(rng, model.nv, 1.0);
  const std::vector<FrameIndex> contacts = feet(robot, 2);
  const VecX v_plus = impulse_dynamics(model, data, q, v_minus, contacts, 0.5);
  const MatX J = stacked_jacobian(model, q, contacts);
  EXPECT_LT((J * v_plus + 0.5 * J * v_minus).norm(), 1e-10);
}

}  // namespace
}  // namespace mato::model::test
