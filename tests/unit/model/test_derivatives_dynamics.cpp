// Derivatives of forward, contact-constrained and impulse dynamics against central finite
// differences (on the manifold for q) of the model library's own forward_dynamics,
// contact_dynamics and impulse_dynamics.
#include <gmock/gmock.h>

#include <random>

#include "mato/model/derivatives.hpp"
#include "test_derivatives_support.hpp"
#include "test_support.hpp"

namespace mato::model::test {
namespace {

constexpr double kTol = 1e-6;

struct Scenario {
  std::string robot;
  int contacts;  // the first n feet
  ContactOptions options;
  double restitution;
};

void PrintTo(const Scenario& s, std::ostream* os) {
  *os << s.robot << " with " << s.contacts << " contacts, kd " << s.options.baumgarte_velocity
      << ", kp " << s.options.baumgarte_position << ", regularization " << s.options.regularization
      << ", restitution " << s.restitution;
}

const Robot& robot_named(const std::string& name) { return name == "a1" ? a1() : mini_cheetah(); }

class DynamicsDerivatives : public ::testing::TestWithParam<Scenario> {
 protected:
  const Robot& robot() const { return robot_named(GetParam().robot); }
  const Model& model() const { return robot().model; }
  std::vector<FrameIndex> contacts() const {
    return {robot().foot_frames.begin(), robot().foot_frames.begin() + GetParam().contacts};
  }
};

TEST_P(DynamicsDerivatives, ForwardDynamicsMatchesFiniteDifferences) {
  const Model& m = model();
  std::mt19937 rng(21);
  Data fd_data(m);
  DerivativeData deriv(m);
  const VecX q = random_configuration(m, rng);
  const VecX v = random_vector(rng, m.nv, 2.0);
  const VecX tau = random_vector(rng, m.nv, 10.0);
  forward_dynamics_derivatives(m, deriv, q, v, tau);
  const auto ddq = [&](const VecX& qq, const VecX& vv, const VecX& tt) -> VecX {
    return forward_dynamics(m, fd_data, qq, vv, tt);
  };
  EXPECT_TRUE(near_fd(deriv.ddq, ddq(q, v, tau), 1e-10));
  EXPECT_TRUE(
      near_fd(deriv.ddq_dq, fd_dq(m, q, [&](const VecX& x) { return ddq(x, v, tau); }), kTol));
  EXPECT_TRUE(near_fd(deriv.ddq_dv, fd_dx(v, [&](const VecX& x) { return ddq(q, x, tau); }), kTol));
  EXPECT_TRUE(
      near_fd(deriv.ddq_dtau, fd_dx(tau, [&](const VecX& x) { return ddq(q, v, x); }), kTol));
}

TEST_P(DynamicsDerivatives, ContactDynamicsMatchesFiniteDifferences) {
  const Model& m = model();
  const auto feet = contacts();
  const int n = 3 * static_cast<int>(feet.size());
  const ContactOptions& options = GetParam().options;
  std::mt19937 rng(5);
  Data data(m, 4), fd_data(m, 4);
  DerivativeData deriv(m, 4);
  for (int trial = 0; trial < 3; ++trial) {
    const VecX q = bent_leg_configuration(m, robot().config.standing_joints, rng);
    const VecX v = random_vector(rng, m.nv, 1.5);
    const VecX tau = random_vector(rng, m.nv, 8.0);
    // Anchors a little away from the feet so that the position term acts.
    std::vector<Vec3> anchors;
    forward_kinematics(m, data, q);
    for (const FrameIndex f : feet)
      anchors.push_back(frame_placement(m, data, f).translation + random_vector(rng, 3, 0.01));
    const std::span<const Vec3> anchor_span = options.baumgarte_position != 0.0
                                                  ? std::span<const Vec3>(anchors)
                                                  : std::span<const Vec3>();
    contact_dynamics_derivatives(m, deriv, q, v, tau, feet, options, anchor_span);
    const auto solve = [&](const VecX& qq, const VecX& vv, const VecX& tt, bool forces) -> VecX {
      contact_dynamics(m, fd_data, qq, vv, tt, feet, options, anchor_span);
      return forces ? VecX(fd_data.contact_forces()) : fd_data.ddq;
    };
    for (const bool forces : {false, true}) {
      const char* what = forces ? "lambda" : "ddq";
      const MatX& d_dq = forces ? deriv.lambda_dq : deriv.ddq_dq;
      const MatX& d_dv = forces ? deriv.lambda_dv : deriv.ddq_dv;
      const MatX& d_dtau = forces ? deriv.lambda_dtau : deriv.ddq_dtau;
      const auto rows = [&](const MatX& x) -> MatX { return forces ? MatX(x.topRows(n)) : x; };
      EXPECT_TRUE(
          near_fd(forces ? VecX(deriv.lambda.head(n)) : deriv.ddq, solve(q, v, tau, forces), 1e-10))
          << what;
      EXPECT_TRUE(near_fd(
          rows(d_dq), fd_dq(m, q, [&](const VecX& x) { return solve(x, v, tau, forces); }), kTol))
          << what << "/dq, trial " << trial;
      EXPECT_TRUE(near_fd(rows(d_dv),
                          fd_dx(v, [&](const VecX& x) { return solve(q, x, tau, forces); }), kTol))
          << what << "/dv, trial " << trial;
      EXPECT_TRUE(near_fd(rows(d_dtau),
                          fd_dx(tau, [&](const VecX& x) { return solve(q, v, x, forces); }), kTol))
          << what << "/dtau, trial " << trial;
    }
  }
}

TEST_P(DynamicsDerivatives, ImpulseDynamicsMatchesFiniteDifferences) {
  const Model& m = model();
  const auto feet = contacts();
  const int n = 3 * static_cast<int>(feet.size());
  const double e = GetParam().restitution;
  const double reg = GetParam().options.regularization;
  std::mt19937 rng(8);
  Data fd_data(m, 4);
  DerivativeData deriv(m, 4);
  const VecX q = bent_leg_configuration(m, robot().config.standing_joints, rng);
  const VecX v = random_vector(rng, m.nv, 1.5);
  impulse_dynamics_derivatives(m, deriv, q, v, feet, e, reg);
  const auto solve = [&](const VecX& qq, const VecX& vv, bool impulses) -> VecX {
    impulse_dynamics(m, fd_data, qq, vv, feet, e, reg);
    return impulses ? VecX(fd_data.contact_forces()) : fd_data.dq_after;
  };
  EXPECT_TRUE(near_fd(deriv.v_plus, solve(q, v, false), 1e-10));
  EXPECT_TRUE(near_fd(deriv.lambda.head(n), solve(q, v, true), 1e-10));
  EXPECT_TRUE(near_fd(deriv.v_plus_dq,
                      fd_dq(m, q, [&](const VecX& x) { return solve(x, v, false); }), kTol));
  EXPECT_TRUE(
      near_fd(deriv.v_plus_dv, fd_dx(v, [&](const VecX& x) { return solve(q, x, false); }), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dq.topRows(n),
                      fd_dq(m, q, [&](const VecX& x) { return solve(x, v, true); }), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dv.topRows(n),
                      fd_dx(v, [&](const VecX& x) { return solve(q, x, true); }), kTol));
  EXPECT_TRUE(deriv.lambda_dtau.topRows(n).isZero());
}

ContactOptions baumgarte() {
  ContactOptions o;
  o.baumgarte_velocity = 20.0;
  o.baumgarte_position = 100.0;
  o.regularization = 1e-6;
  return o;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, DynamicsDerivatives,
                         ::testing::Values(Scenario{"mini_cheetah", 4, {}, 0.0},
                                           Scenario{"mini_cheetah", 2, baumgarte(), 0.3},
                                           Scenario{"a1", 4, baumgarte(), 0.0},
                                           Scenario{"a1", 1, {}, 0.5}),
                         [](const auto& test_info) {
                           return test_info.param.robot + "_" +
                                  std::to_string(test_info.param.contacts) + "_contacts" +
                                  (test_info.param.options.baumgarte_velocity != 0.0 ? "_baumgarte"
                                                                                     : "");
                         });

// A generic tree (continuous, prismatic and revolute joints, fixed links) with one contact on
// the floating base itself and one at the far end of a branch.
TEST(DynamicsDerivativesTree, ContactAndImpulseOnBaseAndLeafMatchFiniteDifferences) {
  const Model& m = tree();
  const std::vector<FrameIndex> contacts{0, static_cast<FrameIndex>(m.frames.size() - 1)};
  ASSERT_EQ(m.frames[static_cast<std::size_t>(contacts[0])].body, 0);
  ASSERT_GT(m.frames[static_cast<std::size_t>(contacts[1])].body, 0);
  std::mt19937 rng(17);
  Data fd_data(m, 2);
  DerivativeData deriv(m, 2);
  const VecX q = random_configuration(m, rng);
  const VecX v = random_vector(rng, m.nv, 1.5);
  const VecX tau = random_vector(rng, m.nv, 5.0);
  ContactOptions options;
  options.baumgarte_velocity = 5.0;
  contact_dynamics_derivatives(m, deriv, q, v, tau, contacts, options);
  const auto solve = [&](const VecX& qq, const VecX& vv, const VecX& tt, bool forces) -> VecX {
    contact_dynamics(m, fd_data, qq, vv, tt, contacts, options);
    return forces ? VecX(fd_data.contact_forces()) : fd_data.ddq;
  };
  for (const bool forces : {false, true}) {
    const MatX d_dq = forces ? MatX(deriv.lambda_dq.topRows(6)) : deriv.ddq_dq;
    const MatX d_dv = forces ? MatX(deriv.lambda_dv.topRows(6)) : deriv.ddq_dv;
    const MatX d_dtau = forces ? MatX(deriv.lambda_dtau.topRows(6)) : deriv.ddq_dtau;
    EXPECT_TRUE(
        near_fd(d_dq, fd_dq(m, q, [&](const VecX& x) { return solve(x, v, tau, forces); }), kTol));
    EXPECT_TRUE(
        near_fd(d_dv, fd_dx(v, [&](const VecX& x) { return solve(q, x, tau, forces); }), kTol));
    EXPECT_TRUE(
        near_fd(d_dtau, fd_dx(tau, [&](const VecX& x) { return solve(q, v, x, forces); }), kTol));
  }
  impulse_dynamics_derivatives(m, deriv, q, v, contacts, 0.2);
  const auto jump = [&](const VecX& qq, const VecX& vv, bool impulses) -> VecX {
    impulse_dynamics(m, fd_data, qq, vv, contacts, 0.2);
    return impulses ? VecX(fd_data.contact_forces()) : fd_data.dq_after;
  };
  EXPECT_TRUE(near_fd(deriv.v_plus_dq,
                      fd_dq(m, q, [&](const VecX& x) { return jump(x, v, false); }), kTol));
  EXPECT_TRUE(near_fd(deriv.lambda_dq.topRows(6),
                      fd_dq(m, q, [&](const VecX& x) { return jump(x, v, true); }), kTol));
  EXPECT_TRUE(
      near_fd(deriv.v_plus_dv, fd_dx(v, [&](const VecX& x) { return jump(q, x, false); }), kTol));
}

TEST(DynamicsDerivativesErrors, TooManyContactsAndStraightLegsAreReported) {
  const Robot& r = mini_cheetah();
  const Model& m = r.model;
  DerivativeData deriv(m, 2);
  std::mt19937 rng(1);
  const VecX q = bent_leg_configuration(m, r.config.standing_joints, rng);
  const VecX zero = VecX::Zero(m.nv);
  const std::vector<FrameIndex> feet(r.foot_frames.begin(), r.foot_frames.end());
  EXPECT_THAT(message_of([&] { contact_dynamics_derivatives(m, deriv, q, zero, zero, feet); }),
              ::testing::HasSubstr("4 contacts, but DerivativeData was built for at most 2"));
  // The same foot twice: J M^-1 J^T is singular.
  DerivativeData deriv4(m, 4);
  const std::vector<FrameIndex> twice{feet[0], feet[0]};
  ContactOptions regularized;
  regularized.regularization = 1e-8;
  EXPECT_THAT(
      message_of([&] { impulse_dynamics_derivatives(m, deriv4, q, zero, twice, 0.0, 0.0); }),
      ::testing::HasSubstr("rank"));
  EXPECT_THAT(message_of([&] { contact_dynamics_derivatives(m, deriv4, q, zero, zero, twice); }),
              ::testing::HasSubstr("rank deficient"));
  EXPECT_NO_THROW(contact_dynamics_derivatives(m, deriv4, q, zero, zero, twice, regularized));
  ContactOptions with_position = regularized;
  with_position.baumgarte_position = 10.0;
  EXPECT_THAT(message_of([&] {
                contact_dynamics_derivatives(m, deriv4, q, zero, zero, twice, with_position);
              }),
              ::testing::HasSubstr("needs one anchor per contact"));
}

}  // namespace
}  // namespace mato::model::test
