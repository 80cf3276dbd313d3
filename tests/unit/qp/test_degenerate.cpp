// Degenerate problems: duplicated and nearly duplicated rows, vertices with more active
// constraints than variables, zero-width bounds, zero rows, everything fixed.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "ipopt_qp.hpp"
#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// p with every row appended `copies` more times, copy c scaled by 1 + c / 2 (bounds scaled
// alike, so the feasible set is unchanged) and perturbed by `noise` (relative) if nonzero.
Problem with_duplicated_rows(const Problem& p, int copies, double noise) {
  const int n = p.num_variables(), m = p.num_constraints();
  Problem d(n, m * (copies + 1));
  d.P = p.P;
  d.q = p.q;
  d.x_min = p.x_min;
  d.x_max = p.x_max;
  for (int c = 0; c <= copies; ++c) {
    const double scale = 1.0 + 0.5 * c;
    d.C.middleRows(c * m, m) = scale * p.C;
    d.l.segment(c * m, m) = scale * p.l;
    d.u.segment(c * m, m) = scale * p.u;
    if (c > 0 && noise > 0.0) {
      d.C.middleRows(c * m, m) += noise * scale * MatX::Random(m, n).cwiseProduct(p.C);
    }
  }
  return d;
}

double worst_relative_violation(const Problem& p, const VecX& x) {
  double worst = 0.0;
  const VecX cx = p.C * x;
  for (int i = 0; i < p.num_constraints(); ++i) {
    const double norm = p.C.row(i).norm();
    if (cx[i] < p.l[i])
      worst = std::max(worst, (p.l[i] - cx[i]) / std::max(norm, std::abs(p.l[i])));
    if (cx[i] > p.u[i])
      worst = std::max(worst, (cx[i] - p.u[i]) / std::max(norm, std::abs(p.u[i])));
  }
  for (int j = 0; j < p.num_variables(); ++j) {
    if (x[j] < p.x_min[j])
      worst = std::max(worst, (p.x_min[j] - x[j]) / std::max(1.0, std::abs(p.x_min[j])));
    if (x[j] > p.x_max[j])
      worst = std::max(worst, (x[j] - p.x_max[j]) / std::max(1.0, std::abs(p.x_max[j])));
  }
  return worst;
}

TEST(QpDegenerate, DuplicatedRowsChangeNothing) {
  Rng rng(81);
  RandomQpShape shape;
  shape.n = 20;
  shape.m = 30;
  shape.equality_fraction = 0.1;
  for (int k = 0; k < 30; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    const Result base = solve_fresh(p);
    ASSERT_EQ(base.status, Status::Solved);
    const Problem d = with_duplicated_rows(p, 2, 0.0);
    const Result r = solve_fresh(d);
    ASSERT_EQ(r.status, Status::Solved) << "#" << k << ": " << describe(r);
    EXPECT_LT(relative_difference(r.x, base.x), 1e-10) << "#" << k;
    EXPECT_NEAR(r.objective, base.objective, 1e-10 * (1.0 + std::abs(base.objective)));
    EXPECT_LT(scaled_kkt_error(d, r), 1e-12) << "#" << k;
  }
}

TEST(QpDegenerate, NearlyDuplicatedRowsStayAccurate) {
  Rng rng(82);
  RandomQpShape shape;
  shape.n = 15;
  shape.m = 25;
  shape.equality_fraction = 0.0;
  for (int k = 0; k < 30; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    const Problem d = with_duplicated_rows(p, 1, 1e-9);
    const Result r = solve_fresh(d);
    ASSERT_EQ(r.status, Status::Solved) << "#" << k << ": " << describe(r);
    const IpoptOutcome ip = solve_with_ipopt(d);
    ASSERT_EQ(ip.verdict, IpoptOutcome::Verdict::Solved);
    EXPECT_LT(std::abs(r.objective - ip.objective), 1e-8 * (1.0 + std::abs(ip.objective)))
        << "#" << k;
    // The stopping rule: each row within feasibility_tolerance * max(norm, |bound|).
    EXPECT_LT(worst_relative_violation(d, r.x), Settings{}.feasibility_tolerance) << "#" << k;
  }
}

// x* is optimal by construction: q = -P x* - sum of nonnegative combinations of the normals
// of 2n rows that are all active at x* (twice as many as a vertex needs).
TEST(QpDegenerate, OverdeterminedVertex) {
  Rng rng(83);
  std::uniform_real_distribution<double> weight(0.1, 0.9);
  for (int k = 0; k < 40; ++k) {
    const int n = 3 + k % 12, active = 2 * n, inactive = n;
    Problem p(n, active + inactive);
    p.P = random_spd(rng, n, 2.0);
    const VecX x_star = VecX::Random(n);
    p.C = MatX::Random(active + inactive, n);
    VecX y = VecX::Zero(active + inactive);
    for (int i = 0; i < active; ++i) {
      const double value = p.C.row(i).dot(x_star);
      if (i % 2 == 0) {  // active at the upper bound: y > 0
        p.u[i] = value;
        y[i] = weight(rng);
      } else {  // at the lower bound: y < 0
        p.l[i] = value;
        y[i] = -weight(rng);
      }
    }
    for (int i = active; i < active + inactive; ++i) {
      const double value = p.C.row(i).dot(x_star);
      p.l[i] = value - 1.0;
      p.u[i] = value + 1.0;
    }
    p.q = -p.P * x_star - p.C.transpose() * y;  // stationarity at x* with these multipliers
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::Solved) << "#" << k << ": " << describe(r);
    EXPECT_LT(relative_difference(r.x, x_star), 1e-10) << "#" << k;
    EXPECT_LT(scaled_kkt_error(p, r), 1e-12) << "#" << k;
    EXPECT_LE(r.active.count(), n) << "an independent subset suffices";
  }
}

TEST(QpDegenerate, ZeroWidthBoundsByHand) {
  // min 1/2 |x|^2 - (1,1,1)'x  s.t.  x0 + x1 + x2 <= 2,  x1 = 1.5 (x_min = x_max).
  // Substituting x1: x0 + x2 <= 0.5 binds, x0 = x2 = 0.25, y = 0.75, z1 = -(x1 - 1 + y) = -1.25.
  Problem p(3, 1);
  p.P.setIdentity();
  p.q.setConstant(-1.0);
  p.C << 1.0, 1.0, 1.0;
  p.u[0] = 2.0;
  p.x_min[1] = p.x_max[1] = 1.5;
  const Result r = solve_fresh(p);
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_NEAR(r.x[0], 0.25, 1e-14);
  EXPECT_NEAR(r.x[1], 1.5, 0.0);
  EXPECT_NEAR(r.x[2], 0.25, 1e-14);
  EXPECT_NEAR(r.y[0], 0.75, 1e-14);
  EXPECT_NEAR(r.z[1], -1.25, 1e-14);
  EXPECT_NEAR(r.objective, 0.5 * (0.0625 * 2 + 2.25) - 2.0, 1e-14);
  EXPECT_EQ(r.active.vars[1], Side::Equality);
  EXPECT_EQ(r.active.rows[0], Side::Upper);
}

TEST(QpDegenerate, ZeroRowsAreIgnoredOrInfeasible) {
  Rng rng(84);
  RandomQpShape shape;
  shape.n = 10;
  shape.m = 12;
  const Problem p = random_feasible_qp(rng, shape);
  const Result base = solve_fresh(p);
  Problem z = p;
  z.C.row(3).setZero();
  z.l[3] = -1.0;
  z.u[3] = 0.0;
  z.C.row(5).setZero();
  z.l[5] = z.u[5] = 0.0;
  Problem reference = z;
  reference.l[3] = reference.l[5] = -kInf;  // what a zero row that holds amounts to
  reference.u[3] = reference.u[5] = kInf;
  const Result r = solve_fresh(z), expected = solve_fresh(reference);
  ASSERT_EQ(base.status, Status::Solved);
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_LT(relative_difference(r.x, expected.x), 1e-12);
  EXPECT_EQ(r.y[3], 0.0);
  z.l[3] = 1e-3;  // 0 >= 1e-3 is false
  z.u[3] = 1.0;
  const Result infeasible = solve_fresh(z);
  ASSERT_EQ(infeasible.status, Status::PrimalInfeasible);
  const FarkasCheck f = farkas_check(z, infeasible.y, infeasible.z);
  EXPECT_LT(f.stationarity, 1e-14);
  EXPECT_LT(f.support, 0.0);
}

TEST(QpDegenerate, EverythingFixed) {
  Problem p(4, 2);
  p.P = 2.0 * MatX::Identity(4, 4);
  p.q << 1, 2, 3, 4;
  p.x_min << 1, -1, 0.5, 0;
  p.x_max = p.x_min;
  p.C << 1, 1, 1, 1, 1, -1, 0, 0;
  p.l << 0, 1.5;
  p.u << 1, 3;
  const Result r = solve_fresh(p);
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_EQ(r.x, p.x_min);
  EXPECT_LT(kkt_residuals(p, r.x, r.y, r.z).stationarity, 1e-14);
  EXPECT_EQ(r.iterations, 0);
  p.l[1] = 2.5;  // x0 - x1 = 2 < 2.5
  EXPECT_EQ(solve_fresh(p).status, Status::PrimalInfeasible);
}

TEST(QpDegenerate, TwoSidedRowActiveOnBothSidesAcrossSolves) {
  // Equal bounds reached from a two-sided row with l < u that collapses: l = u - 1e-15.
  Problem p(2, 1);
  p.P.setIdentity();
  p.q << -3.0, -3.0;
  p.C << 1.0, 1.0;
  p.u[0] = 1.0;
  p.l[0] = 1.0 - 1e-15;
  const Result r = solve_fresh(p);
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_NEAR(r.x[0], 0.5, 1e-14);
  EXPECT_NEAR(r.y[0], 2.5, 1e-13);
  EXPECT_EQ(r.active.rows[0], Side::Upper);
}

TEST(QpDegenerate, IterationLimitIsReported) {
  Rng rng(85);
  RandomQpShape shape;
  shape.n = 20;
  shape.m = 40;
  const Problem p = random_feasible_qp(rng, shape);
  Settings settings;
  settings.max_iterations = 2;
  const Result r = solve_fresh(p, settings);
  EXPECT_EQ(r.status, Status::IterationLimit);
  EXPECT_EQ(r.iterations, 2);
  EXPECT_TRUE(std::isnan(r.objective));
}

}  // namespace
}  // namespace mato::qp::testing
