// The rotary canter flown in mato-sim by mato-mpc's full-centroidal MPC: two strides at 1 m/s
// and a stop to a stand (deploy/motions/canter_stop.yaml; canter.yaml, the paper's 1 s clip,
// ends mid-stride at 1 m/s with two feet down, which no stand can catch). The robot is spawned
// in the plan's first state (running) and the plan starts at once (flying_start). Judged over
// the whole log (report::flight_metrics): upright at every sample, nothing but the feet on the
// ground, at rest at the end, final yaw within 15 deg and base xy within 0.25 m of the plan's.
// canter_from_rest.yaml is the same canter started from a stand, flown as the robot would fly
// it: the sim spawns the robot standing and the plan starts after the supervisor's settle.
// Planning takes 20-40 s per motion on this 2-core machine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flight_support.hpp"

namespace mato::test::flight {
namespace {

TEST(FlightCanter, CantersTwoStridesStopsAndStands) {
  const OfflinePlan* plan = offline_plan("canter_stop");
  ASSERT_NE(plan, nullptr);
  std::printf("canter_stop plan: %s\n", plan->summary.c_str());
  FlightOptions o;
  o.motion = "canter_stop";
  o.tail = 2.5;
  o.tag = "canter_stop_centroidal_mpc";
  o.flying_start = true;
  const FlightRun run = fly(plan->trajectory, o);
  ASSERT_TRUE(run.ok) << run.problem;
  const Tracking t = track(run, plan->trajectory);
  write_tracking_csv(output_path("canter_stop_centroidal_mpc.csv"), t);
  ASSERT_FALSE(t.samples.empty());
  std::printf("canter_stop: %s; plan started at %.3f s; %s\n", verdict_line(t.metrics).c_str(),
              run.plan_start, run.sim_summary.c_str());
  EXPECT_TRUE(t.metrics.verdict) << verdict_line(t.metrics);
  // The flying start: the plan's time 0 is the first command, not after a settle.
  EXPECT_LT(run.plan_start, 0.05);
}

TEST(FlightCanter, StartsFromAStandCantersAndStops) {
  const OfflinePlan* plan = offline_plan("canter_from_rest");
  ASSERT_NE(plan, nullptr);
  FlightOptions o;
  o.motion = "canter_from_rest";
  o.tail = 2.5;
  o.tag = "canter_from_rest_centroidal_mpc";
  const FlightRun run = fly(plan->trajectory, o);
  ASSERT_TRUE(run.ok) << run.problem;
  const Tracking t = track(run, plan->trajectory);
  write_tracking_csv(output_path("canter_from_rest_centroidal_mpc.csv"), t);
  ASSERT_FALSE(t.samples.empty());
  std::printf("canter_from_rest: %s; plan started at %.3f s; %s\n", verdict_line(t.metrics).c_str(),
              run.plan_start, run.sim_summary.c_str());
  EXPECT_TRUE(t.metrics.verdict) << verdict_line(t.metrics);
  // From a stand: the plan starts after the supervisor's ramp and settle, not at once.
  EXPECT_GT(run.plan_start, 0.5);
}

}  // namespace
}  // namespace mato::test::flight
