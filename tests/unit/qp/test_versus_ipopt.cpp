// Random feasible QPs solved by mato::qp and by Ipopt: same objective and solution to tight
// tolerances, and KKT conditions checked independently of both solvers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "ipopt_qp.hpp"
#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

// Relative difference of all multipliers except those of fixed variables, which Ipopt
// eliminates (fixed_variable_treatment = make_parameter) and reports as zero; ours are checked
// by the KKT residuals instead.
double multiplier_difference(const Problem& p, const Result& r, const IpoptOutcome& ip) {
  const int n = p.num_variables(), m = p.num_constraints();
  VecX ours(m + n), theirs(m + n);
  ours << r.y, r.z;
  theirs << ip.y, ip.z;
  for (int j = 0; j < n; ++j)
    if (p.x_min[j] == p.x_max[j]) ours[m + j] = theirs[m + j] = 0.0;
  return relative_difference(ours, theirs);
}

struct Errors {
  double objective = 0.0, solution = 0.0, multipliers = 0.0, kkt = 0.0;
  int solved = 0;
  void record(const Problem& p, const Result& r, const IpoptOutcome& ip) {
    ++solved;
    objective = std::max(
        objective, std::abs(r.objective - ip.objective) / std::max(1.0, std::abs(ip.objective)));
    solution = std::max(solution, relative_difference(r.x, ip.x));
    multipliers = std::max(multipliers, multiplier_difference(p, r, ip));
    kkt = std::max(kkt, scaled_kkt_error(p, r));
  }
  void print(const char* name) const {
    std::printf(
        "[ qp vs ipopt ] %-28s %3d problems: objective %.1e  x %.1e  multipliers %.1e  kkt %.1e\n",
        name, solved, objective, solution, multipliers, kkt);
  }
};

void compare_family(const char* name, RandomQpShape shape, int count, std::uint64_t seed) {
  Errors errors;
  Rng rng(seed);
  for (int k = 0; k < count; ++k) {
    const Problem p = random_feasible_qp(rng, shape);
    const Result r = solve_fresh(p);
    const IpoptOutcome ip = solve_with_ipopt(p);
    ASSERT_EQ(ip.verdict, IpoptOutcome::Verdict::Solved)
        << name << " #" << k << " ipopt code " << ip.return_code;
    ASSERT_EQ(r.status, Status::Solved) << name << " #" << k << ": " << describe(r);
    errors.record(p, r, ip);
    // Ipopt stops at tol = 1e-11, so the differences are mostly its own error.
    EXPECT_LT(std::abs(r.objective - ip.objective), 1e-9 * std::max(1.0, std::abs(ip.objective)))
        << name << " #" << k;
    EXPECT_LT(relative_difference(r.x, ip.x), 1e-7) << name << " #" << k;
    EXPECT_LT(scaled_kkt_error(p, r), 1e-12) << name << " #" << k;
    EXPECT_LT(multiplier_difference(p, r, ip), 1e-6) << name << " #" << k;
  }
  errors.print(name);
}

TEST(QpVersusIpopt, SmallDenseProblems) {
  RandomQpShape shape;
  for (int n : {2, 5, 10}) {
    shape.n = n;
    shape.m = 2 * n;
    compare_family("small", shape, 50, 100 + n);
  }
}

TEST(QpVersusIpopt, MediumDenseProblems) {
  RandomQpShape shape;
  shape.n = 40;
  shape.m = 60;
  compare_family("n40 m60", shape, 60, 7);
  shape.n = 30;
  shape.m = 90;
  shape.bounded_fraction = 1.0;
  compare_family("n30 m90 all bounded", shape, 40, 8);
}

TEST(QpVersusIpopt, IllConditionedHessians) {
  RandomQpShape shape;
  shape.n = 25;
  shape.m = 40;
  shape.log10_condition = 7.0;
  compare_family("cond 1e7", shape, 50, 9);
}

TEST(QpVersusIpopt, FixedVariablesAndEqualities) {
  RandomQpShape shape;
  shape.n = 30;
  shape.m = 40;
  shape.fixed_fraction = 0.25;
  shape.equality_fraction = 0.2;
  compare_family("fixed + equalities", shape, 50, 10);
}

}  // namespace
}  // namespace mato::qp::testing
