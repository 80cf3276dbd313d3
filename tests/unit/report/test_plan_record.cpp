// Plan records survive a JSON round trip exactly; bad files are named.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mato/core/error.hpp"
#include "mato/report/plan_record.hpp"

namespace mato::report {
namespace {

motion::Trajectory small_trajectory(double yaw_rate) {
  motion::Trajectory t;
  t.robot = "mini_cheetah";
  t.motion = "twisting_jump";
  for (int k = 0; k < 4; ++k) {
    motion::TrajectoryKnot knot;
    knot.time = 0.01 * k;
    knot.q[2] = 0.3 + 0.001 * k;
    knot.v[5] = yaw_rate;
    knot.h[5] = 0.1 * k + 1.0 / 3.0;  // not a short decimal
    knot.contacts = {k < 2, true, k < 2, true};
    t.knots.push_back(knot);
  }
  return t;
}

TEST(PlanRecord, JsonRoundTripIsExact) {
  PlanRecord r;
  r.motion = "twisting_jump";
  r.robot = "mini_cheetah";
  r.planner = "consensus";
  r.variant = "alternating";
  r.status = "done";
  r.ellipsoid = false;
  r.iterations = {{1, 1.25, 0.5, {0.1, 0.2, 0.3, 0.4, 2.5}},
                  {2, 0.75, 0.25, {0.01, 0.02, 1.0 / 7.0, 0.5, 1.0 / 3.0}}};
  r.semi_axes = {Vec3(0.1, 0.2, 0.3), Vec3(0.11, 0.21, 0.31)};
  r.ellipsoid_rpy = {Vec3(0.01, -0.02, 1.0 / 3.0), Vec3(0.0, 0.05, 3.1)};
  r.trajectory = small_trajectory(1.0);
  r.centroidal_trajectory = small_trajectory(2.0);
  const PlanRecord back = plan_record_from_json(plan_record_to_json(r), "test");
  EXPECT_EQ(back.motion, r.motion);
  EXPECT_EQ(back.variant, r.variant);
  EXPECT_TRUE(back.done());
  ASSERT_EQ(back.iterations.size(), 2u);
  EXPECT_EQ(back.iterations[1].residuals.am, 1.0 / 7.0);
  EXPECT_DOUBLE_EQ(back.cen_seconds(), 2.0);
  EXPECT_DOUBLE_EQ(back.wbd_seconds(), 0.75);
  EXPECT_EQ(back.final_residuals().ee, 0.02);
  EXPECT_EQ(back.iterations[0].residuals.inertia, 2.5);
  EXPECT_EQ(back.final_residuals().inertia, 1.0 / 3.0);
  EXPECT_EQ(back.final_residuals().orientation, 0.5);
  EXPECT_EQ(back.semi_axes, r.semi_axes);
  EXPECT_EQ(back.ellipsoid_rpy, r.ellipsoid_rpy);
  EXPECT_EQ(back.trajectory, r.trajectory);
  ASSERT_TRUE(back.centroidal_trajectory.has_value());
  EXPECT_EQ(*back.centroidal_trajectory, *r.centroidal_trajectory);
}

// A record written before the inertia residual existed reads it as not measured (NaN), not as
// an agreement (0); one written with it not measured says null and reads back the same.
TEST(PlanRecord, AnInertiaNotRecordedReadsAsNotMeasured) {
  PlanRecord r;
  r.motion = "twisting_jump";
  r.robot = "mini_cheetah";
  r.status = "done";
  r.iterations = {{1, 1.0, 0.5, {0.1, 0.2, 0.3, 0.4, std::nan("")}}};
  const std::string text = plan_record_to_json(r);
  EXPECT_NE(text.find("\"inertia\":null"), std::string::npos) << text;
  EXPECT_TRUE(std::isnan(plan_record_from_json(text, "test").final_residuals().inertia));
  std::string old = text;
  for (std::size_t at; (at = old.find(",\"inertia\":null")) != std::string::npos;)
    old.erase(at, std::string(",\"inertia\":null").size());
  ASSERT_EQ(old.find("inertia"), std::string::npos) << old;
  const PlanRecord back = plan_record_from_json(old, "old");
  EXPECT_TRUE(std::isnan(back.final_residuals().inertia));
  EXPECT_EQ(back.final_residuals().am, 0.3);
}

// A plan that stopped after the CEN solve of its second iteration: that iteration compared
// nothing, so the plan's final residuals are the first iteration's, in the planner's result,
// in its record and in the record read back.
TEST(PlanRecord, FinalResidualsSkipAnIterationThatStoppedAfterCen) {
  consensus::PlanResult result;
  result.status = consensus::PlanStatus::Failed;
  consensus::IterationRecord first, second;
  first.iteration = 1, first.cen_s = 1.0, first.wbd_s = 0.5, first.wbd_ran = true,
  first.residuals = {0.1, 0.2, 0.3};
  second.iteration = 2, second.cen_s = 1.0, second.wbd_ran = false;  // residuals stay zero
  result.iterations = {first, second};
  const auto is_first = [](const motion::ConsensusResiduals& r) {
    return r.com == 0.1 && r.ee == 0.2 && r.am == 0.3;
  };
  EXPECT_TRUE(is_first(result.final_residuals()));
  const PlanRecord record = record_of(result, "alternating");
  ASSERT_EQ(record.iterations.size(), 2u);
  EXPECT_FALSE(record.iterations[1].wbd_ran);
  EXPECT_TRUE(is_first(record.final_residuals()));
  const PlanRecord back = plan_record_from_json(plan_record_to_json(record), "test");
  EXPECT_FALSE(back.iterations[1].wbd_ran);
  EXPECT_TRUE(is_first(back.final_residuals()));
}

// The CEN solution's ellipsoid: its semi-axes and its orientation gamma, knot by knot.
TEST(PlanRecord, RecordOfKeepsTheCenEllipsoidsOrientation) {
  consensus::PlanResult result;
  result.status = consensus::PlanStatus::Done;
  result.ellipsoid = true;
  for (int k = 0; k < 3; ++k) {
    centroidal::CentroidalKnot knot;
    knot.semi_axes = Vec3(0.3, 0.2, 0.1 + 0.01 * k);
    knot.ellipsoid_rpy = Vec3(0.01 * k, -0.02, 0.5 * k);
    result.centroidal.knots.push_back(knot);
    result.semi_axes.push_back(knot.semi_axes);
  }
  const PlanRecord record = record_of(result, "alternating");
  ASSERT_EQ(record.ellipsoid_rpy.size(), 3u);
  EXPECT_EQ(record.ellipsoid_rpy[2], Vec3(0.02, -0.02, 1.0));
  const PlanRecord back = plan_record_from_json(plan_record_to_json(record), "test");
  EXPECT_EQ(back.ellipsoid_rpy, record.ellipsoid_rpy);
}

TEST(PlanRecord, AFailedPlanHasNoTrajectory) {
  PlanRecord r;
  r.motion = "parkour";
  r.robot = "mini_cheetah";
  r.variant = "hierarchical";
  r.reason = "CEN: infeasible (restoration failed)";
  const PlanRecord back = plan_record_from_json(plan_record_to_json(r, 2), "test");
  EXPECT_FALSE(back.done());
  EXPECT_EQ(back.reason, r.reason);
  EXPECT_TRUE(back.trajectory.empty());
  EXPECT_FALSE(back.centroidal_trajectory.has_value());
}

TEST(PlanRecord, BadFilesAreNamed) {
  auto message_of = [](const std::string& text) {
    try {
      plan_record_from_json(text, "plans/x.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message_of("{").find("plans/x.json': not JSON"), std::string::npos);
  EXPECT_NE(message_of(R"({"format": "mato.trajectory"})").find("mato.plan"), std::string::npos);
  EXPECT_NE(message_of(R"({"format": "mato.plan", "version": 2})").find("version 2"),
            std::string::npos);
  EXPECT_NE(
      message_of(R"({"format": "mato.plan", "version": 1, "motion": "m"})").find("plans/x.json"),
      std::string::npos);
  EXPECT_THROW(load_plan_record("/nonexistent/plan.json"), Error);
}

}  // namespace
}  // namespace mato::report
