// Zero-gravity reorientation (Sec. V-A, Fig. 5): the trunk turns 90 deg in 2 s with nothing to
// push on, by limb motion alone. Planned offline (CEN with the equimomental ellipsoid + WBD,
// consensus), flown in mato-sim with gravity off and no ground, by mato-mpc's full-centroidal
// MPC told that gravity is zero. The yaw at the plan's end must be within +-10 deg of 90, and the
// whole-log verdict (report::flight_metrics) must pass: after the plan the MPC holds its final
// pose, and the flown yaw stays within 5 deg of the plan's own final yaw (the shipped plan ends
// at ~82-83 deg, not 90: a planner matter, so the flight is judged against what was planned).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "flight_support.hpp"

namespace mato::test::flight {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

TEST(FlightZeroGravity, FullCentroidalMpcTurnsTheTrunkNinetyDegrees) {
  const OfflinePlan* plan = offline_plan("zero_g_reorientation");
  ASSERT_NE(plan, nullptr);
  FlightOptions o;
  o.motion = "zero_g_reorientation";
  o.controller = "centroidal_mpc";
  o.gravity = Vec3::Zero();
  o.tail = 2.5;
  // Nothing but the integrator can change the robot's momentum here, and ODE's first-order step
  // lets it drift in proportion to the step (docs/sim.md, "Time step"; at 1 ms the robot ends the
  // plan with L_z = -0.009 and keeps turning at 2 deg/s): mato-sim steps a motion without
  // gravity at 0.25 ms by itself.
  o.tag = "zero_g_centroidal_mpc";
  const FlightRun run = fly(plan->trajectory, o);
  ASSERT_TRUE(run.ok) << run.problem;
  const Tracking t = track(run, plan->trajectory);
  write_tracking_csv(output_path("zero_g_centroidal_mpc.csv"), t);
  ASSERT_FALSE(t.samples.empty());
  std::printf(
      "zero-g reorientation: yaw %.1f deg (plan %.1f), at the plan's end %.1f deg; yaw error max %.1f rms %.1f "
      "deg; L_z error max %.3f kg m^2/s; plan started at %.3f s; %s; %s\n",
      t.final_yaw * kDeg, t.samples.back().yaw_ref * kDeg, t.yaw_at_plan_end * kDeg,
      t.max_yaw_error * kDeg, t.rms_yaw_error * kDeg, t.max_lz_error, run.plan_start,
      verdict_line(t.metrics).c_str(), run.sim_summary.c_str());
  // Nothing to push on: the simulated robot's momentum stays zero whatever the legs do, so a
  // plan can only be flown if its own momentum is zero too (it turns by limb motion alone).
  double plan_momentum = 0.0, robot_momentum = 0.0;
  for (const motion::TrajectoryKnot& k : plan->trajectory.knots)
    plan_momentum = std::max(plan_momentum, k.h.norm());
  for (const TrackingSample& s : t.samples)
    robot_momentum = std::max(robot_momentum, std::abs(s.lz));
  std::printf("zero-g: largest |h| of the plan %.3f, largest |L_z| of the simulated robot %.4f\n",
              plan_momentum, robot_momentum);
  // The plan is physical (mato::wholebody's momentum-conserving flight step): h = 0 throughout.
  EXPECT_LT(plan_momentum, 0.02);
  // The simulator should conserve it too (a check of the setup). It does to first order in its
  // step: the drift is ODE's integration error, largest on the hinges' armature rows (the same
  // replay without armature drifts a fifth as much), and it halves with the step.
  EXPECT_LT(robot_momentum, 0.005);
  EXPECT_NEAR(t.yaw_at_plan_end * kDeg, 90.0, 10.0);
  EXPECT_TRUE(t.metrics.zero_gravity);
  EXPECT_TRUE(t.metrics.verdict) << verdict_line(t.metrics);
}

}  // namespace
}  // namespace mato::test::flight
