// Semidefinite Hessians (LPs included): regularized factorization plus proximal-point
// iterations must reach the true optimum, and unbounded problems must be reported.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>

#include "ipopt_qp.hpp"
#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Rank-deficient P = B B' (rank r, r = 0 gives an LP) with every variable boxed.
Problem random_semidefinite_qp(Rng& rng, int n, int m, int rank) {
  RandomQpShape shape;
  shape.n = n;
  shape.m = m;
  shape.bounded_fraction = 0.0;
  Problem p = random_feasible_qp(rng, shape);
  const MatX b = MatX::Random(n, rank);
  p.P = b * b.transpose();
  p.x_min.setConstant(-3.0);
  p.x_max.setConstant(3.0);
  return p;
}

TEST(QpSemidefinite, MatchesIpoptObjective) {
  Rng rng(91);
  double worst = 0.0;
  int count = 0;
  for (int k = 0; k < 60; ++k) {
    const int n = 4 + k % 16, rank = k % 3 == 0 ? 0 : n / 2;
    const Problem p = random_semidefinite_qp(rng, n, n, rank);
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::Solved) << "#" << k << ": " << describe(r);
    EXPECT_GT(r.regularization, 0.0);
    const IpoptOutcome ip = solve_with_ipopt(p);
    ASSERT_EQ(ip.verdict, IpoptOutcome::Verdict::Solved);
    const double error =
        std::abs(r.objective - ip.objective) / std::max(1.0, std::abs(ip.objective));
    EXPECT_LT(error, 1e-8) << "#" << k << " rank " << rank;
    // The solution may not be unique; optimality is checked through the KKT conditions.
    EXPECT_LT(scaled_kkt_error(p, r), 1e-8) << "#" << k;
    worst = std::max(worst, error);
    ++count;
  }
  std::printf("[ qp semidefinite ] %d problems (LPs and rank n/2): objective vs Ipopt %.1e\n",
              count, worst);
}

TEST(QpSemidefinite, FreeDirectionWithoutGradient) {
  // min 1/2 x0^2 + x0 with x1 free and absent from the objective: x0 = -1, x1 anything
  // (the proximal iterations started at 0 keep x1 = 0).
  Problem p(2, 0);
  p.P(0, 0) = 1.0;
  p.q << 1.0, 0.0;
  const Result r = solve_fresh(p);
  ASSERT_EQ(r.status, Status::Solved) << describe(r);
  EXPECT_NEAR(r.x[0], -1.0, 1e-9);
  EXPECT_NEAR(r.x[1], 0.0, 1e-9);
  EXPECT_NEAR(r.objective, -0.5, 1e-12);
}

TEST(QpSemidefinite, UnboundedLinearProgram) {
  // min -x0 - x1  s.t.  x0 - x1 <= 1, x0 >= 0, x1 >= 0: the ray (1, 1) is feasible and descends.
  Problem p(2, 1);
  p.q << -1.0, -1.0;
  p.C << 1.0, -1.0;
  p.u[0] = 1.0;
  p.x_min.setZero();
  const Result r = solve_fresh(p);
  ASSERT_EQ(r.status, Status::DualInfeasible) << describe(r);
  const VecX& d = r.x;  // the ray
  EXPECT_LT(p.q.dot(d), 0.0);
  EXPECT_LE((p.C * d)[0], 1e-9 * d.norm());
  EXPECT_GE(d.minCoeff(), -1e-9 * d.norm());
  EXPECT_EQ(r.objective, -kInf);
}

TEST(QpSemidefinite, UnboundedAlongNullSpaceOfP) {
  Rng rng(92);
  for (int k = 0; k < 10; ++k) {
    const int n = 6;
    Problem p(n, 2);
    const MatX b = MatX::Random(n, n - 1);
    p.P = b * b.transpose();  // null space of dimension 1
    const VecX null = Eigen::FullPivLU<MatX>(p.P).kernel().col(0).normalized();
    p.q = VecX::Random(n) - 2.0 * null;  // descends along +null
    if (p.q.dot(null) > 0) p.q -= 2.0 * p.q.dot(null) * null;
    p.C.row(0) = VecX::Random(n).transpose();
    p.C.row(1) = VecX::Random(n).transpose();
    // Keep the rows from blocking +null: bound them on the side the ray moves away from.
    for (int i = 0; i < 2; ++i) {
      if (p.C.row(i).dot(null) >= 0) p.l[i] = -1.0;
      else p.u[i] = 1.0;
    }
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::DualInfeasible) << "#" << k << ": " << describe(r);
    EXPECT_LT((p.P * r.x).norm(), 1e-6 * r.x.norm());
    EXPECT_LT(p.q.dot(r.x), 0.0);
  }
}

TEST(QpSemidefinite, NegativeCurvatureIsRejected) {
  Problem p(2, 0);
  p.P << 1.0, 0.0, 0.0, -1e-3;
  const Result r = solve_fresh(p);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_EQ(r.issue.kind, InputIssue::Kind::NotConvex);
}

}  // namespace
}  // namespace mato::qp::testing
