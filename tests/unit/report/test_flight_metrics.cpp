// Flight metrics on logs made by hand from known motions: a robot spinning at a constant rate
// in zero gravity (yaw known in closed form, angular momentum = I_crb omega), a plan that is
// the log itself (zero error) or the log turned by a known angle, and stands whose logs tip,
// sag, slide or drift after the plan's end (the whole-log verdict, each criterion alone).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mato/model/centroidal.hpp"
#include "mato/model/data.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/report/flight_metrics.hpp"

namespace mato::report {
namespace {

const model::Robot& robot() {
  static const model::Robot r =
      model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
  return r;
}

// Rigid spin about world z at `rate` (joints fixed at the standing pose), sampled at 1 kHz.
struct Spin {
  FlightLog log;
  motion::Trajectory plan;  // the same motion at 10 ms knots, planned yaw offset by plan_yaw_offset
};

Spin spin(double rate, double duration, double plan_yaw_offset = 0.0, double height = 0.3) {
  const model::Model& model = robot().model;
  Spin out;
  auto state_at = [&](double t, double yaw_offset, motion::ConfigVector& q,
                      motion::VelocityVector& v) {
    q = motion::neutral_configuration();
    q.tail<kNumJoints>() =
        Eigen::Map<const motion::JointVector>(robot().config.standing_joints.data());
    q[2] = height;
    const Quat o = motion::quaternion_from_rpy(Vec3(0, 0, rate * t + yaw_offset));
    q[3] = o.x(), q[4] = o.y(), q[5] = o.z(), q[6] = o.w();
    v.setZero();
    v[5] = rate;
  };
  for (int k = 0; k <= static_cast<int>(std::round(duration * 1000)); ++k) {
    FlightSample s;
    s.time = 2.0 + k * 0.001;  // the plan starts 2 s into the log
    state_at(k * 0.001, 0.0, s.q, s.v);
    out.log.samples.push_back(s);
  }
  model::Data data(model);
  for (int k = 0; k <= static_cast<int>(std::round(duration * 100)); ++k) {
    motion::TrajectoryKnot knot;
    knot.time = k * 0.01;
    state_at(knot.time, plan_yaw_offset, knot.q, knot.v);
    const VecX q = knot.q, v = knot.v;
    knot.h = model::centroidal_momentum(model, data, q, v);
    knot.com = data.com;
    out.plan.knots.push_back(knot);
  }
  return out;
}

TEST(FlightMetrics, YawIsUnwrappedThroughPi) {
  // 200 degrees in 1 s: the wrapped yaw jumps from +180 to -180 on the way.
  const double rate = 200.0 * std::numbers::pi / 180.0;
  const Spin s = spin(rate, 1.0);
  const TrackingSeries series = tracking_series(s.log, s.plan, robot().model, 2.0);
  const FlightMetrics m = flight_metrics(series, s.log, s.plan);
  EXPECT_NEAR(m.yaw_change_deg, 200.0, 1e-6);
  EXPECT_NEAR(m.planned_yaw_change_deg, 200.0, 1e-6);
  EXPECT_NEAR(m.max_yaw_error_deg, 0.0, 1e-6);
  EXPECT_TRUE(m.zero_gravity);  // the spin's plan has no stance knot
  EXPECT_TRUE(m.upright);
  EXPECT_FALSE(m.verdict);  // the log ends with the plan
  EXPECT_NEAR(m.final_height, 0.3, 1e-12);
}

TEST(FlightMetrics, AngularMomentumOfASpinIsInertiaTimesRate) {
  const double rate = 2.0;
  const Spin s = spin(rate, 0.5);
  const TrackingSeries series = tracking_series(s.log, s.plan, robot().model, 2.0);
  model::Data data(robot().model);
  for (std::size_t i = 0; i < series.plan_time.size(); i += 97) {
    const VecX q = s.log.samples[i].q;
    const Mat3 inertia = model::composite_inertia_at_com(robot().model, data, q);
    const Vec3 expected = inertia * Vec3(0, 0, rate);
    EXPECT_LT((series.angular_momentum[i] - expected).norm(), 1e-9 * (1 + expected.norm()))
        << "sample " << i;
  }
}

TEST(FlightMetrics, AConstantYawOffsetIsTheWorstYawError) {
  const Spin s = spin(1.0, 0.5, 10.0 * std::numbers::pi / 180.0);
  const TrackingSeries series = tracking_series(s.log, s.plan, robot().model, 2.0);
  const FlightMetrics m = flight_metrics(series, s.log, s.plan);
  EXPECT_NEAR(m.max_yaw_error_deg, 10.0, 1e-6);
  // Turning the robot about the vertical through its base moves the CoM by the base-to-CoM
  // offset's horizontal part times 2 sin(5 deg); the angular momentum only rotates.
  EXPECT_GT(m.max_com_error, 0.0);
  EXPECT_LT(m.max_com_error, 0.02);
}

// A robot standing on flat ground (the standing joints, base at 0.3 m) that plans to stand
// for 1 s with all four feet down, logged from 2 s before the plan to `after` s past its end;
// `edit(t, sample)` changes what the log shows at plan time t (the plan stays a stand).
template <typename Edit> Spin stand(double after, Edit edit, bool stance = true) {
  Spin s = spin(0.0, 1.0 + after);
  for (FlightSample& sample : s.log.samples) edit(sample.time - 2.0, sample);
  s.plan = spin(0.0, 1.0).plan;
  for (motion::TrajectoryKnot& k : s.plan.knots) k.contacts.fill(stance);
  return s;
}

FlightMetrics judge(const Spin& s, const FlightCriteria& criteria = {}) {
  return flight_metrics(tracking_series(s.log, s.plan, robot().model, 2.0), s.log, s.plan,
                        criteria);
}

Quat roll_by(double angle) { return Quat(Eigen::AngleAxisd(angle, Vec3::UnitX())); }
void set_orientation(FlightSample& s, const Quat& o) {
  s.q[3] = o.x(), s.q[4] = o.y(), s.q[5] = o.z(), s.q[6] = o.w();
}

TEST(FlightMetrics, AStandThatStaysAtRestPasses) {
  const FlightMetrics m = judge(stand(2.5, [](double, FlightSample&) {}));
  EXPECT_TRUE(m.verdict) << m.failure;
  EXPECT_FALSE(m.zero_gravity);
  EXPECT_NEAR(m.time_after_end, 2.5, 1e-9);
  EXPECT_NEAR(m.min_up, 1.0, 1e-12);
  EXPECT_NEAR(m.end_speed, 0.0, 1e-12);
  EXPECT_NEAR(m.xy_error, 0.0, 1e-12);
  EXPECT_NEAR(m.yaw_error_deg, 0.0, 1e-9);
  EXPECT_NEAR(m.min_height_after_end, 0.3, 1e-12);
}

TEST(FlightMetrics, TippingOverAfterTheLandingFailsTheWholeLog) {
  // The issue-21 flight: upright and at rest at 0.5 s after the plan (where the old verdict
  // looked), then rolling onto its back between 0.7 s and 1.3 s after the end, at rest there.
  const Spin s = stand(2.5, [](double t, FlightSample& sample) {
    const double u = std::clamp((t - 1.7) / 0.6, 0.0, 1.0);
    set_orientation(sample, roll_by(std::numbers::pi * u));
    if (u > 0.0 && u < 1.0) sample.v[3] = std::numbers::pi / 0.6;
    sample.body_contact = u > 0.5;
  });
  const FlightMetrics m = judge(s);
  EXPECT_FALSE(m.verdict);
  EXPECT_FALSE(m.upright);
  EXPECT_TRUE(m.body_contact);
  EXPECT_NEAR(m.min_up, -1.0, 1e-9);
  EXPECT_GE(m.min_up_time, 2.3 - 1e-9);
  EXPECT_NE(m.failure.find("tipped"), std::string::npos) << m.failure;
  EXPECT_NEAR(std::abs(m.final_roll_deg), 180.0, 1e-6);
  // At rest on its back: the rest criterion alone would not have caught it.
  EXPECT_LT(m.end_omega, 0.3);
}

TEST(FlightMetrics, EachWholeLogCriterionFailsOnItsOwn) {
  // Sagging to 0.14 m (below half of the planned 0.3 m) 1.5 s after the plan, then back up.
  FlightMetrics m = judge(stand(2.5, [](double t, FlightSample& s) {
    if (t > 2.5 && t < 2.6) s.q[2] = 0.14;
  }));
  EXPECT_FALSE(m.verdict);
  EXPECT_NEAR(m.min_height_after_end, 0.14, 1e-12);
  EXPECT_NE(m.failure.find("base down"), std::string::npos) << m.failure;
  // A crouch to 0.14 m during the plan is not judged by the height rule.
  EXPECT_TRUE(judge(stand(2.5, [](double t, FlightSample& s) {
                if (t > 0.2 && t < 0.3) s.q[2] = 0.14;
              })).verdict);

  // Still sliding at 0.2 m/s over the last 0.2 s.
  m = judge(stand(2.5, [](double t, FlightSample& s) {
    if (t > 3.25) s.v[0] = 0.2;
  }));
  EXPECT_FALSE(m.verdict);
  EXPECT_NEAR(m.end_speed, 0.2, 0.01);
  // Spinning in place at 0.5 rad/s at the end.
  m = judge(stand(2.5, [](double t, FlightSample& s) {
    if (t > 3.25) s.v[5] = 0.5;
  }));
  EXPECT_FALSE(m.verdict);
  EXPECT_NEAR(m.end_omega, 0.5, 0.03);

  // Ending 20 deg off the plan's heading, or 0.3 m off its final base xy.
  m = judge(stand(2.5, [](double, FlightSample& s) {
    set_orientation(s, Quat(Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Vec3::UnitZ())));
  }));
  EXPECT_FALSE(m.verdict);
  EXPECT_NEAR(m.yaw_error_deg, 20.0, 1e-6);
  m = judge(stand(2.5, [](double, FlightSample& s) { s.q[1] += 0.3; }));
  EXPECT_FALSE(m.verdict);
  EXPECT_NEAR(m.xy_error, 0.3, 1e-9);

  // Flown only 1 s past the plan's end.
  m = judge(stand(1.0, [](double, FlightSample&) {}));
  EXPECT_FALSE(m.verdict);
  EXPECT_NE(m.failure.find("ends 1.00 s after"), std::string::npos) << m.failure;
  EXPECT_TRUE(
      judge(stand(1.0, [](double, FlightSample&) {}), FlightCriteria{.min_time_after_end = 1.0})
          .verdict);
}

TEST(FlightMetrics, ZeroGravityIsJudgedAgainstThePlansOwnFinalYaw) {
  // No stance knot in the plan: zero gravity. Upside down and floating is fine there; drifting
  // from the plan's final yaw after its end by more than 5 deg is not.
  auto drift = [](double degrees) {
    return stand(
        2.5,
        [degrees](double t, FlightSample& s) {
          const double yaw =
              t > 1.0 ? degrees * std::min(1.0, (t - 1.0) / 2.0) * std::numbers::pi / 180.0 : 0.0;
          set_orientation(s,
                          Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())) * roll_by(std::numbers::pi));
          s.q[2] = 0.0;
        },
        /*stance=*/false);
  };
  // The plan itself stands upright; make it upside down like the log, so only the yaw differs.
  auto flipped = [](Spin s) {
    for (motion::TrajectoryKnot& k : s.plan.knots) {
      const Quat o = roll_by(std::numbers::pi);
      k.q[3] = o.x(), k.q[4] = o.y(), k.q[5] = o.z(), k.q[6] = o.w();
      k.q[2] = 0.0;
    }
    return s;
  };
  FlightMetrics m = judge(flipped(drift(4.0)));
  EXPECT_TRUE(m.zero_gravity);
  EXPECT_TRUE(m.verdict) << m.failure;
  EXPECT_NEAR(m.max_yaw_error_after_end_deg, 4.0, 0.01);
  m = judge(flipped(drift(6.0)));
  EXPECT_FALSE(m.verdict);
  EXPECT_NEAR(m.max_yaw_error_after_end_deg, 6.0, 0.01);
  EXPECT_NE(m.failure.find("off the plan's final yaw"), std::string::npos) << m.failure;
}

TEST(FlightMetrics, APlanStartAfterTheLogIsAnError) {
  const Spin s = spin(0.0, 0.1);
  EXPECT_THROW(tracking_series(s.log, s.plan, robot().model, 10.0), Error);
}

}  // namespace
}  // namespace mato::report
