// Plan::sample's joint reference for a plan of semi-implicit Euler rates (each knot's the
// secant into it) is one smooth curve: through the knots' positions, its rates the time
// derivative of its positions and its accelerations that of its rates (checked by central
// differences), continuous across knots, and close to the motion the knots sample (checked
// against the analytic sinusoid they were taken from). Other plans keep the knots' rates.
#include <cmath>

#include <gtest/gtest.h>

#include "mato/control/plan.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

constexpr double kDt = 0.01;
constexpr double kOmega = 12.0;  // rad/s: a fast stroke, 1.7 knots per radian of phase

double joint_angle(int j, double t) { return 0.3 * std::sin(kOmega * t + 0.5 * j); }
double joint_rate(int j, double t) { return 0.3 * kOmega * std::cos(kOmega * t + 0.5 * j); }

// Knots of a sinusoidal joint motion with semi-implicit Euler rates (v_k = (q_k - q_k-1) / dt),
// as the whole-body plans carry them (the first knot at its analytic rate); with `exact_rates`
// every knot at its analytic rate instead.
Plan sinusoidal_plan(bool exact_rates = false) {
  const model::Robot& robot = testing::mini_cheetah();
  const ConfigVector q0 = testing::standing_configuration(robot);
  motion::Trajectory trajectory = testing::standing_trajectory(robot, q0, 0.5, kDt);
  for (std::size_t k = 0; k < trajectory.knots.size(); ++k) {
    motion::TrajectoryKnot& knot = trajectory.knots[k];
    ConfigVector q = q0;
    VelocityVector v = VelocityVector::Zero();
    for (int j = 0; j < kNumJoints; ++j) {
      q[7 + j] += joint_angle(j, knot.time);
      v[6 + j] = (k == 0 || exact_rates)
                     ? joint_rate(j, knot.time)
                     : (joint_angle(j, knot.time) - joint_angle(j, knot.time - kDt)) / kDt;
    }
    knot = testing::make_knot(robot, knot.time, q, v, knot.forces, knot.contacts);
  }
  return testing::make_plan(trajectory);
}

JointVector joints(const ReferencePoint& r) { return r.knot.q.tail<kNumJoints>(); }
JointVector rates(const ReferencePoint& r) { return r.knot.v.tail<kNumJoints>(); }

TEST(PlanJointReference, PassesThroughTheKnots) {
  const Plan plan = sinusoidal_plan();
  ReferencePoint ref;
  for (const motion::TrajectoryKnot& knot : plan.trajectory().knots) {
    plan.sample(knot.time, ref);
    EXPECT_LT((joints(ref) - knot.q.tail<kNumJoints>()).cwiseAbs().maxCoeff(), 1e-12)
        << "t " << knot.time;
  }
}

TEST(PlanJointReference, RatesAndAccelerationsAreDerivativesOfOneCurve) {
  const Plan plan = sinusoidal_plan();
  ReferencePoint a, b, c;
  const double h = 1e-6;
  for (double t = 0.0137; t < plan.end_time() - 0.01; t += 0.0231) {
    plan.sample(t - h, a);
    plan.sample(t, b);
    plan.sample(t + h, c);
    const JointVector rate_fd = (joints(c) - joints(a)) / (2 * h);
    const JointVector acceleration_fd = (rates(c) - rates(a)) / (2 * h);
    EXPECT_LT((rate_fd - rates(b)).cwiseAbs().maxCoeff(), 1e-6) << "t " << t;
    EXPECT_LT((acceleration_fd - b.joint_acceleration).cwiseAbs().maxCoeff(), 1e-3) << "t " << t;
  }
}

TEST(PlanJointReference, RatesAreContinuousAcrossKnots) {
  const Plan plan = sinusoidal_plan();
  ReferencePoint before, after;
  for (std::size_t k = 1; k + 1 < plan.trajectory().knots.size(); ++k) {
    const double t = plan.trajectory().knots[k].time;
    plan.sample(t - 1e-9, before);
    plan.sample(t + 1e-9, after);
    EXPECT_LT((rates(after) - rates(before)).cwiseAbs().maxCoeff(), 1e-5) << "knot " << k;
  }
}

// The knots' own rates lag the motion by half a step (semi-implicit Euler); the reference's
// rates must be the motion's to second order in the step.
TEST(PlanJointReference, FollowsTheSampledMotionToSecondOrder) {
  const Plan plan = sinusoidal_plan();
  ReferencePoint ref;
  double worst_angle = 0.0, worst_rate = 0.0;
  for (double t = 0.02; t < plan.end_time() - 0.02; t += 0.0017) {
    plan.sample(t, ref);
    for (int j = 0; j < kNumJoints; ++j) {
      worst_angle =
          std::max(worst_angle, std::abs(joints(ref)[j] - plan.trajectory().knots[0].q[7 + j] +
                                         joint_angle(j, 0.0) - joint_angle(j, t)));
      worst_rate = std::max(worst_rate, std::abs(rates(ref)[j] - joint_rate(j, t)));
    }
  }
  // Amplitude 0.3 rad, 3.6 rad/s: (omega dt)^2 = 0.0144 of them, with room for the constants.
  EXPECT_LT(worst_angle, 0.3 * 0.0144 * 0.5);
  EXPECT_LT(worst_rate, 3.6 * 0.0144);
}

TEST(PlanJointReference, APlanOfOtherRatesKeepsTheKnotsRates) {
  const Plan plan = sinusoidal_plan(/*exact_rates=*/true);
  const auto& knots = plan.trajectory().knots;
  ReferencePoint ref;
  const double t = knots[7].time + 0.3 * kDt;
  plan.sample(t, ref);
  const JointVector linear =
      0.7 * knots[7].v.tail<kNumJoints>() + 0.3 * knots[8].v.tail<kNumJoints>();
  EXPECT_LT((rates(ref) - linear).cwiseAbs().maxCoeff(), 1e-12);
  const JointVector slope = (knots[8].v.tail<kNumJoints>() - knots[7].v.tail<kNumJoints>()) / kDt;
  EXPECT_LT((ref.joint_acceleration - slope).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace mato::control
