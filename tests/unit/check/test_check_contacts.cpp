// Foot checks against feet moved by known distances (inverse kinematics in the test support):
// raised stance feet, a landing above the ground, a sliding foot, swing feet in the ground on
// flat ground and on an incline, a gap with no floor, and the sphere distance itself.
#include <cmath>

#include "mato/check/contact_checks.hpp"
#include "mato/check/force_checks.hpp"
#include "mato/check/terrain_distance.hpp"
#include "mato/model/center_of_mass.hpp"
#include "mato/model/configuration.hpp"
#include "test_check_support.hpp"

namespace mato::check::test {
namespace {

double weight() { return model::total_mass(mini_cheetah().model) * 9.81; }

// The standing plan with leg `leg`'s foot moved by `offset` at every knot, rebalanced.
motion::Trajectory plan_with_foot(int leg, const Vec3& offset, const motion::ContactSet& contacts,
                                  int knots = 11) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, knots);
  const motion::ConfigVector q = move_foot(robot, standing_q(robot), leg, offset);
  for (auto& knot : plan.knots) {
    const double t = knot.time;
    balance(robot, q, Vec3(0, 0, -9.81), contacts, knot);
    knot.time = t;
  }
  return plan;
}

TEST(CheckContacts, SphereDistanceOnFlatGroundAndOnAnIncline) {
  const motion::Terrain flat = motion::Terrain::flat(0.1);
  EXPECT_NEAR(sphere_distance(flat, Vec3(1, 2, 0.15), 0.02).distance, 0.03, 1e-15);
  // Incline of 0.3 rad rising along +x through the origin: the point-plane distance of the
  // centre is n . (c - origin) - r, whatever the point under it.
  motion::Terrain slope = motion::Terrain::none();
  motion::TerrainIncline incline;
  incline.area = {-5, 5, -5, 5};
  incline.angle = 0.3;
  slope.inclines.push_back(incline);
  const Vec3 c(0.7, 0.1, 0.4);
  const SurfaceDistance d = sphere_distance(slope, c, 0.02);
  EXPECT_TRUE(d.supported);
  EXPECT_NEAR(d.distance, incline.normal().dot(c - incline.origin) - 0.02, 1e-15);
  EXPECT_FALSE(sphere_distance(slope, Vec3(6, 0, 0), 0.02).supported);
}

TEST(CheckContacts, FootVelocityIsTheDerivativeOfTheFootPosition) {
  // J v of compute_kinematics against a central difference of the foot positions along
  // q (+) eps v (the configuration flow of v).
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 2);
  motion::TrajectoryKnot& knot = plan.knots[0];
  knot.q.head<3>() << 0.1, -0.2, 0.35;
  knot.q.segment<4>(3) = Quat(Eigen::AngleAxisd(0.3, Vec3(1, 2, 3).normalized())).coeffs();
  knot.v << 0.3, -0.1, 0.2, 0.7, -0.5, 0.4, 1, -2, 3, 0.5, 1.5, -0.7, -1, 2, 0.3, 0.8, -0.2, 1.1;
  const CheckModel cm = make_check_model(robot, stand_spec(robot, 2));
  CheckData data(cm);
  compute_kinematics(cm, data, plan);
  const double eps = 1e-6;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const VecX q = VecX(knot.q), v = VecX(knot.v);
    const motion::ConfigVector plus = model::integrate(robot.model, q, v, eps);
    const motion::ConfigVector minus = model::integrate(robot.model, q, v, -eps);
    const Vec3 fd =
        (foot_position(robot, plus, leg) - foot_position(robot, minus, leg)) / (2 * eps);
    EXPECT_LT((Vec3(data.knots[0].foot_velocity.col(leg)) - fd).norm(), 1e-7) << leg;
  }
}

TEST(CheckContacts, StanceFootRaisedThreeMillimetres) {
  // 3 mm: inside the 5 mm stance band, so stance_distance reports 3 mm and passes.
  const motion::Trajectory plan = plan_with_foot(2, Vec3(0, 0, 0.003), {true, true, true, true});
  CheckReport report = check_plan(mini_cheetah(), stand_spec(mini_cheetah(), 11), plan);
  const CheckResult& r = report[CheckKind::StanceDistance];
  EXPECT_NEAR(r.worst, 0.003, 2e-6);
  EXPECT_EQ(r.where, "HR");
  EXPECT_TRUE(r.passed());
  EXPECT_TRUE(report.passed()) << format_table(report);
}

TEST(CheckContacts, StanceFootRaisedSixMillimetresFails) {
  const motion::Trajectory plan = plan_with_foot(1, Vec3(0, 0, 0.006), {true, true, true, true});
  const CheckReport report = check_plan(mini_cheetah(), stand_spec(mini_cheetah(), 11), plan);
  const CheckResult& r = report[CheckKind::StanceDistance];
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.worst, 0.006, 2e-6);
  EXPECT_EQ(r.bound, 0.005);
  EXPECT_EQ(r.where, "FL");
  EXPECT_EQ(r.violations, 11);
  EXPECT_EQ(report.failed_count(), 1) << format_table(report);
}

TEST(CheckContacts, LandingThreeMillimetresAboveTheGroundFails) {
  // FR swings for knots 0-4 and lands at knot 5, 3 mm up: the 1 mm landing band catches it.
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = plan_with_foot(0, Vec3(0, 0, 0.003), {true, true, true, true});
  const motion::Trajectory swing = plan_with_foot(0, Vec3(0, 0, 0.003), {false, true, true, true});
  for (int k = 0; k < 5; ++k) plan.knots[k] = swing.knots[k];
  motion::MotionSpec spec = stand_spec(robot, 11);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  for (auto& leg : intervals) leg.push_back({0.0, 0.1});
  intervals[0] = {{0.05, 0.1}};
  spec.contacts = motion::ContactSchedule(intervals, 0.1, 0.01);
  const CheckReport report = check_plan(robot, spec, plan);
  const CheckResult& r = report[CheckKind::LandingDistance];
  EXPECT_FALSE(r.passed()) << format_table(report);
  EXPECT_NEAR(r.worst, 0.003, 2e-6);
  EXPECT_EQ(r.knot, 5);
  EXPECT_EQ(r.samples, 1);
  EXPECT_TRUE(report[CheckKind::Schedule].passed());
}

TEST(CheckContacts, SlidingFootFailsTheDriftButNotTheSpeed) {
  // HL slides 15 mm along x over 1 s at 0.015 m/s: drift 15 mm > 10 mm, speed well below 0.1.
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 101);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    plan.knots[k].q =
        move_foot(robot, standing_q(robot), 3, Vec3(0.015 * plan.knots[k].time, 0, 0));
  }
  velocities_from_positions(robot, plan);
  const CheckReport report = check_plan(robot, stand_spec(robot, 101), plan);
  const CheckResult& drift = report[CheckKind::StanceDrift];
  EXPECT_FALSE(drift.passed());
  EXPECT_NEAR(drift.worst, 0.015, 1e-9);
  EXPECT_EQ(drift.knot, 100);
  EXPECT_EQ(drift.where, "HL");
  const CheckResult& speed = report[CheckKind::StanceSpeed];
  EXPECT_TRUE(speed.passed());
  EXPECT_NEAR(speed.worst, 0.015, 1e-6);  // J v of the difference velocity: the slide rate
}

TEST(CheckContacts, FastSlideFailsTheSpeed) {
  // FR slides 8 mm along y in 0.04 s: 0.2 m/s > 0.1 m/s, the drift still inside 1 cm.
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 5);
  for (std::size_t k = 0; k < plan.size(); ++k) {
    plan.knots[k].q = move_foot(robot, standing_q(robot), 0, Vec3(0, 0.2 * plan.knots[k].time, 0));
  }
  velocities_from_positions(robot, plan);
  const CheckReport report = check_plan(robot, stand_spec(robot, 5), plan);
  EXPECT_FALSE(report[CheckKind::StanceSpeed].passed());
  EXPECT_NEAR(report[CheckKind::StanceSpeed].worst, 0.2, 1e-3);
  EXPECT_TRUE(report[CheckKind::StanceDrift].passed());
  EXPECT_NEAR(report[CheckKind::StanceDrift].worst, 0.008, 1e-9);
}

TEST(CheckContacts, SwingFootTwoMillimetresIntoFlatGround) {
  const motion::Trajectory plan = plan_with_foot(0, Vec3(0, 0, -0.002), {false, true, true, true});
  motion::MotionSpec spec = stand_spec(mini_cheetah(), 11);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  for (int leg = 1; leg < kNumLegs; ++leg) intervals[leg].push_back({0.0, 0.1});
  spec.contacts = motion::ContactSchedule(intervals, 0.1, 0.01);
  const CheckReport report = check_plan(mini_cheetah(), spec, plan);
  const CheckResult& r = report[CheckKind::SwingClearance];
  EXPECT_FALSE(r.passed());
  EXPECT_NEAR(r.worst, -0.002, 2e-6);
  EXPECT_EQ(r.where, "FR");
  EXPECT_EQ(r.bound, -1e-9);  // zero up to round-off
}

TEST(CheckContacts, SwingFootTwoMillimetresIntoAnIncline) {
  // An incline of 0.25 rad under FR, placed so that the sphere reaches 2 mm into it
  // (perpendicular distance of the centre = radius - 2 mm).
  const auto& robot = mini_cheetah();
  const Vec3 c = foot_position(robot, standing_q(robot), 0);
  const double r = robot.config.foot_radius, angle = 0.25;
  motion::TerrainIncline incline;
  incline.area = {c.x() - 0.05, c.x() + 0.05, c.y() - 0.05, c.y() + 0.05};
  incline.angle = angle;
  incline.heading = 0.0;
  incline.origin = c - incline.normal() * (r - 0.002);  // the plane point nearest the centre
  motion::MotionSpec spec = stand_spec(robot, 11);
  spec.terrain.inclines.push_back(incline);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  for (int leg = 1; leg < kNumLegs; ++leg) intervals[leg].push_back({0.0, 0.1});
  spec.contacts = motion::ContactSchedule(intervals, 0.1, 0.01);
  motion::Trajectory plan = standing_plan(robot, 11);
  for (auto& knot : plan.knots) {
    const double t = knot.time;
    balance(robot, knot.q, Vec3(0, 0, -9.81), {false, true, true, true}, knot);
    knot.time = t;
  }
  const CheckReport report = check_plan(robot, spec, plan);
  const CheckResult& res = report[CheckKind::SwingClearance];
  EXPECT_FALSE(res.passed());
  EXPECT_NEAR(res.worst, -0.002, 1e-12);
  // The vertical gap minus the radius would say (r - 2 mm) / cos(a) - r = -1.44 mm instead.
  const double vertical = c.z() - spec.terrain.height(c.x(), c.y()) - r;
  EXPECT_NEAR(vertical, (r - 0.002) / std::cos(angle) - r, 1e-12);
  EXPECT_GT(std::abs(vertical - res.worst), 5e-4);
}

TEST(CheckContacts, SwingFootInAGapIsJudgedAgainstItsRim) {
  const auto& robot = mini_cheetah();
  const Vec3 c = foot_position(robot, standing_q(robot), 0);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  for (int leg = 1; leg < kNumLegs; ++leg) intervals[leg].push_back({0.0, 0.1});
  // FR, the only swing foot, 5 cm below the ground level inside a gap.
  const motion::Trajectory plan = plan_with_foot(0, Vec3(0, 0, -0.05), {false, true, true, true});
  const double r = robot.config.foot_radius;
  for (const double rim : {0.05, 0.01}) {
    motion::MotionSpec spec = stand_spec(robot, 11);
    spec.contacts = motion::ContactSchedule(intervals, 0.1, 0.01);
    spec.terrain.gaps.push_back({{c.x() - 0.1, c.x() + rim, c.y() - 0.1, c.y() + 0.1}});
    const CheckReport report = check_plan(robot, spec, plan);
    const CheckResult& result = report[CheckKind::SwingClearance];
    ASSERT_TRUE(result.applies()) << "a foot in a gap can still clip its rim";
    // Nearest terrain: the rim's wall, `rim` away along +x (the sphere's centre is 3.1 cm
    // below the ground level).
    EXPECT_NEAR(result.worst, rim - r, 1e-6) << "rim " << rim;
    EXPECT_EQ(result.passed(), rim > r) << "rim " << rim;
  }
}

TEST(CheckForces, ForceOutsideTheConeByFiveNewtons) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  // HR at knot 3: tangential 0.6 f_n + 5 N along y; the residual and other checks are not asked.
  Vec3 f = plan.knots[3].forces.col(2);
  const double fn = f.z();
  f.x() = 0.0;
  f.y() = 0.6 * fn + 5.0;
  plan.knots[3].forces.col(2) = f;
  const ForceResults results = [&] {
    const CheckModel cm = make_check_model(robot, stand_spec(robot, 11));
    CheckData data(cm);
    compute_kinematics(cm, data, plan);
    return check_forces(cm, data, plan);
  }();
  EXPECT_FALSE(results.cone.passed());
  EXPECT_NEAR(results.cone.worst, 5.0, 1e-9);
  EXPECT_EQ(results.cone.knot, 3);
  EXPECT_EQ(results.cone.where, "HR");
  EXPECT_NEAR(results.cone.bound, 0.01 * weight(), 1e-12);
  EXPECT_EQ(results.cone.violations, 1);
  EXPECT_TRUE(results.normal.passed());
}

TEST(CheckForces, PullingFootAndLoadedSwingFoot) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[2].forces.col(1) = Vec3(0, 0, -2.0);  // pulls on the ground: f_n = -2 N
  plan.knots[6].contacts[3] = false;               // HL swings with its 20 N still on
  const CheckModel cm = make_check_model(robot, stand_spec(robot, 11));
  CheckData data(cm);
  compute_kinematics(cm, data, plan);
  const ForceResults results = check_forces(cm, data, plan);
  EXPECT_FALSE(results.normal.passed());
  EXPECT_NEAR(results.normal.worst, -2.0, 1e-12);
  EXPECT_EQ(results.normal.where, "FL");
  EXPECT_FALSE(results.liftoff.passed());
  EXPECT_NEAR(results.liftoff.worst, plan.knots[6].forces.col(3).norm(), 1e-12);
  EXPECT_EQ(results.liftoff.knot, 6);
  EXPECT_EQ(results.liftoff.samples, 1);
}

// With a force_rate in the spec, a stance force's per-axis step between knots is judged against
// rate x dt (+1 % of the weight); without one the step is only named in the note. The standing
// plan's forces are constant: every step 0 but the ones put in by hand.
TEST(CheckForces, ForceStepAgainstTheSpecsRate) {
  const auto& robot = mini_cheetah();
  motion::Trajectory plan = standing_plan(robot, 11);
  plan.knots[4].forces.col(0).x() += 30.0;  // FR: +30 N along x at knot 4, back at knot 5
  motion::MotionSpec spec = stand_spec(robot, 11);
  const auto judge = [&](const motion::MotionSpec& s) {
    CheckResult out = make_result(CheckKind::ForceStep, Sense::AtMost, "N");
    check_force_steps(make_check_model(robot, s), plan, out);
    return out;
  };
  const CheckResult unjudged = judge(spec);
  EXPECT_FALSE(unjudged.applies());
  EXPECT_EQ(unjudged.note, "no force_rate: worst 30 N, knot 4 FR");
  spec.options.force_rate = 2000.0;  // 20 N per 10 ms step
  const CheckResult judged = judge(spec);
  EXPECT_FALSE(judged.passed());
  EXPECT_EQ(judged.violations, 2);  // up at knot 4, down at knot 5
  EXPECT_NEAR(judged.worst, 30.0, 1e-9);
  EXPECT_NEAR(judged.bound, 20.0 + 0.01 * weight(), 1e-9);
  EXPECT_EQ(judged.where, "FR");
  spec.options.force_rate = 3000.0;  // 30 N per step: within the 1 % of the weight beyond
  EXPECT_TRUE(judge(spec).passed());
  // A lift-off ends the stance at rate x dt too: HL leaves at knot 7 with its standing force.
  plan.knots[4].forces.col(0).x() -= 30.0;
  for (std::size_t k = 7; k < plan.size(); ++k) plan.knots[k].contacts[3] = false;
  spec.options.force_rate = 100.0;  // 1 N per step: HL's ~22 N does not come down in one
  const CheckResult lifting = judge(spec);
  EXPECT_EQ(lifting.violations, 1);
  EXPECT_EQ(lifting.knot, 7);
  EXPECT_EQ(lifting.where, "HL");
  EXPECT_NEAR(lifting.worst, plan.knots[6].forces.col(3).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace mato::check::test

namespace mato::check::test {
namespace {

// The first swing knot holds the lift-off point, which ends the stance: a foot 2 mm into the
// ground there is judged with the stance band (passes), not as a swing foot.
TEST(CheckContacts, TheLiftOffKnotBelongsToTheStance) {
  const motion::Trajectory base = plan_with_foot(0, Vec3(0, 0, -0.002), {false, true, true, true});
  motion::Trajectory plan = base;
  for (std::size_t k = 0; k < plan.size(); ++k) plan.knots[k].contacts[0] = k < 5;
  // FR stands until knot 4, lifts off at knot 5; the foot sits 2 mm deep at every knot.
  motion::MotionSpec spec = stand_spec(mini_cheetah(), 11);
  std::array<std::vector<motion::Interval>, kNumLegs> intervals;
  for (int leg = 1; leg < kNumLegs; ++leg) intervals[leg].push_back({0.0, 0.1});
  intervals[0].push_back({0.0, 0.05});
  spec.contacts = motion::ContactSchedule(intervals, 0.1, 0.01);
  const CheckReport report = check_plan(mini_cheetah(), spec, plan);
  const CheckResult& swing = report[CheckKind::SwingClearance];
  EXPECT_FALSE(swing.passed());  // knots 6.. are swing and 2 mm deep
  EXPECT_GE(swing.knot, 6);
  EXPECT_TRUE(report[CheckKind::StanceDistance].passed());  // 2 mm is inside the 5 mm band
}

}  // namespace
}  // namespace mato::check::test
