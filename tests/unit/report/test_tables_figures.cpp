// Table I rows and figure data from hand-made plan records.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mato/core/error.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/report/convergence.hpp"
#include "mato/report/figures.hpp"
#include "mato/report/table_one.hpp"

namespace mato::report {
namespace {

PlanRecord done(double cen_s, double wbd_s) {
  PlanRecord r;
  r.status = "done";
  r.iterations = {{1, cen_s / 2, wbd_s / 2, {9, 9, 9, 9, 9}},
                  {2, cen_s / 2, wbd_s / 2, {0.5, 1.5, 6.0, 0.25, 0.125}}};
  return r;
}

TEST(TableOne, OursNextToThePapersAndTheSpeedup) {
  std::vector<TableOneRow> rows;
  rows.push_back({*paper_row("twisting_jump"), done(1.0, 0.6), std::nullopt});
  PlanRecord failed;
  failed.reason = "CEN: infeasible";
  rows.push_back({*paper_row("parkour"), failed, std::nullopt});
  const std::string md = table_one_markdown(rows);
  // Every quantity in its own column with its unit; one number format for ours and the paper's.
  EXPECT_NE(
      md.find("| motion | run | source | CEN (s) | WBD (s) | CoM (m) | EE (m) | AM (kg m^2/s) | "
              "orientation (rad) | inertia (kg m^2) |"),
      std::string::npos)
      << md;
  EXPECT_NE(
      md.find(
          "| Twisting jump | alternating (3) | measured | 1.00 | 0.60 | 0.500 | 1.500 | 6.000 | 0.250 | "
          "0.125 |"),
      std::string::npos)
      << md;
  EXPECT_NE(
      md.find(
          "| Twisting jump | alternating (3) | paper | 45.30 | 5.30 | 0.700 | 1.500 | 6.200 | - | - |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("| Twisting jump | hierarchical (1) | measured | - | - | - | - | - | - | - |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("failed: CEN: infeasible"), std::string::npos) << md;
  // Only the done motion counts: (45.3 + 5.3) / (1.0 + 0.6) = 31.6.
  ASSERT_TRUE(speedup_over_paper(rows).has_value());
  EXPECT_NEAR(*speedup_over_paper(rows), 50.6 / 1.6, 1e-12);
  EXPECT_NE(table_one_html(rows).find("<td>failed: CEN: infeasible</td>"), std::string::npos);
  EXPECT_NE(table_one_html(rows).find("<th>inertia (kg m^2)</th>"), std::string::npos);
  // A record older than the inertia residual (NaN) shows "-", not a number.
  PlanRecord old = done(1.0, 0.6);
  old.iterations.back().residuals.inertia = std::nan("");
  EXPECT_EQ(measured_cells(old).back(), "-");
  EXPECT_EQ(measured_cells(done(1.0, 0.6)).back(), "0.125");
  EXPECT_FALSE(paper_row("trot").has_value());
}

motion::Trajectory turning(double total_deg, int knots) {
  motion::Trajectory t;
  for (int k = 0; k < knots; ++k) {
    motion::TrajectoryKnot knot;
    knot.time = 0.01 * k;
    const Quat o = motion::quaternion_from_rpy(
        Vec3(0, 0, total_deg * std::numbers::pi / 180 * k / (knots - 1)));
    knot.q.segment<4>(3) << o.x(), o.y(), o.z(), o.w();
    knot.feet(2, 1) = 0.02 * k;
    t.knots.push_back(knot);
  }
  return t;
}

TEST(Figures, YawIsUnwrappedAndFeetAreTheLegsAsked) {
  const Figure yaw = yaw_figure("yaw", "yaw", {{"plan", turning(270, 28)}});
  ASSERT_EQ(yaw.series.size(), 1u);
  EXPECT_NEAR(yaw.series[0].y.back(), 270.0, 1e-9);
  const Figure feet = foot_height_figure("feet", {{"alternating", turning(0, 5)}}, {1, 2}, 0.0);
  ASSERT_EQ(feet.series.size(), 3u);  // FL, HR, ground
  EXPECT_EQ(feet.series[0].title, "alternating FL");
  EXPECT_NEAR(feet.series[0].y.back(), 0.08, 1e-12);
  EXPECT_EQ(feet.series[1].y.back(), 0.0);
}

TEST(Figures, SemiAxesNeedTheirCentroidalKnots) {
  PlanRecord r = done(1, 1);
  r.semi_axes = {Vec3(0.1, 0.2, 0.3), Vec3(0.1, 0.2, 0.3)};
  EXPECT_THROW(semi_axes_figure("axes", {{"cen-wbd", &r}}), Error);
  r.centroidal_trajectory = turning(0, 2);
  const Figure f = semi_axes_figure("axes", {{"cen-wbd", &r}});
  ASSERT_EQ(f.series.size(), 3u);
  EXPECT_EQ(f.series[2].y, (std::vector<double>{0.3, 0.3}));
}

}  // namespace
}  // namespace mato::report

namespace mato::report {
namespace {

TEST(Figures, NoPlansNoSeries) {
  // Nothing to compare: the report lists the figure as not drawn instead of drawing the ground.
  EXPECT_TRUE(foot_height_figure("feet", {{"alternating", motion::Trajectory{}}}, {1, 2}, 0.0)
                  .series.empty());
  EXPECT_TRUE(tracking_yaw_figure("yaw", {}).series.empty());
}

}  // namespace
}  // namespace mato::report

namespace mato::report {
namespace {

// The convergence stop read off a plan's iterations: the first iteration whose CoM, EE and AM
// each moved by at most the fraction from the iteration before (whose WBD ran).
TEST(Convergence, SettledAfterIsTheFirstIterationWithinTheRelativeChange) {
  const std::vector<IterationTimes> iterations = {
      {1, 1.0, 1.0, {10.0, 10.0, 0.0}, true},
      {2, 1.0, 1.0, {5.0, 6.0, 0.0}, true},
      {3, 1.0, 0.0, {}, false},  // stopped after its CEN solve: compared nothing, skipped
      {4, 1.0, 1.0, {4.9, 5.8, 0.0}, true},  // 2 % and 3.3 % below iteration 2's
      {5, 1.0, 1.0, {4.89, 5.79, 0.0}, true}};
  // The AM residual is 0 throughout (below kNegligibleResidual): it never blocks the stop.
  EXPECT_EQ(settled_after(iterations, 0.05), 4);
  EXPECT_EQ(settled_after(iterations, 0.025), 5);  // 4's EE moved 3.3 %
  EXPECT_EQ(settled_after(iterations, 0.6), 2);    // 50 % and 40 %
  EXPECT_EQ(settled_after(iterations, 0.001), std::nullopt);
  EXPECT_EQ(settled_after({iterations.front()}, 0.5), std::nullopt);  // one iteration: no change
  // The same test as the planner's stop (consensus::settled) on each consecutive pair.
  EXPECT_TRUE(consensus::settled(iterations[1].residuals, iterations[3].residuals, 0.05));
  EXPECT_FALSE(consensus::settled(iterations[1].residuals, iterations[3].residuals, 0.025));
}

}  // namespace
}  // namespace mato::report
