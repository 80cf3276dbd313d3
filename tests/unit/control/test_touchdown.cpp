// Touchdown detection on synthetic knee-velocity traces, and the reference shifting of
// Sec. V-B on a jump-like plan (stance 0-0.3 s, flight 0.3-0.7 s, stance 0.7-1 s).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mato/control/touchdown.hpp"
#include "test_support.hpp"

namespace mato::control {
namespace {

constexpr double kDt = 0.002;  // 500 Hz

TEST(KneeImpactDetector, FindsAStepAndIgnoresSmoothMotionAndNoise) {
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.2);
  KneeImpactDetector d(0.006, 3.0);
  int first = -1;
  for (int k = 0; k < 500; ++k) {
    const double t = k * kDt;
    // A fast smooth swing (amplitude 5 rad/s at 3 Hz: at most 0.6 rad/s change per 6 ms),
    // noise, and at sample 300 an impact that stops the knee by 6 rad/s within 4 ms.
    double qd = 5.0 * std::sin(2 * M_PI * 3 * t) + noise(rng);
    if (k >= 300) qd -= 6.0 * std::min(1.0, (k - 299) / 2.0);
    if (d.update(t, qd) && first < 0) first = k;
  }
  EXPECT_GE(first, 300);
  EXPECT_LE(first, 302);
}

TEST(KneeImpactDetector, NeedsTheChangeWithinTheWindow) {
  KneeImpactDetector d(0.006, 3.0);
  // A ramp of 4 rad/s over 40 ms is not an impact.
  for (int k = 0; k < 40; ++k) EXPECT_FALSE(d.update(k * kDt, 4.0 * k * kDt / 0.04)) << k;
  d.reset();
  EXPECT_FALSE(d.update(0.0, 0.0));
  EXPECT_TRUE(d.update(kDt, -3.5));
}

// Jump plan: joints fixed, contacts as in the twisting jump.
Plan jump_plan(bool trot = false) {
  const model::Robot& robot = testing::mini_cheetah();
  motion::Trajectory traj =
      testing::standing_trajectory(robot, testing::standing_configuration(robot), 1.0, 0.01);
  for (auto& k : traj.knots) {
    for (int leg = 0; leg < kNumLegs; ++leg) {
      bool stance = k.time < 0.3 - 1e-9 || k.time >= 0.7 - 1e-9;
      // Trot-like: the diagonal FR+HL swings 0.3-0.7, then FL+HR swings from 0.7 on.
      if (trot && (leg == 1 || leg == 2)) stance = k.time < 0.7 - 1e-9;
      k.contacts[static_cast<std::size_t>(leg)] = stance;
    }
  }
  return testing::make_plan(traj);
}

// Knee velocity trace of one leg: smooth, with an impact at t_impact.
double knee(double t, double t_impact) {
  return 0.5 * std::sin(5 * t) + (t >= t_impact ? -8.0 : 0.0);
}

TEST(TouchdownHandler, ShiftsEachEarlyLegThenTheBase) {
  const Plan plan = jump_plan();
  TouchdownHandler handler;
  const std::array<double, kNumLegs> impact{0.64, 0.65, 0.66, 0.67};
  double t = 0.0;
  for (; t < 0.8; t += kDt) {
    JointVector qd = JointVector::Zero();
    for (int leg = 0; leg < kNumLegs; ++leg)
      qd[joint_index(leg, kKnee)] = knee(t, impact[static_cast<std::size_t>(leg)]);
    const ReferenceClock& c = handler.update(plan, t, qd, {}, false);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      if (t < impact[l] - 1e-9) {
        EXPECT_NEAR(c.legs[l], t, 1e-12) << "leg " << leg << " t " << t;
      } else if (t < 0.7 - 0.03) {
        // From the impact (within a tick) the leg's clock stands at its touchdown point.
        EXPECT_NEAR(c.legs[l] - t, 0.7 - impact[l], kDt + 1e-9) << "leg " << leg << " t " << t;
      }
    }
    if (t < 0.67 - 1e-9) {
      EXPECT_NEAR(c.base, t, 1e-12) << t;
    }
  }
  // The last leg landed at 0.67: the base jumped to the touchdown point then.
  EXPECT_NEAR(handler.base_shift(), 0.03, kDt + 1e-9);
  EXPECT_EQ(handler.early_touchdowns(), 4);
}

TEST(TouchdownHandler, IgnoresTheTakeoffAndUsesContactFlags) {
  const Plan plan = jump_plan();
  TouchdownHandler handler;
  ContactSet contact{};
  for (double t = 0.0; t < 0.75; t += kDt) {
    JointVector qd = JointVector::Zero();
    // An abrupt knee change right after takeoff (inside the blanking time) is no touchdown.
    for (int leg = 0; leg < kNumLegs; ++leg) qd[joint_index(leg, kKnee)] = t > 0.31 ? 6.0 : 0.0;
    contact.fill(t >= 0.62);  // contact sensing says down at 0.62
    const ReferenceClock& c = handler.update(plan, t, qd, contact, true);
    if (t < 0.62 - 1e-9) {
      EXPECT_NEAR(c.legs[0], t, 1e-12) << t;
    }
  }
  EXPECT_NEAR(handler.leg_shift()[0], 0.08, kDt + 1e-9);
  EXPECT_NEAR(handler.base_shift(), 0.08, kDt + 1e-9);
  // Without sensing the flags are ignored.
  TouchdownHandler blind;
  for (double t = 0.0; t < 0.69; t += kDt)
    blind.update(plan, t, JointVector::Zero(), {true, true, true, true}, false);
  EXPECT_EQ(blind.early_touchdowns(), 0);
}

TEST(TouchdownHandler, ATrotNeverShiftsTheBase) {
  const Plan plan = jump_plan(/*trot=*/true);
  TouchdownHandler handler;
  for (double t = 0.0; t < 0.8; t += kDt) {
    JointVector qd = JointVector::Zero();
    for (int leg : {0, 3}) qd[joint_index(leg, kKnee)] = knee(t, 0.6);
    handler.update(plan, t, qd, {}, false);
  }
  EXPECT_NEAR(handler.leg_shift()[0], 0.1, kDt + 1e-9);
  EXPECT_NEAR(handler.leg_shift()[3], 0.1, kDt + 1e-9);
  EXPECT_EQ(handler.leg_shift()[1], 0.0);
  // All four are down on their clocks at 0.6, but at the early legs' touchdown point (0.7)
  // the plan lifts the other pair: that is no landing, the base keeps the nominal time.
  EXPECT_EQ(handler.base_shift(), 0.0);
}

TEST(TouchdownHandler, DisabledKeepsTheNominalClock) {
  const Plan plan = jump_plan();
  TouchdownSettings s;
  s.enabled = false;
  TouchdownHandler handler(s);
  for (double t = 0.0; t < 0.8; t += kDt) {
    const ReferenceClock& c = handler.update(plan, t, JointVector::Constant(t > 0.6 ? 10.0 : 0.0),
                                             {true, true, true, true}, true);
    EXPECT_TRUE(c.is_uniform());
    EXPECT_EQ(c.base, t);
  }
}

}  // namespace
}  // namespace mato::control
