// rnea_derivatives and frame_point_derivatives against central finite differences on the
// manifold of rnea / frame kinematics, and M against crba.
#include <gmock/gmock.h>

#include <random>

#include "mato/model/derivatives.hpp"
#include "test_derivatives_support.hpp"
#include "test_support.hpp"

namespace mato::model::test {
namespace {

constexpr double kTol = 1e-6;

class RneaDerivatives : public ::testing::TestWithParam<std::string> {
 protected:
  const Model& model() const { return model_named(GetParam()); }
};

// A few world point forces on frames spread over the tree.
std::vector<PointForce> random_forces(const Model& model, std::mt19937& rng) {
  std::vector<PointForce> forces;
  for (const FrameIndex f : test_frames(model)) forces.push_back({f, random_vector(rng, 3, 20.0)});
  return forces;
}

TEST_P(RneaDerivatives, MatchFiniteDifferencesAtRandomStates) {
  const Model& m = model();
  std::mt19937 rng(7);
  DerivativeData deriv(m);
  Data data(m);
  for (int trial = 0; trial < 4; ++trial) {
    const VecX q = random_configuration(m, rng);
    const VecX v = random_vector(rng, m.nv, 2.0);
    const VecX a = random_vector(rng, m.nv, 5.0);
    const auto forces = trial % 2 ? random_forces(m, rng) : std::vector<PointForce>{};
    rnea_derivatives(m, deriv, q, v, a, forces);
    const auto tau = [&](const VecX& qq, const VecX& vv, const VecX& aa) -> VecX {
      return rnea(m, data, qq, vv, aa, std::span<const PointForce>(forces));
    };
    EXPECT_TRUE(
        near_fd(deriv.dtau_dq, fd_dq(m, q, [&](const VecX& x) { return tau(x, v, a); }), kTol))
        << "dtau/dq, trial " << trial;
    EXPECT_TRUE(near_fd(deriv.dtau_dv, fd_dx(v, [&](const VecX& x) { return tau(q, x, a); }), kTol))
        << "dtau/dv, trial " << trial;
    EXPECT_TRUE(near_fd(deriv.M, crba(m, data, q), 1e-12)) << "M, trial " << trial;
  }
}

TEST_P(RneaDerivatives, GravityArgumentMatchesAModelWithThatGravity) {
  Model m = model();
  std::mt19937 rng(11);
  const VecX q = random_configuration(m, rng);
  const VecX v = random_vector(rng, m.nv);
  const VecX a = random_vector(rng, m.nv);
  const Vec3 g(0.5, -1.0, -3.0);
  DerivativeData with_argument(m);
  rnea_derivatives(m, with_argument, q, v, a, {}, g);
  m.gravity = g;
  DerivativeData with_model(m);
  rnea_derivatives(m, with_model, q, v, a);
  EXPECT_TRUE(near_fd(with_argument.dtau_dq, with_model.dtau_dq, 1e-13));
  Data data(m);
  EXPECT_TRUE(near_fd(with_argument.dtau_dq,
                      fd_dq(m, q, [&](const VecX& x) -> VecX { return rnea(m, data, x, v, a); }),
                      kTol));
}

TEST_P(RneaDerivatives, FramePointDerivativesMatchFiniteDifferences) {
  const Model& m = model();
  std::mt19937 rng(3);
  DerivativeData deriv(m);
  Data data(m);
  const VecX q = random_configuration(m, rng);
  const VecX v = random_vector(rng, m.nv, 2.0);
  const VecX a = random_vector(rng, m.nv, 5.0);
  kinematics_derivatives(m, deriv, q, v, a);
  MatX J(3, m.nv), dv_dq(3, m.nv), da_dq(3, m.nv), da_dv(3, m.nv), J_ref(3, m.nv);
  for (const FrameIndex f : test_frames(m)) {
    frame_point_derivatives(m, deriv, f, J, dv_dq, da_dq, da_dv);
    forward_kinematics(m, data, q);
    frame_point_jacobian(m, data, f, J_ref);
    EXPECT_TRUE(near_fd(J, J_ref, 1e-12)) << "J, frame " << m.frames[f].name;
    const auto velocity = [&](const VecX& qq, const VecX& vv) -> VecX {
      forward_kinematics(m, data, qq, vv);
      return frame_velocity(m, data, f).linear;
    };
    const auto acceleration = [&](const VecX& qq, const VecX& vv) -> VecX {
      forward_kinematics(m, data, qq, vv, a);
      return frame_classical_acceleration(m, data, f).linear;
    };
    EXPECT_TRUE(near_fd(dv_dq, fd_dq(m, q, [&](const VecX& x) { return velocity(x, v); }), kTol))
        << "dv/dq, frame " << m.frames[f].name;
    EXPECT_TRUE(
        near_fd(da_dq, fd_dq(m, q, [&](const VecX& x) { return acceleration(x, v); }), kTol))
        << "da/dq, frame " << m.frames[f].name;
    EXPECT_TRUE(near_fd(da_dv, fd_dx(v, [&](const VecX& x) { return acceleration(q, x); }), kTol))
        << "da/dv, frame " << m.frames[f].name;
  }
  // rnea_derivatives leaves the same kinematics.
  rnea_derivatives(m, deriv, q, v, a);
  MatX da_dq_2(3, m.nv), unused(3, m.nv);
  frame_point_derivatives(m, deriv, test_frames(m).back(), unused, unused, da_dq_2, unused);
  frame_point_derivatives(m, deriv, test_frames(m).back(), J, dv_dq, da_dq, da_dv);
  EXPECT_TRUE(near_fd(da_dq_2, da_dq, 0.0));
}

TEST_P(RneaDerivatives, BadArgumentsAreErrors) {
  const Model& m = model();
  DerivativeData deriv(m);
  const VecX q = neutral(m);
  const VecX v = VecX::Zero(m.nv);
  EXPECT_THAT(message_of([&] { rnea_derivatives(m, deriv, q, VecX::Zero(m.nv + 1), v); }),
              ::testing::HasSubstr("v has"));
  MatX J(3, m.nv), wrong(2, m.nv);
  EXPECT_THAT(message_of([&] { frame_point_derivatives(m, deriv, 10000, J, J, J, J); }),
              ::testing::HasSubstr("frame index 10000 out of range"));
  EXPECT_THAT(message_of([&] { frame_point_derivatives(m, deriv, 0, J, wrong, J, J); }),
              ::testing::HasSubstr("expected 3x"));
}

INSTANTIATE_TEST_SUITE_P(Models, RneaDerivatives, ::testing::ValuesIn(kModelNames),
                         [](const auto& test_info) { return test_info.param; });

}  // namespace
}  // namespace mato::model::test
