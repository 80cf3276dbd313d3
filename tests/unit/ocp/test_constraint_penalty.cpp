// The Powell-Hestenes-Rockafellar arithmetic of constraint rows (constraint_penalty.hpp) against
// its formulas: value per kind, gradient against central differences of the value through rows
// linear in (x, u), the inactive inequality flat, the multiplier update and the violations.
#include <array>
#include <vector>

#include <gtest/gtest.h>

#include "mato/ocp/constraint_penalty.hpp"

namespace mato::ocp {
namespace {

// Three rows g = Gx x + Gu u - c of each kind, over x in R^2 and u in R^1.
struct Rows {
  MatX Gx = (MatX(4, 2) << 1.0, 2.0, -1.0, 0.5, 0.3, -0.7, 2.0, 1.0).finished();
  MatX Gu = (MatX(4, 1) << 0.5, -1.0, 2.0, 0.0).finished();
  VecX c = (VecX(4) << 0.2, -0.1, 0.4, 3.0).finished();
  std::array<ConstraintKind, 4> kinds{ConstraintKind::Equality, ConstraintKind::Inequality,
                                      ConstraintKind::Proximal, ConstraintKind::Inequality};
  VecX g(const VecX& x, const VecX& u) const { return Gx * x + Gu * u - c; }
};

ConstraintMultipliers multipliers() {
  ConstraintMultipliers mu;
  mu.lambda = (VecX(4) << -0.3, 8.0, 0.0, 0.0).finished();
  mu.penalty = 10.0;
  mu.proximal_penalty = 4.0;
  return mu;
}

TEST(ConstraintPenalty, ValueFollowsEachKindsFormula) {
  const ConstraintMultipliers mu = multipliers();
  const std::array<ConstraintKind, 3> kinds{ConstraintKind::Equality, ConstraintKind::Inequality,
                                            ConstraintKind::Proximal};
  const VecX g = (VecX(3) << 0.2, 0.05, -0.5).finished();
  const double s = std::max(0.0, 8.0 + 10.0 * 0.05);
  const double expected = (-0.3 * 0.2 + 5.0 * 0.04) + (s * s - 64.0) / 20.0 + 2.0 * 0.25;
  ConstraintMultipliers three = mu;
  three.lambda = mu.lambda.head(3);
  EXPECT_NEAR(penalty_value(g, kinds, three), expected, 1e-15);
}

TEST(ConstraintPenalty, GradientMatchesFiniteDifferencesAndInactiveRowsAreFlat) {
  const Rows rows;
  const ConstraintMultipliers mu = multipliers();
  const VecX x = (VecX(2) << 0.3, -0.2).finished();
  const VecX u = (VecX(1) << 0.4).finished();
  // The inequality row 1 is active, row 3 sits far inside its bound: it contributes nothing.
  ASSERT_GT(mu.lambda[1] + mu.penalty * rows.g(x, u)[1], 0.0);
  ASSERT_LT(mu.lambda[3] + mu.penalty * rows.g(x, u)[3], 0.0);
  ActionData out(2, 2, 1);
  out.Lx.setZero();
  out.Lu.setZero();
  out.Lxx.setZero();
  out.Luu.setZero();
  out.Lxu.setZero();
  add_penalty_derivatives(rows.g(x, u), rows.Gx, rows.Gu, rows.kinds, mu, out);
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    VecX xp = x, xm = x, up = u, um = u;
    if (i < 2) {
      xp[i] += h;
      xm[i] -= h;
    } else {
      up[0] += h;
      um[0] -= h;
    }
    const double fd = (penalty_value(rows.g(xp, up), rows.kinds, mu) -
                       penalty_value(rows.g(xm, um), rows.kinds, mu)) /
                      (2.0 * h);
    EXPECT_NEAR(i < 2 ? out.Lx[i] : out.Lu[0], fd, 1e-7) << "coordinate " << i;
  }
  // Gauss-Newton: rho G^T G over the three active rows (proximal with its own penalty).
  const VecX r = (VecX(4) << 10.0, 10.0, 4.0, 0.0).finished();
  EXPECT_LT((out.Lxx - rows.Gx.transpose() * r.asDiagonal() * rows.Gx).norm(), 1e-12);
  EXPECT_LT((out.Lxu - rows.Gx.transpose() * r.asDiagonal() * rows.Gu).norm(), 1e-12);
}

TEST(ConstraintPenalty, MultiplierUpdateAndViolations) {
  const Rows rows;
  ConstraintMultipliers mu = multipliers();
  const VecX g = (VecX(4) << 0.1, -0.2, 0.3, 0.05).finished();
  update_multipliers(g, rows.kinds, mu);
  EXPECT_DOUBLE_EQ(mu.lambda[0], -0.3 + 1.0);  // equality: lambda + rho g
  EXPECT_DOUBLE_EQ(mu.lambda[1], 6.0);         // inequality: lambda + rho g
  EXPECT_DOUBLE_EQ(mu.lambda[2], 0.0);         // proximal: none
  EXPECT_DOUBLE_EQ(mu.lambda[3], 0.5);
  update_multipliers(-g, rows.kinds, mu);
  EXPECT_DOUBLE_EQ(mu.lambda[3], 0.0);  // an inequality's multiplier projected on >= 0
  const std::vector<ConstraintGroup> groups{{"goal", ConstraintKind::Equality, 0, 1},
                                            {"bounds", ConstraintKind::Inequality, 1, 1},
                                            {"anchor", ConstraintKind::Proximal, 2, 1},
                                            {"limit", ConstraintKind::Inequality, 3, 1}};
  const std::vector<double> v = group_violations(-g, groups);
  ASSERT_EQ(v.size(), 4u);
  EXPECT_DOUBLE_EQ(v[0], 0.1);  // |g|
  EXPECT_DOUBLE_EQ(v[1], 0.2);  // max(0, g)
  EXPECT_DOUBLE_EQ(v[2], 0.3);
  EXPECT_DOUBLE_EQ(v[3], 0.0);
}

}  // namespace
}  // namespace mato::ocp
