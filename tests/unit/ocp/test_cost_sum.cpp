// The cost vocabulary of mato::ocp on robot-free residuals over R^3 with two controls: the
// activations against their formulas, the finite-difference checker (it passes exact
// Jacobians and fails a wrong entry or an undeclared column), and the cost sum: values by name,
// their sum, the gradient against central differences and the Gauss-Newton Hessian against the
// dense sum of the terms' R^T W R. The constraint set on the same residuals: rows stacked by
// name, each term's Jacobian in its declared columns, the margin on inequalities only, its
// checker, and the augmented-Lagrangian term equal to the arithmetic of constraint_penalty.hpp.
// The box bound on a state slice and on a control slice: its rows by hand, its Jacobian by the
// checker, and bad bounds refused.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "mato/core/error.hpp"
#include "mato/ocp/bound_constraint.hpp"
#include "mato/ocp/constraint_penalty.hpp"
#include "mato/ocp/constraint_set.hpp"
#include "mato/ocp/cost_sum.hpp"
#include "mato/ocp/derivative_check.hpp"

namespace mato::ocp {
namespace {

constexpr int kNx = 3, kNu = 2;

// What the toy residuals share: sin(x0), refreshed by the node (here: the test) at each point.
struct ToyShared final : SharedData {
  double sin_x0 = 0.0;
  double cos_x0 = 0.0;
};

// r = [sin(x0) u0; x1^2 + x2 u1] over all three columns and u. `error` spoils one Jacobian
// entry (d r1 / d x2) to show that the checker notices.
class ToyResidual final : public Residual {
 public:
  explicit ToyResidual(double error = 0.0) : Residual(2, kNx, kNu, {0, kNx}, true), error_(error) {}
  void calc(ResidualData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    const auto& s = static_cast<const ToyShared&>(*d.shared);
    d.r << s.sin_x0 * u[0], x[1] * x[1] + x[2] * u[1];
  }
  void calc_diff(ResidualData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    calc(d, x, u);
    const auto& s = static_cast<const ToyShared&>(*d.shared);
    d.Rx << s.cos_x0 * u[0], 0.0, 0.0, 0.0, 2.0 * x[1], u[1] + error_;
    d.Ru << s.sin_x0, 0.0, 0.0, x[2];
  }

 private:
  double error_;
};

// r = x1 x2 - 1 over the columns [1, 3) only; `depends_on_x0` adds x0 to it, a dependency the
// residual does not declare.
class TailResidual final : public Residual {
 public:
  explicit TailResidual(bool depends_on_x0 = false)
      : Residual(1, kNx, kNu, {1, 2}, false), x0_(depends_on_x0 ? 1.0 : 0.0) {}
  void calc(ResidualData& d, const ConstVecRef& x, const ConstVecRef&) const override {
    d.r[0] = x[1] * x[2] - 1.0 + x0_ * x[0];
  }
  void calc_diff(ResidualData& d, const ConstVecRef& x, const ConstVecRef& u) const override {
    calc(d, x, u);
    d.Rx << x[2], x[1];
  }

 private:
  double x0_;
};

struct Fixture {
  VectorState state{kNx};
  ToyShared shared;
  VecX x = (VecX(kNx) << 0.4, -0.7, 1.3).finished();
  VecX u = (VecX(kNu) << 0.9, -0.5).finished();
  SharedUpdate update = [this](const ConstVecRef& xi, const ConstVecRef&, bool) {
    shared.sin_x0 = std::sin(xi[0]);
    shared.cos_x0 = std::cos(xi[0]);
  };
};

TEST(Activation, QuadraticAndBarrierFollowTheirFormulas) {
  const VecX r = (VecX(3) << -2.0, 0.5, 3.0).finished();
  const QuadraticActivation quadratic((VecX(3) << 1.0, 2.0, 4.0).finished());
  EXPECT_DOUBLE_EQ(quadratic.value(r), 0.5 * (4.0 + 0.5 + 36.0));
  ActivationData d(3);
  quadratic.derivatives(d, r);
  EXPECT_EQ(d.Ar, (VecX(3) << -2.0, 1.0, 12.0).finished());
  EXPECT_EQ(d.Arr, (VecX(3) << 1.0, 2.0, 4.0).finished());

  // Bounds [-1, 1] on each entry, the last one-sided (r >= 0).
  const double inf = std::numeric_limits<double>::infinity();
  const QuadraticBarrierActivation barrier(VecX::Constant(3, 10.0),
                                           (VecX(3) << -1.0, -1.0, 0.0).finished(),
                                           (VecX(3) << 1.0, 1.0, inf).finished());
  EXPECT_DOUBLE_EQ(barrier.value(r), 0.5 * 10.0 * 1.0);  // only -2 is out, by 1
  barrier.derivatives(d, r);
  EXPECT_EQ(d.Ar, (VecX(3) << -10.0, 0.0, 0.0).finished());
  EXPECT_EQ(d.Arr, (VecX(3) << 10.0, 0.0, 0.0).finished());  // flat inside: no curvature
  EXPECT_THROW(QuadraticActivation(VecX::Constant(2, -1.0)), Error);
}

TEST(DerivativeCheck, PassesExactJacobiansAndCatchesWrongOnes) {
  Fixture f;
  const ToyResidual exact;
  auto data = exact.create_data(&f.shared);
  const DerivativeCheck ok = check_residual_jacobian(exact, *data, f.state, f.x, f.u, f.update);
  EXPECT_LT(ok.worst_rel(), 1e-8);

  const ToyResidual wrong(1e-3);
  auto wrong_data = wrong.create_data(&f.shared);
  const DerivativeCheck bad =
      check_residual_jacobian(wrong, *wrong_data, f.state, f.x, f.u, f.update);
  EXPECT_NEAR(bad.x.abs, 1e-3, 1e-7);
  EXPECT_LT(bad.u.abs, 1e-8);

  const TailResidual tail;
  auto tail_data = tail.create_data(nullptr);
  EXPECT_LT(check_residual_jacobian(tail, *tail_data, f.state, f.x, f.u).worst_rel(), 1e-8);
  // A dependency on a column the residual did not declare is an error of the Jacobian too.
  const TailResidual leaky(true);
  auto leaky_data = leaky.create_data(nullptr);
  EXPECT_NEAR(check_residual_jacobian(leaky, *leaky_data, f.state, f.x, f.u).x.abs, 1.0, 1e-7);

  // x1, x2 minus a target: columns [1, 3), Rx = I.
  const CoordinateResidual coordinates(kNx, kNu, 1, 1, (VecX(2) << 0.5, -0.5).finished());
  auto coordinate_data = coordinates.create_data(nullptr);
  EXPECT_LT(check_residual_jacobian(coordinates, *coordinate_data, f.state, f.x, f.u).worst_rel(),
            1e-10);
  EXPECT_EQ(coordinate_data->r, (VecX(2) << -1.2, 1.8).finished());

  const ControlResidual control(kNx, kNu);
  auto control_data = control.create_data(nullptr);
  EXPECT_LT(check_residual_jacobian(control, *control_data, f.state, f.x, f.u).worst_rel(), 1e-10);
}

// x1, x2 in [-1, 0.5] x [-2, 2] with scales 0.5 and 4 (x = (0.4, -0.7, 1.3)): rows upper, lower
// per coordinate; u1 in [-0.2, 0.3] (u = (0.9, -0.5)), which it breaks by 0.3.
TEST(BoundConstraint, RowsAreTheScaledDistancesToEachBound) {
  Fixture f;
  using B = BoundConstraint;
  const B state_bounds(kNx, kNu, B::Slice{B::Over::State, 1, 1}, (VecX(2) << -1.0, -2.0).finished(),
                       (VecX(2) << 0.5, 2.0).finished(), (VecX(2) << 0.5, 4.0).finished());
  EXPECT_EQ(state_bounds.nr(), 4);
  EXPECT_FALSE(state_bounds.uses_u());
  auto sd = state_bounds.create_data(nullptr);
  EXPECT_LT(check_residual_jacobian(state_bounds, *sd, f.state, f.x, f.u).worst_rel(), 1e-10);
  state_bounds.calc(*sd, f.x, f.u);
  const VecX expected =
      (VecX(4) << (-0.7 - 0.5) / 0.5, (-1.0 + 0.7) / 0.5, (1.3 - 2.0) / 4.0, (-2.0 - 1.3) / 4.0)
          .finished();
  EXPECT_LT((sd->r - expected).lpNorm<Eigen::Infinity>(), 1e-15);

  const B control_bounds(kNx, kNu, B::Slice{B::Over::Control, 1, 0}, VecX::Constant(1, -0.2),
                         VecX::Constant(1, 0.3), VecX::Constant(1, 0.1));
  EXPECT_TRUE(control_bounds.uses_u());
  EXPECT_EQ(control_bounds.x_columns().size, 0);
  auto cd = control_bounds.create_data(nullptr);
  EXPECT_LT(check_residual_jacobian(control_bounds, *cd, f.state, f.x, f.u).worst_rel(), 1e-10);
  control_bounds.calc(*cd, f.x, f.u);
  EXPECT_NEAR(cd->r[0], (-0.5 - 0.3) / 0.1, 1e-14);
  EXPECT_NEAR(cd->r[1], (-0.2 + 0.5) / 0.1, 1e-14);
  EXPECT_EQ(cd->Ru(0, 0), 0.0);  // u0 is not in the slice

  const VecX one = VecX::Ones(1);
  EXPECT_THROW(B(kNx, kNu, B::Slice{}, one, VecX::Zero(1), one), Error);   // lower > upper
  EXPECT_THROW(B(kNx, kNu, B::Slice{}, -one, one, VecX::Zero(1)), Error);  // scale 0
  EXPECT_THROW(B(kNx, kNu, B::Slice{}, -one, one, VecX::Ones(2)), Error);  // sizes
  EXPECT_THROW(B(kNx, kNu, B::Slice{B::Over::Control, 2, 0}, -one, one, one), Error);  // past nu
  EXPECT_THROW(B(kNx, kNu, B::Slice{B::Over::State, 0, 3}, -one, one, one), Error);    // past ndx
  const B past_nx(kNx, kNu, B::Slice{B::Over::State, 3, 0}, -one, one, one);
  auto pd = past_nx.create_data(nullptr);
  EXPECT_THROW(past_nx.calc(*pd, f.x, f.u), Error);  // x has no coordinate 3
}

CostSum toy_costs() {
  CostSum costs(kNx, kNu);
  costs.add("toy", std::make_shared<ToyResidual>(),
            std::make_shared<QuadraticActivation>((VecX(2) << 3.0, 0.5).finished()), 0.1);
  costs.add("tail", std::make_shared<TailResidual>(),
            std::make_shared<QuadraticActivation>(VecX::Constant(1, 2.0)));
  // |u_i| <= 0.6: the first control is out of bounds, the second inside.
  costs.add("control_bounds", std::make_shared<ControlResidual>(kNx, kNu),
            std::make_shared<QuadraticBarrierActivation>(
                VecX::Constant(2, 50.0), VecX::Constant(2, -0.6), VecX::Constant(2, 0.6)));
  return costs;
}

TEST(CostSum, ValuesByNameAddUpToTheSum) {
  Fixture f;
  const CostSum costs = toy_costs();
  CostSumData data = costs.create_data(&f.shared);
  f.update(f.x, f.u, false);
  const double total = costs.calc(data, f.x, f.u);
  const double toy =
      0.1 * 0.5 * (3.0 * std::pow(std::sin(0.4) * 0.9, 2) + 0.5 * std::pow(0.49 - 0.65, 2));
  const double tail = 0.5 * 2.0 * std::pow(-0.7 * 1.3 - 1.0, 2);
  const double bounds = 0.5 * 50.0 * 0.3 * 0.3;
  EXPECT_NEAR(costs.value(data, "toy"), toy, 1e-15);
  EXPECT_NEAR(costs.value(data, "tail"), tail, 1e-14);
  EXPECT_NEAR(costs.value(data, "control_bounds"), bounds, 1e-14);
  EXPECT_NEAR(total, toy + tail + bounds, 1e-14);
  EXPECT_EQ(costs.find("tail"), 1);
  EXPECT_EQ(costs.find("nothing"), -1);
  EXPECT_THROW(costs.value(data, "nothing"), Error);
}

TEST(CostSum, GradientAndGaussNewtonHessianAreTheTermsSums) {
  Fixture f;
  const CostSum costs = toy_costs();
  CostSumData data = costs.create_data(&f.shared);
  EXPECT_LT(check_cost_gradient(costs, data, f.state, f.x, f.u, f.update).worst_rel(), 1e-8);

  f.update(f.x, f.u, true);
  ActionData out(kNx, kNx, kNu);
  costs.calc_diff(data, f.x, f.u, out);
  // Dense sum over the terms of w R^T diag(A'') R on the stacked [x, u] Jacobian.
  MatX H = MatX::Zero(kNx + kNu, kNx + kNu);
  for (std::size_t i = 0; i < costs.terms().size(); ++i) {
    const CostTerm& term = costs.terms()[i];
    const CostTermData& d = data.terms[i];
    MatX R = MatX::Zero(term.residual->nr(), kNx + kNu);
    R.middleCols(term.residual->x_columns().offset, term.residual->x_columns().size) =
        d.residual->Rx;
    if (term.residual->uses_u()) R.rightCols(kNu) = d.residual->Ru;
    H += term.weight * R.transpose() * d.activation.Arr.asDiagonal() * R;
  }
  EXPECT_LT((out.Lxx - H.topLeftCorner(kNx, kNx)).norm(), 1e-13);
  EXPECT_LT((out.Luu - H.bottomRightCorner(kNu, kNu)).norm(), 1e-13);
  EXPECT_LT((out.Lxu - H.topRightCorner(kNx, kNu)).norm(), 1e-13);
  EXPECT_GT(out.Lxu.norm(), 0.1);  // the cross term is not trivially zero
}

TEST(CostSum, RefusesTermsThatDoNotFit) {
  CostSum costs = toy_costs();
  auto quadratic = std::make_shared<QuadraticActivation>(VecX::Ones(2));
  EXPECT_THROW(costs.add("toy", std::make_shared<ToyResidual>(), quadratic), Error);  // name taken
  EXPECT_THROW(costs.add("small", std::make_shared<ControlResidual>(kNx, 1), quadratic), Error);
  EXPECT_THROW(costs.add("short", std::make_shared<TailResidual>(), quadratic), Error);
  EXPECT_THROW(costs.add("negative", std::make_shared<ToyResidual>(), quadratic, -1.0), Error);
}

TEST(ConstraintSet, StacksItsTermsByNameInTheirDeclaredColumns) {
  Fixture f;
  ConstraintSet set(kNx, kNu, 0.25);
  set.add("toy", std::make_shared<ToyResidual>(), ConstraintKind::Equality);
  set.add("tail", std::make_shared<TailResidual>(), ConstraintKind::Inequality);
  ASSERT_EQ(set.size(), 3);
  ASSERT_EQ(set.groups().size(), 2u);
  EXPECT_EQ(set.groups()[1].name, "tail");
  EXPECT_EQ(set.groups()[1].offset, 2);
  EXPECT_EQ(set.find("tail"), 1);
  EXPECT_EQ(set.multipliers().lambda.size(), 3);
  ConstraintSetData data = set.create_data(&f.shared);
  f.update(f.x, f.u, true);
  set.calc_diff(data, f.x, f.u);
  // Equality rows as they are, the inequality tightened by the margin.
  const double s0 = std::sin(0.4);
  EXPECT_NEAR(data.g[0], s0 * 0.9, 1e-15);
  EXPECT_NEAR(data.g[1], 0.49 + 1.3 * -0.5, 1e-15);
  EXPECT_NEAR(data.g[2], -0.7 * 1.3 - 1.0 + 0.25, 1e-15);
  // The tail's row has zeros outside its columns [1, 3) and no u columns.
  EXPECT_EQ(data.Gx(2, 0), 0.0);
  EXPECT_NEAR(data.Gx(2, 1), 1.3, 1e-15);
  EXPECT_NEAR(data.Gx(2, 2), -0.7, 1e-15);
  EXPECT_EQ(data.Gu.row(2).norm(), 0.0);
  const DerivativeCheck check = check_constraint_jacobian(set, data, f.state, f.x, f.u, f.update);
  EXPECT_LT(check.worst_rel(), 1e-8);
  // The penalty and the multiplier update are constraint_penalty.hpp's on the stacked rows.
  ConstraintMultipliers& mu = set.multipliers();
  mu.lambda << 0.5, -1.0, 2.0;
  mu.penalty = 3.0;
  EXPECT_EQ(set.penalty_value(data), penalty_value(data.g, set.row_kinds(), mu));
  ActionData out(kNx, kNx, kNu), ref(kNx, kNx, kNu);
  for (ActionData* a : {&out, &ref}) {
    a->Lx.setZero();
    a->Lu.setZero();
    a->Lxx.setZero();
    a->Luu.setZero();
    a->Lxu.setZero();
  }
  set.add_penalty_derivatives(data, out);
  add_penalty_derivatives(data.g, data.Gx, data.Gu, set.row_kinds(), mu, ref);
  EXPECT_EQ((out.Lx - ref.Lx).norm(), 0.0);
  EXPECT_EQ((out.Lxu - ref.Lxu).norm(), 0.0);
  const std::vector<double> v = set.violations(data);
  EXPECT_NEAR(v[0], std::max(std::abs(data.g[0]), std::abs(data.g[1])), 1e-15);
  EXPECT_EQ(v[1], std::max(0.0, data.g[2]));
  const VecX g = data.g;
  set.update_multipliers(data);
  EXPECT_NEAR(mu.lambda[0], 0.5 + 3.0 * g[0], 1e-15);
  EXPECT_NEAR(mu.lambda[2], std::max(0.0, 2.0 + 3.0 * g[2]), 1e-15);
  // calc alone gives the same rows.
  const VecX from_diff = data.g;
  set.calc(data, f.x, f.u);
  EXPECT_EQ((data.g - from_diff).norm(), 0.0);
}

TEST(ConstraintSet, CheckerCatchesAWrongEntryAndAnUndeclaredColumn) {
  Fixture f;
  ConstraintSet wrong(kNx, kNu);
  wrong.add("toy", std::make_shared<ToyResidual>(1e-3), ConstraintKind::Inequality);
  ConstraintSetData d1 = wrong.create_data(&f.shared);
  EXPECT_GT(check_constraint_jacobian(wrong, d1, f.state, f.x, f.u, f.update).x.abs, 5e-4);
  ConstraintSet undeclared(kNx, kNu);
  undeclared.add("tail", std::make_shared<TailResidual>(true), ConstraintKind::Equality);
  ConstraintSetData d2 = undeclared.create_data(&f.shared);
  EXPECT_GT(check_constraint_jacobian(undeclared, d2, f.state, f.x, f.u, f.update).x.abs, 0.5);
}

TEST(ConstraintSet, RefusesTermsThatDoNotFit) {
  ConstraintSet set(kNx, kNu);
  set.add("toy", std::make_shared<ToyResidual>(), ConstraintKind::Equality);
  EXPECT_THROW(set.add("toy", std::make_shared<TailResidual>(), ConstraintKind::Equality), Error);
  EXPECT_THROW(set.add("none", nullptr, ConstraintKind::Equality), Error);
  class Empty final : public Residual {
   public:
    Empty() : Residual(0, kNx, kNu, {0, 0}, false) {}
    void calc(ResidualData&, const ConstVecRef&, const ConstVecRef&) const override {}
    void calc_diff(ResidualData&, const ConstVecRef&, const ConstVecRef&) const override {}
  };
  EXPECT_THROW(set.add("empty", std::make_shared<Empty>(), ConstraintKind::Equality), Error);
  class Wide final : public Residual {
   public:
    Wide() : Residual(1, kNx + 1, kNu, {0, 1}, false) {}
    void calc(ResidualData&, const ConstVecRef&, const ConstVecRef&) const override {}
    void calc_diff(ResidualData&, const ConstVecRef&, const ConstVecRef&) const override {}
  };
  EXPECT_THROW(set.add("wide", std::make_shared<Wide>(), ConstraintKind::Equality), Error);
  EXPECT_EQ(set.size(), 2);
}

}  // namespace
}  // namespace mato::ocp
