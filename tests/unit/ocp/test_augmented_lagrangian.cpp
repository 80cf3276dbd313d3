// The augmented-Lagrangian loop on robot-free problems whose KKT point is known in closed form:
// a scalar integrator x' = x + u from x0 = 0 over T nodes with cost sum u_t^2 / 2, constrained
//  * at the terminal node by x_T = 1 (equality): u_t = 1 / T, multiplier -1 / T;
//  * on every control by u_t <= b (inequality), with a terminal pull w (x_T - 3)^2 / 2:
//    unconstrained u_t = 3 w / (1 + T w); when that exceeds b, u_t = b and every multiplier is
//    w (3 - T b) - b (stationarity u_t + mu_t - w (3 - x_T) = 0).
#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "mato/ocp/augmented_lagrangian.hpp"

namespace mato::ocp {
namespace {

// One node with at most one row g, linear in (x, u): g = gx x + gu u - offset.
struct Row {
  ConstraintKind kind = ConstraintKind::Equality;
  double gx = 0.0, gu = 0.0, offset = 0.0;
};

struct RowData final : ActionData {
  explicit RowData(int nu) : ActionData(1, 1, nu) {}
  double g = 0.0;
};

class IntegratorNode final : public ActionModel, public NodeConstraints {
 public:
  // Running node (nu = 1) with cost u^2 / 2, or terminal node with cost w (x - target)^2 / 2.
  IntegratorNode(bool terminal, std::optional<Row> row, double w = 0.0, double target = 0.0)
      : ActionModel(std::make_shared<VectorState>(1), terminal ? 0 : 1), row_(row), w_(w),
        target_(target) {
    multipliers_.lambda = VecX::Zero(row ? 1 : 0);
    groups_.push_back({row && row->kind == ConstraintKind::Inequality ? "bound" : "goal",
                       row ? row->kind : ConstraintKind::Equality, 0, row ? 1 : 0});
  }

  bool constrained() const { return row_.has_value(); }

  std::unique_ptr<ActionData> create_data() const override {
    return std::make_unique<RowData>(nu());
  }
  void calc(ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override {
    auto& d = static_cast<RowData&>(data);
    const double uu = nu() > 0 ? u[0] : 0.0;
    d.xnext[0] = x[0] + uu;
    d.cost = 0.5 * uu * uu + 0.5 * w_ * (x[0] - target_) * (x[0] - target_);
    if (!row_) return;
    d.g = row_->gx * x[0] + row_->gu * uu - row_->offset;
    d.cost += penalty(d.g);
  }
  void calc_diff(ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override {
    auto& d = static_cast<RowData&>(data);
    const double uu = nu() > 0 ? u[0] : 0.0;
    d.Fx(0, 0) = 1.0;
    if (nu() > 0) {
      d.Fu(0, 0) = 1.0;
      d.Lu[0] = uu;
      d.Luu(0, 0) = 1.0;
    }
    d.Lx[0] = w_ * (x[0] - target_);
    d.Lxx(0, 0) = w_;
    if (!row_) return;
    // d(penalty)/dg = s, d2/dg2 = rho where the term is active.
    const double l = multipliers_.lambda[0], rho = multipliers_.penalty;
    const double s =
        row_->kind == ConstraintKind::Equality ? l + rho * d.g : std::max(0.0, l + rho * d.g);
    const double curvature = s == 0.0 && row_->kind == ConstraintKind::Inequality ? 0.0 : rho;
    d.Lx[0] += s * row_->gx;
    d.Lxx(0, 0) += curvature * row_->gx * row_->gx;
    if (nu() > 0) {
      d.Lu[0] += s * row_->gu;
      d.Luu(0, 0) += curvature * row_->gu * row_->gu;
      d.Lxu(0, 0) = curvature * row_->gx * row_->gu;
    }
  }
  std::string name() const override { return nu() > 0 ? "integrator" : "integrator terminal"; }

  int size() const override { return row_ ? 1 : 0; }
  const std::vector<ConstraintGroup>& groups() const override { return groups_; }
  ConstraintMultipliers& multipliers() const override { return multipliers_; }
  std::vector<double> violations(const ActionData& data) const override {
    const double g = static_cast<const RowData&>(data).g;
    return {row_->kind == ConstraintKind::Inequality ? std::max(0.0, g) : std::abs(g)};
  }
  void update_multipliers(const ActionData& data) const override {
    const double next =
        multipliers_.lambda[0] + multipliers_.penalty * static_cast<const RowData&>(data).g;
    multipliers_.lambda[0] = row_->kind == ConstraintKind::Inequality ? std::max(0.0, next) : next;
  }

 private:
  // The Powell-Hestenes-Rockafellar term of the row (node_constraints.hpp).
  double penalty(double g) const {
    const double l = multipliers_.lambda[0], rho = multipliers_.penalty;
    if (row_->kind == ConstraintKind::Equality) return l * g + 0.5 * rho * g * g;
    const double s = std::max(0.0, l + rho * g);
    return (s * s - l * l) / (2.0 * rho);
  }

  std::optional<Row> row_;
  double w_, target_;
  std::vector<ConstraintGroup> groups_;
  mutable ConstraintMultipliers multipliers_;
};

class IntegratorProblem final : public ConstrainedProblem {
 public:
  IntegratorProblem(std::vector<std::shared_ptr<const IntegratorNode>> running,
                    std::shared_ptr<const IntegratorNode> terminal)
      : nodes_(running) {
    nodes_.push_back(terminal);
    problem_ = std::make_unique<ShootingProblem>(
        VecX::Zero(1), std::vector<ModelPtr>(running.begin(), running.end()), terminal);
  }
  const ShootingProblem& problem() const override { return *problem_; }
  const NodeConstraints* constraints(int node) const override {
    const auto& n = nodes_.at(static_cast<std::size_t>(node));
    return n->constrained() ? n.get() : nullptr;
  }

 private:
  std::vector<std::shared_ptr<const IntegratorNode>> nodes_;
  std::unique_ptr<ShootingProblem> problem_;
};

constexpr int kHorizon = 4;

IntegratorProblem terminal_goal_problem() {
  std::vector<std::shared_ptr<const IntegratorNode>> running;
  for (int t = 0; t < kHorizon; ++t) {
    running.push_back(std::make_shared<IntegratorNode>(false, std::nullopt));
  }
  const Row goal{ConstraintKind::Equality, 1.0, 0.0, 1.0};  // x_T - 1 = 0
  return {running, std::make_shared<IntegratorNode>(true, goal)};
}

// u_t <= bound on every running node, terminal pull w (x_T - 3)^2 / 2.
IntegratorProblem bounded_control_problem(double bound, double w) {
  std::vector<std::shared_ptr<const IntegratorNode>> running;
  for (int t = 0; t < kHorizon; ++t) {
    running.push_back(
        std::make_shared<IntegratorNode>(false, Row{ConstraintKind::Inequality, 0.0, 1.0, bound}));
  }
  return {running, std::make_shared<IntegratorNode>(true, std::nullopt, w, 3.0)};
}

AugmentedLagrangianOptions tight() {
  AugmentedLagrangianOptions o;
  o.tolerance = 1e-9;
  o.max_outer_iterations = 30;
  o.initial_penalty = 10.0;
  return o;
}

FddpOptions fddp() {
  FddpOptions o;
  o.max_iterations = 500;
  o.stop_tolerance = 1e-14;
  return o;
}

TEST(AugmentedLagrangian, TerminalEqualityReachesItsKktPoint) {
  IntegratorProblem problem = terminal_goal_problem();
  SerialExecutor serial;
  ConstraintReport report;
  const SolveResult r = solve_augmented_lagrangian(problem, {}, fddp(), tight(), serial, &report);
  ASSERT_TRUE(report.satisfied) << r.message << ", violation " << report.violation;
  for (int t = 0; t < kHorizon; ++t) EXPECT_NEAR(r.us[t][0], 1.0 / kHorizon, 1e-8) << t;
  EXPECT_NEAR(r.xs[kHorizon][0], 1.0, 1e-8);
  ASSERT_EQ(report.multipliers.size(), static_cast<std::size_t>(kHorizon + 1));
  EXPECT_NEAR(report.multipliers[kHorizon][0], -1.0 / kHorizon, 1e-6);
  ASSERT_EQ(report.groups.size(), 1u);
  EXPECT_EQ(report.groups[0].name, "goal");
  EXPECT_EQ(report.groups[0].node, kHorizon);
}

TEST(AugmentedLagrangian, ActiveControlBoundReachesItsKktPoint) {
  const double bound = 0.5, w = 10.0;
  ASSERT_GT(3.0 * w / (1.0 + kHorizon * w), bound);  // the bound is active
  IntegratorProblem problem = bounded_control_problem(bound, w);
  SerialExecutor serial;
  ConstraintReport report;
  const SolveResult r = solve_augmented_lagrangian(problem, {}, fddp(), tight(), serial, &report);
  ASSERT_TRUE(report.satisfied) << r.message << ", violation " << report.violation;
  const double mu = w * (3.0 - kHorizon * bound) - bound;
  for (int t = 0; t < kHorizon; ++t) {
    EXPECT_NEAR(r.us[t][0], bound, 1e-8) << t;
    EXPECT_NEAR(report.multipliers[t][0], mu, 1e-5) << t;
  }
  EXPECT_EQ(report.multipliers[kHorizon].size(), 0);
}

TEST(AugmentedLagrangian, InactiveControlBoundLeavesTheUnconstrainedSolution) {
  const double bound = 2.0, w = 10.0;
  IntegratorProblem problem = bounded_control_problem(bound, w);
  SerialExecutor serial;
  ConstraintReport report;
  const SolveResult r = solve_augmented_lagrangian(problem, {}, fddp(), tight(), serial, &report);
  ASSERT_TRUE(report.satisfied) << r.message;
  EXPECT_EQ(report.log.size(), 1u);  // nothing to update after the first solve
  for (int t = 0; t < kHorizon; ++t) {
    EXPECT_NEAR(r.us[t][0], 3.0 * w / (1.0 + kHorizon * w), 1e-8) << t;
    EXPECT_EQ(report.multipliers[t][0], 0.0) << t;
  }
}

TEST(AugmentedLagrangian, ViolationsNameTheWorstNodeOfEachGroup) {
  IntegratorProblem problem = bounded_control_problem(0.5, 10.0);
  const std::vector<VecX> us = {VecX::Constant(1, 0.25), VecX::Constant(1, 1.5),
                                VecX::Constant(1, 0.75), VecX::Constant(1, 0.0)};
  std::vector<VecX> xs(kHorizon + 1, VecX::Zero(1));
  const ConstraintReport report = constraint_violations(problem, xs, us);
  ASSERT_EQ(report.groups.size(), 1u);
  EXPECT_EQ(report.groups[0].name, "bound");
  EXPECT_DOUBLE_EQ(report.groups[0].worst, 1.0);
  EXPECT_EQ(report.groups[0].node, 1);
  EXPECT_DOUBLE_EQ(report.violation, 1.0);
}

TEST(AugmentedLagrangian, StartsFromTheMultipliersOfAPreviousSolve) {
  IntegratorProblem problem = terminal_goal_problem();
  SerialExecutor serial;
  ConstraintReport first;
  const SolveResult r = solve_augmented_lagrangian(problem, {}, fddp(), tight(), serial, &first);
  ASSERT_TRUE(first.satisfied);
  IntegratorProblem again = terminal_goal_problem();
  ConstraintReport second;
  const InitialGuess start{r.xs, r.us, first.multipliers, first.penalty};
  solve_augmented_lagrangian(again, start, fddp(), tight(), serial, &second);
  EXPECT_TRUE(second.satisfied);
  EXPECT_LT(second.log.size(), first.log.size());
  EXPECT_NEAR(second.multipliers[kHorizon][0], -1.0 / kHorizon, 1e-6);
}

}  // namespace
}  // namespace mato::ocp
