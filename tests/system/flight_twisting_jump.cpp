// The paper's headline (Sec. V-B, Fig. 8): the 180 deg twisting jump of the Mini Cheetah,
// planned offline (CEN-WBD consensus, in-process), flown in mato-sim (ODE, lock-step) by
// mato-mpc. The full-centroidal MPC must reach 180 +- 15 deg and land upright; the original
// convex MPC and the joint-PD tracker fly the same plan and their yaw is recorded. Each run's
// yaw and angular momentum against the plan go to <build>/flight/fig8_<controller>.csv (the
// Fig. 8 analog, docs/control.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "flight_support.hpp"

namespace mato::test::flight {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

struct Flown {
  FlightRun run;
  Tracking tracking;
};

// Each controller flies the plan once per binary; the CSV is written as it lands.
const Flown& flown(const std::string& controller, const std::string& extra = "",
                   const std::string& tag = "", const std::string& base_state = "ground_truth") {
  static std::map<std::string, Flown> cache;
  const std::string name = tag.empty() ? controller : tag;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  Flown f;
  const OfflinePlan* plan = offline_plan("twisting_jump");
  if (plan == nullptr) return cache[name] = std::move(f);
  FlightOptions o;
  o.motion = "twisting_jump";
  o.controller = controller;
  o.extra_control_yaml = extra;
  o.base_state = base_state;
  o.tail = 2.5;
  o.tag = "twisting_jump_" + name;
  f.run = fly(plan->trajectory, o);
  f.tracking = track(f.run, plan->trajectory);
  write_tracking_csv(output_path("fig8_" + name + ".csv"), f.tracking);
  const Tracking& t = f.tracking;
  std::printf(
      "twisting jump, %s: yaw %.1f deg at the plan's end (up %.2f), %.1f deg at the end (plan %.1f), %s; "
      "yaw error max %.1f rms %.1f deg; L_z peak %.2f (plan %.2f), error max %.2f rms %.2f kg m^2/s; "
      "plan started at %.3f s; %s%s\n",
      name.c_str(), t.yaw_at_plan_end * kDeg, t.up_at_plan_end, t.final_yaw * kDeg,
      t.samples.empty() ? 0.0 : t.samples.back().yaw_ref * kDeg, verdict_line(t.metrics).c_str(),
      t.max_yaw_error * kDeg, t.rms_yaw_error * kDeg, t.peak_lz, t.peak_lz_ref, t.max_lz_error,
      t.rms_lz_error, f.run.plan_start, f.run.sim_summary.c_str(),
      f.run.problem.empty() ? "" : (" PROBLEM: " + f.run.problem).c_str());
  return cache[name] = std::move(f);
}

TEST(FlightTwistingJump, FullCentroidalMpcTurnsHalfARoundAndLandsUpright) {
  const Flown& f = flown("centroidal_mpc");
  ASSERT_TRUE(f.run.ok) << f.run.problem;
  ASSERT_FALSE(f.tracking.samples.empty());
  EXPECT_NEAR(f.tracking.final_yaw * kDeg, 180.0, 15.0);
  EXPECT_TRUE(f.tracking.metrics.verdict) << verdict_line(f.tracking.metrics);
}

// The paper: both baselines fall short of the full turn. Recorded, and compared with the MPC.
TEST(FlightTwistingJump, BaselinesFlyTheSamePlan) {
  const Flown& mpc = flown("centroidal_mpc");
  for (const char* controller : {"convex_mpc", "joint_pd"}) {
    const Flown& f = flown(controller);
    ASSERT_TRUE(f.run.ok) << controller << ": " << f.run.problem;
    ASSERT_FALSE(f.tracking.samples.empty()) << controller;
    // The full-centroidal MPC tracks the planned angular momentum best (Fig. 8).
    EXPECT_LT(mpc.tracking.rms_lz_error, f.tracking.rms_lz_error) << controller;
  }
}

// The pending design question of docs/control.md, measured: the joint PD around the ID torques
// tracks the plan's joints (the default) or the MPC's own prediction of them.
TEST(FlightTwistingJump, JointTargetsFromThePlanOrFromThePrediction) {
  const Flown& plan = flown("centroidal_mpc");
  const Flown& prediction =
      flown("centroidal_mpc", "  centroidal_mpc: {joint_targets: prediction}\n",
            "centroidal_mpc_prediction");
  ASSERT_TRUE(prediction.run.ok) << prediction.run.problem;
  // Both are recorded (fig8_centroidal_mpc_prediction.csv); the default must be the better one.
  EXPECT_LE(plan.tracking.rms_yaw_error, prediction.tracking.rms_yaw_error + 0.5 / kDeg);
}

// As on the robot: mato-mpc flies on its own state estimate (IMU + leg odometry, slip gate on),
// not on the simulator's base; the sim's sensors are exact here (the campaigns add the noise).
TEST(FlightTwistingJump, OnTheStateEstimatorAsOnTheRobot) {
  const Flown& f = flown("centroidal_mpc", "", "centroidal_mpc_estimated", "estimated");
  ASSERT_TRUE(f.run.ok) << f.run.problem;
  ASSERT_FALSE(f.tracking.samples.empty());
  EXPECT_NEAR(f.tracking.final_yaw * kDeg, 180.0, 15.0);
  EXPECT_TRUE(f.tracking.metrics.verdict) << verdict_line(f.tracking.metrics);
}

}  // namespace
}  // namespace mato::test::flight
