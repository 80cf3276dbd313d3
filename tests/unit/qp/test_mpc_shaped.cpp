// Condensed-MPC problems shaped like the paper's eqs. 8-11: friction pyramids on four feet
// over the horizon, normal-force rows, joint-acceleration bounds, swing feet forced to zero
// force either by zero-width bounds or by the rows alone (a degenerate vertex per foot).
#include <gtest/gtest.h>

#include <cstdio>

#include <spdlog/fmt/fmt.h>

#include "ipopt_qp.hpp"
#include "qp_test_support.hpp"
#include "random_qp.hpp"

namespace mato::qp::testing {
namespace {

struct Case {
  int horizon;
  MpcScenario::SwingForces swing;
};

class QpMpcShaped : public ::testing::TestWithParam<Case> {};

TEST_P(QpMpcShaped, MatchesIpoptAndRespectsContactPhysics) {
  const Case c = GetParam();
  const MpcScenario scenario(11, c.horizon, c.swing);
  Problem p;
  double worst_objective = 0.0, worst_x = 0.0, worst_kkt = 0.0;
  for (int tick = 0; tick < 16; tick += 3) {
    scenario.problem_at(tick, p);
    const Result r = solve_fresh(p);
    ASSERT_EQ(r.status, Status::Solved) << "tick " << tick << ": " << describe(r);
    const IpoptOutcome ip = solve_with_ipopt(p);
    ASSERT_EQ(ip.verdict, IpoptOutcome::Verdict::Solved)
        << "tick " << tick << " code " << ip.return_code;
    const double objective_error =
        std::abs(r.objective - ip.objective) / std::max(1.0, std::abs(ip.objective));
    EXPECT_LT(objective_error, 1e-9) << "tick " << tick;
    EXPECT_LT(relative_difference(r.x, ip.x), 1e-6) << "tick " << tick;
    EXPECT_LT(scaled_kkt_error(p, r), 1e-12) << "tick " << tick;
    worst_objective = std::max(worst_objective, objective_error);
    worst_x = std::max(worst_x, relative_difference(r.x, ip.x));
    worst_kkt = std::max(worst_kkt, scaled_kkt_error(p, r));

    for (int k = 0; k < c.horizon; ++k) {
      for (int foot = 0; foot < 4; ++foot) {
        const Vec3 f = r.x.segment<3>(MpcScenario::kVariablesPerStep * k + 3 * foot);
        if (!MpcScenario::in_stance(tick + k, foot)) {
          EXPECT_LT(f.norm(), 1e-9) << "swing foot " << foot << " step " << k;
          continue;
        }
        EXPECT_GE(f.z(), 2.0 - 1e-9);
        EXPECT_LE(std::abs(f.x()), 0.6 * f.z() + 1e-9);
        EXPECT_LE(std::abs(f.y()), 0.6 * f.z() + 1e-9);
      }
    }
  }
  std::printf("[ qp mpc ] h=%d swing by %s: objective %.1e  x %.1e  kkt %.1e vs Ipopt\n", c.horizon,
              c.swing == MpcScenario::SwingForces::Bounds ? "bounds" : "rows", worst_objective,
              worst_x, worst_kkt);
}

INSTANTIATE_TEST_SUITE_P(Horizons, QpMpcShaped,
                         ::testing::Values(Case{1, MpcScenario::SwingForces::Bounds},
                                           Case{3, MpcScenario::SwingForces::Bounds},
                                           Case{5, MpcScenario::SwingForces::Bounds},
                                           Case{3, MpcScenario::SwingForces::Rows},
                                           Case{5, MpcScenario::SwingForces::Rows}),
                         [](const ::testing::TestParamInfo<Case>& case_info) {
                           const bool bounds =
                               case_info.param.swing == MpcScenario::SwingForces::Bounds;
                           return fmt::format("h{}_{}", case_info.param.horizon,
                                              bounds ? "bounds" : "rows");
                         });

TEST(QpMpcShapedSwing, BothWaysOfForcingZeroForceAgree) {
  const MpcScenario by_bounds(12, 4, MpcScenario::SwingForces::Bounds);
  const MpcScenario by_rows(12, 4, MpcScenario::SwingForces::Rows);
  Problem a, b;
  for (int tick = 0; tick < 8; ++tick) {
    by_bounds.problem_at(tick, a);
    by_rows.problem_at(tick, b);
    const Result ra = solve_fresh(a), rb = solve_fresh(b);
    ASSERT_EQ(ra.status, Status::Solved);
    ASSERT_EQ(rb.status, Status::Solved) << describe(rb);
    EXPECT_LT(relative_difference(ra.x, rb.x), 1e-9) << "tick " << tick;
  }
}

}  // namespace
}  // namespace mato::qp::testing
