// Setting a state and reading it back through ODE's bodies and hinges; the same state seen by
// both engines has the same momentum (ODE's body sums against mato::model's A(q) v).
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace mato::sim {
namespace {

class WorldState : public ::testing::TestWithParam<std::string> {};

TEST_P(WorldState, SetStateReadsBackThroughOde) {
  const model::Robot& r = test::robot(GetParam());
  World world(r, motion::Terrain::none(), test::ideal_config());
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = test::random_q(r, rng);
    const VecX v = test::random_v(r, rng, 2.0);
    world.set_state(q, v);
    const SimState& s = world.state();
    // Same rotation (the quaternion's sign is free).
    const Quat q_in(q[6], q[3], q[4], q[5]);
    const Quat q_out(s.q[6], s.q[3], s.q[4], s.q[5]);
    EXPECT_NEAR(q_in.angularDistance(q_out), 0.0, 1e-12);
    EXPECT_LT((s.q.head<3>() - q.head<3>()).norm(), 1e-12);
    EXPECT_LT((s.q.tail(kNumJoints) - q.tail(kNumJoints)).cwiseAbs().maxCoeff(), 1e-12)
        << "joint angles";
    EXPECT_LT((s.v - v).cwiseAbs().maxCoeff(), 1e-12) << "velocities";
  }
}

TEST_P(WorldState, OdeMomentumEqualsCentroidalMap) {
  const model::Robot& r = test::robot(GetParam());
  World world(r, motion::Terrain::none(), test::ideal_config());
  model::Data data(r.model);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const VecX q = test::random_q(r, rng);
    const VecX v = test::random_v(r, rng, 2.0);
    world.set_state(q, v);
    const Vec6 h_model = model::centroidal_momentum(r.model, data, q, v);
    const Vec6 h_ode = world.centroidal_momentum();
    EXPECT_LT((h_model - h_ode).norm(), 1e-10 * (1.0 + h_model.norm()))
        << h_model.transpose() << "\n"
        << h_ode.transpose();
    EXPECT_LT((world.center_of_mass() - model::center_of_mass(r.model, data, q)).norm(), 1e-12);
  }
}

TEST_P(WorldState, KineticEnergyEqualsModelMassMatrix) {
  // v^T M v / 2 with M from CRBA (armature on its diagonal) against ODE's body sum plus the
  // armature term: the World's bodies carry the Model's mass properties exactly.
  const model::Robot& r = test::robot(GetParam());
  World world(r, motion::Terrain::none(), test::ideal_config());
  model::Data data(r.model);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    const VecX q = test::random_q(r, rng);
    const VecX v = test::random_v(r, rng, 2.0);
    world.set_state(q, v);
    const double e_model = 0.5 * v.dot(model::crba(r.model, data, q) * v);
    EXPECT_NEAR(world.kinetic_energy(), e_model, 1e-10 * (1.0 + e_model));
  }
}

TEST_P(WorldState, WrappedHipAnglesStayUnwrapped) {
  // Mini Cheetah hips turn +-5 rad, beyond ODE's (-pi, pi] hinge angle.
  const model::Robot& r = test::robot(GetParam());
  World world(r, motion::Terrain::none(), test::ideal_config(Vec3::Zero()));
  VecX q = test::standing_q(r, 1.0);
  const int iq = r.model.idx_q[r.model.body_of_joint(r.config.legs[0].joints[1])];
  const double target = std::min(r.model.upper_position_limit[iq] - 0.1, 4.0);
  q[iq] = target;
  VecX v = VecX::Zero(r.model.nv);
  world.set_state(q, v);
  EXPECT_NEAR(world.state().q[iq], target, 1e-12);
  world.step(5);  // no gravity, no torque: stays put
  EXPECT_NEAR(world.state().q[iq], target, 1e-9);
}

TEST(WorldBuild, RefusesAWrongSizedState) {
  const model::Robot& r = test::robot("mini_cheetah");
  World world(r, motion::Terrain::flat(), SimConfig{});
  EXPECT_THROW(world.set_state(VecX::Zero(5), VecX::Zero(r.model.nv)), Error);
  VecX q = test::standing_q(r, 0.3);
  q[3] = 2.0;  // not a unit quaternion
  EXPECT_THROW(world.set_state(q, VecX::Zero(r.model.nv)), Error);
}

INSTANTIATE_TEST_SUITE_P(Robots, WorldState, ::testing::Values("mini_cheetah", "a1"));

}  // namespace
}  // namespace mato::sim
