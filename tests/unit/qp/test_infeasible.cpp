// Provably infeasible QPs (the contradiction is built in, see random_qp.hpp): mato::qp must say
// so with a Farkas certificate that checks out independently, and Ipopt must agree.
#include <gtest/gtest.h>

#include <cstdio>

#include "ipopt_qp.hpp"
#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

struct Case {
  const char* name;
  Contradiction contradiction;
};

class QpInfeasible : public ::testing::TestWithParam<Case> {};

TEST_P(QpInfeasible, StatusAndCertificateAgreeWithIpopt) {
  const Case c = GetParam();
  Rng rng(1234 + static_cast<int>(c.contradiction));
  RandomQpShape shape;
  double worst_stationarity = 0.0, worst_support = -1e300;
  int ipopt_agrees = 0;
  constexpr int kProblems = 25;
  for (int k = 0; k < kProblems; ++k) {
    shape.n = 4 + k % 20;
    shape.m = shape.n + 4;
    const Problem p = random_infeasible_qp(rng, shape, c.contradiction);
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::PrimalInfeasible) << c.name << " #" << k << ": " << describe(r);
    // Farkas: C'y + z = 0 and the support function of the bounds at (y, z) is negative.
    const FarkasCheck f = farkas_check(p, r.y, r.z);
    EXPECT_LT(f.stationarity, 1e-9) << c.name << " #" << k;
    EXPECT_LT(f.support, -1e-6) << c.name << " #" << k;
    worst_stationarity = std::max(worst_stationarity, f.stationarity);
    worst_support = std::max(worst_support, f.support);
    const IpoptOutcome ip = solve_with_ipopt(p, 1e-9);
    EXPECT_NE(ip.verdict, IpoptOutcome::Verdict::Solved) << c.name << " #" << k;
    ipopt_agrees += ip.verdict == IpoptOutcome::Verdict::Infeasible;
  }
  std::printf(
      "[ qp infeasible ] %-24s certificate |C'y+z| <= %.1e, support <= %.2f; Ipopt infeasible %d/%d\n",
      c.name, worst_stationarity, worst_support, ipopt_agrees, kProblems);
  // Ipopt's restoration phase occasionally ends in "restoration failed" instead of declaring
  // infeasibility; it must never claim a solution (checked above) and mostly agree.
  EXPECT_GE(ipopt_agrees, kProblems * 4 / 5) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    Contradictions, QpInfeasible,
    ::testing::Values(Case{"opposed rows", Contradiction::OpposedRows},
                      Case{"sum of rows", Contradiction::SumOfRows},
                      Case{"bounds versus row", Contradiction::BoundsVersusRow},
                      Case{"inconsistent equalities", Contradiction::InconsistentEqualities},
                      Case{"empty constant row", Contradiction::EmptyConstantRow}),
    [](const ::testing::TestParamInfo<Case>& case_info) {
      std::string name = case_info.param.name;
      for (char& ch : name)
        if (ch == ' ') ch = '_';
      return name;
    });

TEST(QpInfeasible, EmptyVariableIntervalIsInvalidInputNotInfeasible) {
  Problem p(2, 0);
  p.P.setIdentity();
  p.x_min << 0.0, 1.0;
  p.x_max << 1.0, 0.5;  // x_1 in [1, 0.5]
  const Result r = solve_fresh(p);
  EXPECT_EQ(r.status, Status::InvalidInput);
  EXPECT_EQ(r.issue.kind, InputIssue::Kind::EmptyInterval);
}

}  // namespace
}  // namespace mato::qp::testing
