// The named terms of a knot's cost (knot_cost.hpp), each residual alone against central
// differences on the state manifold (ocp::check_residual_jacobian), and the knot's sum: which
// terms each knot kind gets, term values adding up to the cost, its gradient against central
// differences. The contact forces the force terms read come from a contact node's dynamics at
// each perturbed point, so their Jacobians go through d lambda / d(x, u).
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mato/ocp/derivative_check.hpp"
#include "mato/wholebody/centroidal_residuals.hpp"
#include "mato/wholebody/feet_residual.hpp"
#include "mato/wholebody/force_residuals.hpp"
#include "mato/wholebody/knot_cost.hpp"
#include "mato/wholebody/state_residuals.hpp"
#include "mato/wholebody/wholebody_actions.hpp"
#include "test_support.hpp"

namespace mato::wholebody {
namespace {

using test::mini_cheetah;

using test::shared_model;

constexpr motion::ContactSet kTrotPair{true, false, false, true};

// Every weight on, targets away from the state (test_support.hpp), the same for every call.
KnotCostSettings busy_settings(KnotKind kind, const motion::ContactSet& stance) {
  std::mt19937 rng(29);
  return test::busy_cost_settings(kind, stance, rng);
}

// A running trot-pair knot: its contact node gives lambda(x, u), the shared data the kinematics.
struct Knot {
  std::shared_ptr<const MultibodyState> state = std::make_shared<MultibodyState>(shared_model());
  ContactActionModel node{
      state, 0.01, test::stance_feet_at_stand(mini_cheetah(), kTrotPair, Vec3(0.01, -0.02, 0.005)),
      ContactSettings{},
      KnotCost(shared_model(), mini_cheetah().foot_frames,
               busy_settings(KnotKind::Running, kTrotPair))};
  std::unique_ptr<ocp::ActionData> node_data = node.create_data();
  model::Data pin{*shared_model()};
  KnotShared shared{*shared_model()};
  VecX x, u;

  Knot() {
    std::mt19937 rng(23);
    x = test::random_state(mini_cheetah(), rng, 0.15);
    x[7 + 2] = 2.75;  // FR knee past its 2.7 rad limit
    u = VecX::LinSpaced(12, -8.0, 9.0);
    u[1] = 20.0;  // past the 17 N m hip limit
  }

  // Contact forces at (x, u) through the node's dynamics, then the knot's kinematics into `into`.
  ocp::SharedUpdate update(KnotShared& into) {
    return [this, &into](const ConstVecRef& xi, const ConstVecRef& ui, bool diff) {
      auto& d = static_cast<WholeBodyData&>(*node_data);
      if (diff) {
        node.calc_diff(d, xi, ui);
        update_knot_shared(*shared_model(), pin, into, xi, d.lambda, d.lambda_x, d.lambda_u);
      } else {
        node.calc(d, xi, ui);
        update_knot_shared(*shared_model(), pin, into, xi, d.lambda);
      }
    };
  }
};

struct ResidualCase {
  std::string name;
  std::function<std::shared_ptr<const ocp::Residual>()> make;
  double tolerance;
};

std::vector<ResidualCase> residual_cases() {
  const auto m = shared_model();
  const int nu = 12, ndx = 2 * m->nv;
  const KnotCostSettings s = busy_settings(KnotKind::Running, kTrotPair);
  return {
      {"com", [=] { return std::make_shared<ComResidual>(m, nu, s.target.com); }, 1e-6},
      {"feet",
       [=] {
         return std::make_shared<FeetResidual>(m, mini_cheetah().foot_frames, nu, s.target.feet);
       },
       1e-6},
      {"momentum", [=] { return std::make_shared<MomentumResidual>(m, nu, s.target.momentum); },
       1e-6},
      {"posture", [=] { return std::make_shared<PostureResidual>(m, nu, s.target.posture); }, 1e-6},
      {"velocity", [=] { return velocity_residual(*m, nu, s.target.velocity); }, 1e-6},
      {"joint_position", [=] { return joint_position_residual(*m, nu); }, 1e-6},
      {"control", [=] { return std::make_shared<ocp::ControlResidual>(ndx, nu); }, 1e-6},
      // Through the contact dynamics' derivatives, like the action models' test (2e-5).
      {"friction",
       [=] {
         return std::make_shared<FrictionPyramidResidual>(ndx, nu, kTrotPair, s.normals,
                                                          s.friction);
       },
       2e-5},
      {"contact_force",
       [=] { return std::make_shared<ContactForceResidual>(ndx, nu, kTrotPair, s.target.forces); },
       2e-5},
  };
}

// gtest prints a failing case by its name.
void PrintTo(const ResidualCase& c, std::ostream* os) { *os << c.name; }

class KnotResidual : public ::testing::TestWithParam<ResidualCase> {};

TEST_P(KnotResidual, JacobianMatchesFiniteDifferences) {
  Knot knot;
  const auto residual = GetParam().make();
  auto data = residual->create_data(&knot.shared);
  const ocp::DerivativeCheck check = ocp::check_residual_jacobian(
      *residual, *data, *knot.state, knot.x, knot.u, knot.update(knot.shared));
  EXPECT_LT(check.worst_rel(), GetParam().tolerance)
      << GetParam().name << ": x " << check.x.abs << ", u " << check.u.abs;
  // The residual is not trivially zero, nor its Jacobian.
  EXPECT_GT(data->r.norm(), 1e-3) << GetParam().name;
  EXPECT_GT(data->Rx.norm() + data->Ru.norm(), 1e-3) << GetParam().name;
}

INSTANTIATE_TEST_SUITE_P(EachTerm, KnotResidual, ::testing::ValuesIn(residual_cases()),
                         [](const auto& test_case) { return test_case.param.name; });

std::vector<std::string> term_names(const KnotCost& cost) {
  std::vector<std::string> names;
  for (const ocp::CostTerm& term : cost.terms().terms()) names.push_back(term.name);
  return names;
}

TEST(KnotCostTerms, EachKnotKindGetsItsTerms) {
  const auto m = shared_model();
  const auto feet = mini_cheetah().foot_frames;
  EXPECT_EQ(
      term_names(KnotCost(m, feet, busy_settings(KnotKind::Running, kTrotPair))),
      (std::vector<std::string>{"com", "feet", "momentum", "posture", "velocity", "joint_limits",
                                "torque", "torque_limits", "friction", "contact_force"}));
  // Flight: no forces to weigh. Constraints on (their rows replace the barriers): no barriers.
  KnotCostSettings flight = busy_settings(KnotKind::Running, {});
  flight.weights.joint_limits = flight.weights.torque_limits = flight.weights.friction = 0.0;
  EXPECT_EQ(term_names(KnotCost(m, feet, flight)),
            (std::vector<std::string>{"com", "feet", "momentum", "posture", "velocity", "torque"}));
  // Impact: the landing feet (and the joint-limit barrier) only.
  EXPECT_EQ(term_names(KnotCost(m, feet, busy_settings(KnotKind::Impact, kTrotPair))),
            (std::vector<std::string>{"feet", "joint_limits"}));
  EXPECT_EQ(KnotCost(m, feet, busy_settings(KnotKind::Impact, kTrotPair)).terms().nu(), 0);
  EXPECT_EQ(
      term_names(KnotCost(m, feet, busy_settings(KnotKind::Terminal, kTrotPair))),
      (std::vector<std::string>{"com", "feet", "momentum", "posture", "velocity", "joint_limits"}));
}

TEST(KnotCostTerms, TermValuesAddUpAndTheGradientMatchesFiniteDifferences) {
  Knot knot;
  const KnotCostSettings settings = busy_settings(KnotKind::Running, kTrotPair);
  const KnotCost cost(shared_model(), mini_cheetah().foot_frames, settings);
  auto work = cost.create_data();
  auto& d = static_cast<WholeBodyData&>(*knot.node_data);
  knot.node.calc(d, knot.x, knot.u);
  const double total = cost.value(knot.pin, *work, knot.x, knot.u, d.lambda);
  double sum = 0.0;
  for (const ocp::CostTerm& term : cost.terms().terms()) {
    const double v = cost.terms().value(work->terms, term.name);
    EXPECT_GT(v, 0.0) << term.name << " is not active";
    sum += v;
  }
  EXPECT_NEAR(total, sum, 1e-12 * total);
  // Each term's value is its weight times its activation at its residual.
  const ocp::CostTerm& com = cost.terms().terms()[0];
  EXPECT_NEAR(
      cost.terms().value(work->terms, "com"),
      0.01 * 0.5 * settings.weights.com * (knot.pin.com - settings.target.com).squaredNorm(),
      1e-12);

  const ocp::DerivativeCheck check = ocp::check_cost_gradient(
      cost.terms(), work->terms, *knot.state, knot.x, knot.u, knot.update(*work->shared));
  EXPECT_LT(check.worst_rel(), 2e-5) << "x " << check.x.abs << ", u " << check.u.abs;
  EXPECT_EQ(com.name, "com");
}

}  // namespace
}  // namespace mato::wholebody
