// Equality-constrained QPs against a direct solve of the KKT system, and the unconstrained
// case against P^-1 q.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cstdio>

#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

// Random P, q and m < n random (hence independent) equality rows with random right-hand sides.
Problem random_equality_qp(Rng& rng, int n, int m) {
  Problem p(n, m);
  p.P = random_spd(rng, n, 3.0);
  p.q = 10.0 * VecX::Random(n);
  p.C = MatX::Random(m, n);
  p.l = p.u = VecX::Random(m);
  return p;
}

TEST(QpEquality, MatchesDirectKktSolve) {
  Rng rng(55);
  double worst_x = 0.0, worst_y = 0.0;
  for (int k = 0; k < 100; ++k) {
    const int n = 2 + k % 30, m = 1 + (k * 7) % std::max(1, n - 1);
    const Problem p = random_equality_qp(rng, n, std::min(m, n - 1));
    VecX x_direct, y_direct;
    solve_kkt_system(p, x_direct, y_direct);
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::Solved) << describe(r);
    worst_x = std::max(worst_x, relative_difference(r.x, x_direct));
    worst_y = std::max(worst_y, relative_difference(r.y, y_direct));
    EXPECT_LT(relative_difference(r.x, x_direct), 1e-10) << "#" << k;
    EXPECT_LT(relative_difference(r.y, y_direct), 1e-9) << "#" << k;
    EXPECT_EQ(r.iterations, 0) << "equalities enter the factorization directly";
    for (Side side : r.active.rows) EXPECT_EQ(side, Side::Equality);
  }
  std::printf("[ qp equality ] 100 problems vs KKT solve: x %.1e  y %.1e\n", worst_x, worst_y);
}

TEST(QpEquality, RedundantEqualitiesGiveTheSameSolution) {
  Rng rng(56);
  for (int k = 0; k < 30; ++k) {
    const int n = 6 + k % 10, m = n / 2;
    const Problem base = random_equality_qp(rng, n, m);
    // Append combinations of the existing rows with matching right-hand sides, including
    // exact duplicates; together there are more equalities than variables.
    Problem p(n, m + n);
    p.P = base.P;
    p.q = base.q;
    p.C.topRows(m) = base.C;
    p.l.head(m) = base.l;
    p.u.head(m) = base.u;
    for (int i = 0; i < n; ++i) {
      const VecX w = i < m ? VecX(VecX::Unit(m, i)) : VecX(VecX::Random(m));
      p.C.row(m + i) = w.transpose() * base.C;
      p.l[m + i] = p.u[m + i] = w.dot(base.l);
    }
    VecX x_direct, y_direct;
    solve_kkt_system(base, x_direct, y_direct);
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::Solved) << describe(r);
    EXPECT_LT(relative_difference(r.x, x_direct), 1e-9) << "#" << k;
    EXPECT_LT(scaled_kkt_error(p, r), 1e-10) << "#" << k;
  }
}

TEST(QpEquality, UnconstrainedIsNewtonStep) {
  Rng rng(57);
  for (int n : {1, 3, 17, 64}) {
    Problem p(n, 0);
    p.P = random_spd(rng, n, 4.0);
    p.q = VecX::Random(n);
    const VecX expected = -p.P.llt().solve(p.q);
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::Solved);
    EXPECT_LT(relative_difference(r.x, expected), 1e-10);
    EXPECT_NEAR(r.objective, -0.5 * p.q.dot(p.P.llt().solve(p.q)),
                1e-10 * (1.0 + std::abs(r.objective)));
    EXPECT_EQ(r.iterations, 0);
  }
}

}  // namespace
}  // namespace mato::qp::testing
