// Trots flown in mato-sim by mato-mpc's full-centroidal MPC (issue 10). It must not fall:
// the whole-log verdict (report::flight_metrics: upright throughout, nothing but the feet
// touching the ground, at rest at the end, the body where the plan takes it), and the base at
// walking height.
//  * ShippedTrotThenStandsForFiveSeconds: deploy/motions/trot_walk.yaml (trot.yaml's 1.2 s,
//    0.4 m gait with the body and feet pinned) as planned, then its last pose held: 5 s in the
//    simulator in all.
//  * FiveSecondTrot: deploy/motions/trot_5s.yaml, the same gait and rules over 5 s (1.72 m),
//    planned as one motion, then 2.5 s of stand (the whole-log verdict needs 2 s past the end).
// Both specs pin the base height, heading and footholds with waypoints (their headers say why:
// trot.yaml itself, without them, plans a base at 0.395 m on near straight legs, and every
// controller fell on it). Planning takes about 8 s and 20-40 s on this 2-core machine; the test
// takes about a minute. MATO_TROT_DUMP=1 prints the plans knot by knot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "flight_support.hpp"
#include "mato/report/flight_metrics.hpp"

namespace mato::test::flight {
namespace {

// What the planner made of the spec: its highest base and its heading at the end.
void print_plan_facts(const std::string& key, const motion::Trajectory& plan) {
  double max_height = 0.0, min_height = 1.0;
  for (const motion::TrajectoryKnot& k : plan.knots) {
    max_height = std::max(max_height, k.q[2]);
    min_height = std::min(min_height, k.q[2]);
  }
  if (std::getenv("MATO_TROT_DUMP") != nullptr) {
    for (std::size_t i = 0; i < plan.knots.size(); i += 2) {
      const motion::TrajectoryKnot& k = plan.knots[i];
      std::printf(
          "  t %.2f base %.3f %.3f %.3f feet z %.3f %.3f %.3f %.3f x %.3f %.3f %.3f %.3f c %d%d%d%d fz %.0f %.0f %.0f %.0f\n",
          k.time, k.q[0], k.q[1], k.q[2], k.feet(2, 0), k.feet(2, 1), k.feet(2, 2), k.feet(2, 3),
          k.feet(0, 0), k.feet(0, 1), k.feet(0, 2), k.feet(0, 3), k.contacts[0], k.contacts[1],
          k.contacts[2], k.contacts[3], k.forces(2, 0), k.forces(2, 1), k.forces(2, 2),
          k.forces(2, 3));
    }
  }
  std::printf("%s plan: base height %.3f..%.3f m, final x %.3f m, final yaw %.2f deg\n",
              key.c_str(), min_height, max_height, plan.knots.back().q[0],
              report::yaw_of(plan.knots.back().orientation()) * 180.0 / M_PI);
}

void expect_trots_without_falling(const std::string& key, const motion::MotionSpec& spec,
                                  double tail) {
  const OfflinePlan* plan = offline_plan(key, spec);
  ASSERT_NE(plan, nullptr);
  print_plan_facts(key, plan->trajectory);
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
  const report::FlightSample& last = run.log.samples.back();
  const Vec3 planned = plan->trajectory.knots.back().q.head<3>();
  const double position_error = (last.q.head<2>() - planned.head<2>()).norm();
  double min_height = 1.0;
  for (const TrackingSample& s : t.samples) min_height = std::min(min_height, s.height);
  std::printf(
      "%s (%.1f s planned, %.1f s flown): %s (min up %.3f, body contact %s, base height >= %.3f m), ended at x = %.3f m "
      "(plan %.3f, horizontal error %.3f m), yaw error max %.2f deg; %s\n",
      key.c_str(), spec.duration, spec.duration + tail, verdict_line(t.metrics).c_str(), t.min_up,
      t.body_contact ? "yes" : "no", min_height, last.q[0], planned.x(), position_error,
      t.max_yaw_error * 180.0 / M_PI, run.sim_summary.c_str());
  EXPECT_TRUE(t.metrics.verdict) << verdict_line(t.metrics);
  EXPECT_GT(t.min_up, 0.95);  // within 18 deg of level all the time
  EXPECT_GT(min_height, 0.2);
  EXPECT_GT(last.q[0], 0.5 * planned.x());  // it walked
  EXPECT_LT(position_error, 0.25);
}

TEST(FlightTrot, ShippedTrotThenStandsForFiveSeconds) {
  expect_trots_without_falling("trot_walk", motion_spec("trot_walk"), 3.8);
}

TEST(FlightTrot, FiveSecondTrot) {
  expect_trots_without_falling("trot_5s", motion_spec("trot_5s"), 2.5);
}

}  // namespace
}  // namespace mato::test::flight
