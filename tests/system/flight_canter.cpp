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
#include <string>

#include "flight_support.hpp"

namespace mato::test::flight {
namespace {

// Plans `motion` here, flies it on the full-centroidal MPC for 2.5 s past its end, writes the
// tracking CSV and checks the whole-log verdict. Returns the sim time the plan started at
// (-1 when it could not be flown).
double fly_and_judge(const std::string& motion, bool flying_start) {
  const OfflinePlan* plan = offline_plan(motion);
  if (plan == nullptr) {
    ADD_FAILURE() << motion << ": no plan";
    return -1.0;
  }
  std::printf("%s plan: %s\n", motion.c_str(), plan->summary.c_str());
  FlightOptions o;
  o.motion = motion;
  o.tail = 2.5;
  o.tag = motion + "_centroidal_mpc";
  o.flying_start = flying_start;
  const FlightRun run = fly(plan->trajectory, o);
  if (!run.ok) {
    ADD_FAILURE() << run.problem;
    return -1.0;
  }
  const Tracking t = track(run, plan->trajectory);
  write_tracking_csv(output_path(o.tag + ".csv"), t);
  EXPECT_FALSE(t.samples.empty());
  std::printf("%s: %s; plan started at %.3f s; %s\n", motion.c_str(),
              verdict_line(t.metrics).c_str(), run.plan_start, run.sim_summary.c_str());
  EXPECT_TRUE(t.metrics.verdict) << verdict_line(t.metrics);
  return run.plan_start;
}

TEST(FlightCanter, CantersTwoStridesStopsAndStands) {
  const double start = fly_and_judge("canter_stop", true);
  ASSERT_GE(start, 0.0);
  // The flying start: the plan's time 0 is the first command, not after a settle.
  EXPECT_LT(start, 0.05);
}

TEST(FlightCanter, StartsFromAStandCantersAndStops) {
  const double start = fly_and_judge("canter_from_rest", false);
  ASSERT_GE(start, 0.0);
  // From a stand: the plan starts after the supervisor's ramp and settle, not at once.
  EXPECT_GT(start, 0.5);
}

}  // namespace
}  // namespace mato::test::flight
