// Trots flown in mato-sim by mato-mpc's full-centroidal MPC (issue 10). It must not fall:
// upright throughout, nothing but the feet touching the ground, the base at walking height,
// and the body where the plan takes it.
//  * ShippedTrotThenStandsForFiveSeconds: deploy/motions/trot.yaml as planned (1.2 s,
//    0.4 m), then its last pose held: 5 s in the simulator in all. Plans in 30 s.
//  * FiveSecondTrot: the same gait repeated over 5 s and planned as one motion (2-4 min of
//    planning on this machine).
// Neither passes yet (docs/control.md, "Not done"): the robot falls (at 1.1 s on the shipped
// plan, whose base rises to 0.39 m, near straight legs; at 3.6 s on the 5 s one, after its yaw
// drifted from 1.2 s on). The ctest entry is therefore disabled (tests/system/CMakeLists.txt);
// run the binary by hand to see where it stands.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flight_support.hpp"

namespace mato::test::flight {
namespace {

// trot.yaml's gait over `duration`: pair B (FL, HR) lifts at 0.1 s, pair A (FR, HL) at 0.3 s,
// each swings 0.2 s every 0.4 s, and the last 0.1 s is a four-leg stance again. The body
// advances at the gait's own speed (0.4 m in 1.2 s).
motion::MotionSpec long_trot(double duration) {
  motion::MotionSpec spec = motion_spec("trot");
  const double speed = spec.final.position->x() / spec.duration;
  std::array<std::vector<motion::Interval>, kNumLegs> stance;
  const auto add_swings = [&](std::vector<motion::Interval>& legs, double first_liftoff) {
    double start = 0.0;
    for (double lift = first_liftoff; lift + 0.2 <= duration - 0.1 + 1e-9; lift += 0.4) {
      legs.push_back({start, lift});
      start = lift + 0.2;
    }
    legs.push_back({start, duration});
  };
  add_swings(stance[0], 0.3);  // FR
  add_swings(stance[1], 0.1);  // FL
  add_swings(stance[2], 0.1);  // HR
  add_swings(stance[3], 0.3);  // HL
  spec.name = "trot_long";
  spec.duration = duration;
  spec.contacts = motion::ContactSchedule(stance, duration, spec.options.time_step);
  spec.final.position = Vec3(speed * duration, 0.0, spec.final.position->z());
  return spec;
}

void expect_trots_without_falling(const std::string& key, const motion::MotionSpec& spec, double tail) {
  const OfflinePlan* plan = offline_plan(key, spec);
  ASSERT_NE(plan, nullptr);
  FlightOptions o;
  o.motion = "trot";  // the world: flat ground, the initial stand
  o.controller = "centroidal_mpc";
  o.tail = tail;
  o.tag = key + "_centroidal_mpc";
  const FlightRun run = fly(plan->trajectory, o);
  ASSERT_TRUE(run.ok) << run.problem;
  const Tracking t = track(run, plan->trajectory);
  write_tracking_csv(output_path(key + "_centroidal_mpc.csv"), t);
  ASSERT_FALSE(t.samples.empty());
  // Where the body ends against the plan.
  const LogRow& last = run.log.back();
  const Vec3 planned = plan->trajectory.knots.back().q.head<3>();
  const double position_error = (last.q.head<2>() - planned.head<2>()).norm();
  double min_height = 1.0;
  for (const TrackingSample& s : t.samples) min_height = std::min(min_height, s.height);
  std::printf("%s (%.1f s planned, %.1f s flown): %s (min up %.3f, body contact %s, base height >= %.3f m), ended at x = %.3f m "
              "(plan %.3f, horizontal error %.3f m), yaw error max %.2f deg; %s\n",
              key.c_str(), spec.duration, spec.duration + tail, t.upright() ? "upright" : "FELL", t.min_up, t.body_contact ? "yes" : "no", min_height,
              last.q[0], planned.x(), position_error, t.max_yaw_error * 180.0 / M_PI, run.sim_summary.c_str());
  EXPECT_TRUE(t.upright());
  EXPECT_GT(t.min_up, 0.95);  // within 18 deg of level all the time
  EXPECT_GT(min_height, 0.2);
  EXPECT_GT(last.q[0], 0.5 * planned.x());  // it walked
  EXPECT_LT(position_error, 0.25);
}

TEST(FlightTrot, ShippedTrotThenStandsForFiveSeconds) { expect_trots_without_falling("trot", motion_spec("trot"), 3.8); }

TEST(FlightTrot, FiveSecondTrot) { expect_trots_without_falling("trot_long", long_trot(5.0), 0.5); }

}  // namespace
}  // namespace mato::test::flight
