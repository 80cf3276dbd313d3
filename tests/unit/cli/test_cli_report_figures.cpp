// What `mato report` adds to Figs. 4 and 5 (services/cli/report_figures.hpp): the ground line of
// Fig. 4 at the foot-sphere radius (a centre below it is a foot inside the ground), the plan's
// flight phases shaded, and Fig. 5's target yaw; no figure without data.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "report_figures.hpp"

namespace mato::cli {
namespace {

using ::testing::HasSubstr;

// 11 knots 0.1 s apart, every foot 2 cm above its sphere-centre-on-ground line, no foot on the
// ground at knots 3..6 and at the last knot.
motion::Trajectory hops() {
  motion::Trajectory t;
  for (int k = 0; k <= 10; ++k) {
    motion::TrajectoryKnot knot;
    knot.time = 0.1 * k;
    const bool flight = (k >= 3 && k <= 6) || k == 10;
    knot.contacts = {!flight, !flight, !flight, !flight};
    knot.feet.row(2).setConstant(0.0395);
    t.knots.push_back(knot);
  }
  return t;
}

TEST(CliReportFigures, FlightPhasesAreTheIntervalsWithNoFootOnTheGround) {
  const auto bands = flight_bands(hops(), "flight");
  ASSERT_EQ(bands.size(), 2u);
  EXPECT_DOUBLE_EQ(bands[0].from, 0.30000000000000004);  // 0.1 * 3
  EXPECT_DOUBLE_EQ(bands[0].to, 0.6000000000000001);
  EXPECT_DOUBLE_EQ(bands[1].from, 1.0);
  EXPECT_DOUBLE_EQ(bands[1].to, 1.0);
  EXPECT_EQ(bands[0].label, "flight");
  EXPECT_TRUE(flight_bands(motion::Trajectory{}, "flight").empty());
}

TEST(CliReportFigures, TheFeetFigureDrawsTheGroundAtTheFootRadiusAndShadesFlight) {
  const report::Figure f = canter_feet_figure("fig4", {{"plan", hops()}}, {1, 2}, 0.0, 0.0195);
  ASSERT_EQ(f.series.size(), 3u);  // FL, HR, the ground line
  const report::Series& ground = f.series.back();
  EXPECT_THAT(ground.title, HasSubstr("ground + 19.5 mm foot radius"));
  EXPECT_EQ(ground.y, (std::vector<double>{0.0195, 0.0195}));
  EXPECT_EQ(ground.x, (std::vector<double>{0.0, 1.0}));
  EXPECT_NEAR(f.series[0].y[0] - ground.y[0], 0.02, 1e-12);  // 2 cm above the line, not 3.95
  EXPECT_EQ(f.bands.size(), 2u);
  EXPECT_EQ(f.ylabel, "foot-sphere centre z (m)");
  EXPECT_TRUE(canter_feet_figure("fig4", {{"plan", motion::Trajectory{}}}, {1, 2}, 0.0, 0.0195)
                  .series.empty());
}

TEST(CliReportFigures, TheYawFigureHasTheTargetOverThePlansTime) {
  const report::Figure f = reorientation_yaw_figure("fig5", "yaw", {{"plan", hops()}}, 90.0);
  ASSERT_EQ(f.series.size(), 2u);
  EXPECT_EQ(f.series.back().title, "target 90 deg");
  EXPECT_EQ(f.series.back().x, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(f.series.back().y, (std::vector<double>{90.0, 90.0}));
  EXPECT_TRUE(reorientation_yaw_figure("fig5", "yaw", {{"plan", motion::Trajectory{}}}, 90.0)
                  .series.empty());
}

TEST(CliReportFigures, TheConvergenceFigureIsEachResidualOverTheFirstIterations) {
  report::PlanRecord plan;
  plan.iterations = {{1, 0.1, 0.2, {2.0, 10.0, 0.0, 4.0, 8.0}, true},
                     {2, 0.1, 0.2, {1.0, 5.0, 0.0, 5.0, 6.0}, true},
                     {3, 0.1, 0.0, {}, false},  // stopped after its CEN solve: not drawn
                     {4, 0.1, 0.2, {0.5, 1.0, 0.0, 2.0, 2.0}, true}};
  const report::Figure ee = convergence_figure("fig3_ee", "EE", {{"jump", &plan}}, 1);
  ASSERT_EQ(ee.series.size(), 1u);
  EXPECT_EQ(ee.series[0].x, (std::vector<double>{1.0, 2.0, 4.0}));
  EXPECT_EQ(ee.series[0].y, (std::vector<double>{1.0, 0.5, 0.1}));
  EXPECT_THAT(ee.ylabel, HasSubstr("EE"));
  const report::Figure rot = convergence_figure("fig3_rot", "rot", {{"jump", &plan}}, 3);
  EXPECT_EQ(rot.series.at(0).y, (std::vector<double>{1.0, 1.25, 0.5}));
  const report::Figure inertia = convergence_figure("fig3_inertia", "I", {{"jump", &plan}}, 4);
  EXPECT_EQ(inertia.series.at(0).y, (std::vector<double>{1.0, 0.75, 0.25}));
  EXPECT_THAT(inertia.ylabel, HasSubstr("inertia"));
  // An inertia not measured (a record older than the residual reads NaN) draws nothing.
  report::PlanRecord old = plan;
  for (report::IterationTimes& it : old.iterations)
    it.residuals.inertia = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(convergence_figure("fig3_inertia", "I", {{"old", &old}}, 4).series.empty());
  // A round-off first value (the zero-g's AM) and a missing plan draw nothing.
  EXPECT_TRUE(
      convergence_figure("fig3_am", "AM", {{"jump", &plan}, {"none", nullptr}}, 2).series.empty());
}

}  // namespace
}  // namespace mato::cli
