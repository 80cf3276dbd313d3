// Flight metrics on logs made by hand from known motions: a robot spinning at a constant rate
// in zero gravity (yaw known in closed form, angular momentum = I_crb omega), and a plan that is
// the log itself (zero error) or the log turned by a known angle.
#include <gtest/gtest.h>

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
  static const model::Robot r = model::load_robot(std::string(MATO_DEPLOY_DIR) + "/robots/mini_cheetah.yaml");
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
  auto state_at = [&](double t, double yaw_offset, motion::ConfigVector& q, motion::VelocityVector& v) {
    q = motion::neutral_configuration();
    q.tail<kNumJoints>() = Eigen::Map<const motion::JointVector>(robot().config.standing_joints.data());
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
  const FlightMetrics m = flight_metrics(series, s.log, s.plan, 2.0);
  EXPECT_NEAR(m.yaw_change_deg, 200.0, 1e-6);
  EXPECT_NEAR(m.planned_yaw_change_deg, 200.0, 1e-6);
  EXPECT_NEAR(m.max_yaw_error_deg, 0.0, 1e-6);
  EXPECT_TRUE(m.upright);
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
    EXPECT_LT((series.angular_momentum[i] - expected).norm(), 1e-9 * (1 + expected.norm())) << "sample " << i;
  }
}

TEST(FlightMetrics, AConstantYawOffsetIsTheWorstYawError) {
  const Spin s = spin(1.0, 0.5, 10.0 * std::numbers::pi / 180.0);
  const TrackingSeries series = tracking_series(s.log, s.plan, robot().model, 2.0);
  const FlightMetrics m = flight_metrics(series, s.log, s.plan, 2.0);
  EXPECT_NEAR(m.max_yaw_error_deg, 10.0, 1e-6);
  // Turning the robot about the vertical through its base moves the CoM by the base-to-CoM
  // offset's horizontal part times 2 sin(5 deg); the angular momentum only rotates.
  EXPECT_GT(m.max_com_error, 0.0);
  EXPECT_LT(m.max_com_error, 0.02);
}

TEST(FlightMetrics, TiltedOrFallenIsNotUpright) {
  Spin s = spin(0.0, 0.3);
  s.log.samples.back().q.segment<4>(3) << std::sin(0.5 * 0.7), 0, 0, std::cos(0.5 * 0.7);  // 40 deg roll
  const TrackingSeries series = tracking_series(s.log, s.plan, robot().model, 2.0);
  FlightMetrics m = flight_metrics(series, s.log, s.plan, 2.0);
  EXPECT_NEAR(m.final_roll_deg, 0.7 * 180 / std::numbers::pi, 1e-9);
  EXPECT_FALSE(m.upright);

  Spin fallen = spin(0.0, 0.3);
  fallen.log.samples[100].body_contact = true;
  m = flight_metrics(tracking_series(fallen.log, fallen.plan, robot().model, 2.0), fallen.log, fallen.plan, 2.0);
  EXPECT_TRUE(m.body_contact);
  EXPECT_FALSE(m.upright);

  Spin sagged = spin(0.0, 0.3);
  sagged.log.samples.back().q[2] = 0.15;  // 15 cm below the plan's final height
  m = flight_metrics(tracking_series(sagged.log, sagged.plan, robot().model, 2.0), sagged.log, sagged.plan, 2.0);
  EXPECT_FALSE(m.upright);
}

TEST(FlightMetrics, TheLandingIsJudgedAfterTheSettleTimeNotAtTheLogsEnd) {
  // 90 deg in 0.5 s, then the log goes on for 1.5 s: held for 0.7 s, then turned back to 0
  // and fallen over (what a controller does after the plan is not the plan's result).
  Spin s = spin(std::numbers::pi, 0.5);
  const FlightSample held = s.log.samples.back();
  for (int k = 1; k <= 1500; ++k) {
    FlightSample later = held;
    later.time = held.time + 0.001 * k;
    later.v.setZero();
    if (k > 700) later.q.segment<4>(3) << 0, 0, 0, 1, later.body_contact = true;
    s.log.samples.push_back(later);
  }
  const TrackingSeries series = tracking_series(s.log, s.plan, robot().model, 2.0);
  const FlightMetrics m = flight_metrics(series, s.log, s.plan, 2.0, UprightCriteria{.settle_time = 0.5});
  EXPECT_NEAR(m.judged_at, 1.0, 1e-9);
  EXPECT_NEAR(m.yaw_change_deg, 90.0, 1e-6);
  EXPECT_TRUE(m.upright);
  EXPECT_FALSE(m.body_contact);
}

TEST(FlightMetrics, APlanStartAfterTheLogIsAnError) {
  const Spin s = spin(0.0, 0.1);
  EXPECT_THROW(tracking_series(s.log, s.plan, robot().model, 10.0), Error);
}

}  // namespace
}  // namespace mato::report
