#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "mato/motion/motion_spec_yaml.hpp"
#include "test_support.hpp"

namespace mato::motion {
namespace {

using test::message_of;
using test::TempDir;

// A valid spec; the tests below break one line at a time. Line numbers matter: keep them.
const std::string kValid =
    "robot: mini_cheetah\n"             // 1
    "duration: 1.0\n"                   // 2
    "contacts:\n"                       // 3
    "  FR: [[0.0, 0.3], [0.7, 1.0]]\n"  // 4
    "  FL: [[0.0, 0.3], [0.7, 1.0]]\n"  // 5
    "  HR: [[0.0, 0.3], [0.7, 1.0]]\n"  // 6
    "  HL: [[0.0, 0.3], [0.7, 1.0]]\n"  // 7
    "initial:\n"                        // 8
    "  position: [0.0, 0.0, 0.29]\n"    // 9
    "  rpy: [0.0, 0.0, 0.0]\n"          // 10
    "final:\n"                          // 11
    "  rpy: [0.0, 0.0, 3.14]\n";        // 12

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

class MotionSpecYaml : public ::testing::Test {
 protected:
  MotionSpecYaml() {
    robots_.write("mini_cheetah.yaml", "robot: mini_cheetah\n");
    robots_.write("a1.yaml", "robot: a1\n");
    robots_.write("notes.txt", "not a robot\n");
  }
  MotionSpec parse(const std::string& text) const {
    return parse_motion_spec(YamlNode::load_string(text, "spec.yaml"), robots_.path(), "from_test");
  }
  // The error message of parsing `text`, which must contain every one of `expected`.
  void expect_error(const std::string& text, std::initializer_list<std::string> expected) const {
    const std::string msg = message_of([&] { parse(text); });
    ASSERT_FALSE(msg.empty()) << "no error for:\n" << text;
    for (const auto& part : expected)
      EXPECT_NE(msg.find(part), std::string::npos) << "'" << part << "' not in: " << msg;
  }
  TempDir robots_;
};

TEST_F(MotionSpecYaml, ValidSpecWithDefaults) {
  const MotionSpec spec = parse(kValid);
  EXPECT_EQ(spec.name, "from_test");
  EXPECT_EQ(spec.robot, "mini_cheetah");
  EXPECT_DOUBLE_EQ(spec.duration, 1.0);
  EXPECT_EQ(spec.knot_count(), 101);
  EXPECT_DOUBLE_EQ(spec.knot_time(70), 0.7);
  EXPECT_DOUBLE_EQ(spec.options.time_step, 0.01);
  EXPECT_DOUBLE_EQ(spec.options.friction, 0.6);
  EXPECT_EQ(spec.options.consensus_iterations, 3);
  EXPECT_FALSE(spec.options.ellipsoid);
  EXPECT_EQ(spec.gravity, Vec3(0.0, 0.0, -9.81));
  EXPECT_EQ(spec.terrain, Terrain::flat());
  EXPECT_EQ(*spec.initial.position, Vec3(0.0, 0.0, 0.29));
  EXPECT_EQ(*spec.initial.linear_velocity, Vec3::Zero());  // the start is at rest unless told
  EXPECT_EQ(*spec.initial.angular_velocity, Vec3::Zero());
  EXPECT_FALSE(spec.final.position.has_value());  // the final pose constrains only what it names
  EXPECT_DOUBLE_EQ(spec.final.rpy->z(), 3.14);
  EXPECT_EQ(spec.contacts.stance(index(Leg::HL)), (std::vector<Interval>{{0.0, 0.3}, {0.7, 1.0}}));
  EXPECT_TRUE(spec.waypoints.empty());
}

TEST_F(MotionSpecYaml, EveryFieldIsRead) {
  const std::string text =
      kValid +
      "name: custom\n"
      "description: a test\n"
      "gravity: [0.0, 0.0, -1.62]\n"
      "options: {ellipsoid: true, time_step: 0.02, friction: 0.8, consensus_iterations: 5,\n"
      "          kinematic_box: [0.2, 0.1, 0.125], max_normal_force: 2.5, force_rate: 4000,\n"
      "          swing_clearance: 0.02,\n"
      "          wholebody_tracking: {com: 2.0e5, feet_swing: 0, base_orientation: 50},\n"
      "          first_iteration_tracking: {feet_swing: 100}}\n"
      "terrain:\n"
      "  ground: true\n"
      "  ground_height: -0.1\n"
      "  boxes: [{x: [1.0, 2.0], y: [-0.5, 0.5], height: 0.2}]\n"
      "  inclines: [{x: [3.0, 4.0], y: [-1.0, 1.0], origin: [3.0, 0.0, 0.0], angle: 0.2, heading: 1.0}]\n"
      "  gaps: [{x: [5.0, 6.0], y: [-2.0, 2.0]}]\n"
      "waypoints:\n"
      "  - time: 0.5\n"
      "    position: [0.0, 0.0, 0.5]\n"
      "    angular_velocity: [0.0, 0.0, 6.0]\n"
      "    joints: [0, 1, 2, 0, 1, 2, 0, 1, 2, 0, 1, 2]\n";
  const MotionSpec spec = parse(text);
  EXPECT_EQ(spec.name, "custom");
  EXPECT_EQ(spec.description, "a test");
  EXPECT_EQ(spec.gravity, Vec3(0.0, 0.0, -1.62));
  WholeBodyTracking tracking;
  tracking[TrackingTerm::Com] = 2.0e5;
  tracking[TrackingTerm::FeetSwing] = 0.0;
  tracking[TrackingTerm::BaseOrientation] = 50.0;
  WholeBodyTracking first;
  first[TrackingTerm::FeetSwing] = 100.0;
  EXPECT_EQ(spec.options, (MotionOptions{true, 0.02, 0.8, 5, Vec3(0.2, 0.1, 0.125), 2.5, 4000.0,
                                         0.02, tracking, first}));
  EXPECT_FALSE(spec.options.wholebody_tracking[TrackingTerm::AngularMomentum].has_value());
  // Iteration 1 takes the first-iteration weight where one is set, the others from every
  // iteration's.
  const WholeBodyTracking one = spec.options.tracking_in_iteration(1);
  EXPECT_EQ(one[TrackingTerm::FeetSwing], 100.0);
  EXPECT_EQ(one[TrackingTerm::Com], 2.0e5);
  EXPECT_EQ(one[TrackingTerm::BaseOrientation], 50.0);
  EXPECT_FALSE(one[TrackingTerm::AngularMomentum].has_value());
  EXPECT_EQ(spec.options.tracking_in_iteration(2), tracking);
  EXPECT_EQ(spec.options.tracking_in_iteration(3), tracking);
  // A first-iteration weight of 0 is a weight, not "unset": it switches the term off there.
  WholeBodyTracking off;
  off[TrackingTerm::Com] = 0.0;
  EXPECT_EQ(tracking.overridden_by(off)[TrackingTerm::Com], 0.0);
  EXPECT_EQ(tracking.overridden_by(off)[TrackingTerm::BaseOrientation], 50.0);
  EXPECT_EQ(spec.knot_count(), 51);
  EXPECT_DOUBLE_EQ(spec.terrain.ground_height, -0.1);
  ASSERT_EQ(spec.terrain.boxes.size(), 1u);
  EXPECT_EQ(spec.terrain.boxes[0], (TerrainBox{{1.0, 2.0, -0.5, 0.5}, 0.2}));
  ASSERT_EQ(spec.terrain.inclines.size(), 1u);
  EXPECT_EQ(spec.terrain.inclines[0],
            (TerrainIncline{{3.0, 4.0, -1.0, 1.0}, Vec3(3.0, 0.0, 0.0), 0.2, 1.0}));
  ASSERT_EQ(spec.terrain.gaps.size(), 1u);
  EXPECT_EQ(spec.terrain.gaps[0], (TerrainGap{{5.0, 6.0, -2.0, 2.0}}));
  ASSERT_EQ(spec.waypoints.size(), 1u);
  EXPECT_DOUBLE_EQ(spec.waypoints[0].time, 0.5);
  EXPECT_EQ(*spec.waypoints[0].pose.angular_velocity, Vec3(0.0, 0.0, 6.0));
  EXPECT_DOUBLE_EQ((*spec.waypoints[0].pose.joints)[11], 2.0);
  EXPECT_FALSE(spec.waypoints[0].pose.rpy.has_value());
}

TEST_F(MotionSpecYaml, GravityMustBeFiniteAndBounded) {
  expect_error(kValid + "gravity: [0.0, .nan, -9.81]\n", {"spec.yaml", "gravity", "finite"});
  expect_error(kValid + "gravity: [0.0, 0.0, -.inf]\n", {"spec.yaml", "gravity", "finite"});
  expect_error(kValid + "gravity: [0.0, 0.0, -1.0e300]\n", {"spec.yaml", "gravity", "at most 100"});
  EXPECT_EQ(parse(kValid + "gravity: [0.0, 0.0, -100.0]\n").gravity, Vec3(0.0, 0.0, -100.0));
}

TEST_F(MotionSpecYaml, FileLoadNamesTheFileAndDefaultsTheName) {
  TempDir dir;
  const std::string good = dir.write("hop.yaml", kValid);
  EXPECT_EQ(load_motion_spec(good, robots_.path()).name, "hop");
  const std::string bad =
      dir.write("broken.yaml", replace(kValid, "duration: 1.0", "duration: 1.055"));
  const std::string msg = message_of([&] { load_motion_spec(bad, robots_.path()); });
  EXPECT_NE(msg.find(bad + ":2: duration"), std::string::npos) << msg;
  EXPECT_NE(message_of([&] {
              load_motion_spec(dir.path() + "/absent.yaml", robots_.path());
            }).find("cannot open"),
            std::string::npos);
}

TEST_F(MotionSpecYaml, MalformedYaml) {
  const std::string msg = message_of([&] {
    parse_motion_spec(
        YamlNode::load_string(replace(kValid, "[[0.0, 0.3], [0.7, 1.0]]\n  FL", "[[0.0, 0.3\n  FL"),
                              "spec.yaml"),
        robots_.path(), "x");
  });
  EXPECT_NE(msg.find("spec.yaml:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
  expect_error("- just\n- a list\n", {"spec.yaml:1", "expected a mapping"});
}

TEST_F(MotionSpecYaml, IncompleteSpec) {
  expect_error(replace(kValid, "duration: 1.0\n", ""),
               {"spec.yaml:1", "missing required field 'duration'"});
  expect_error(replace(kValid, "  HL: [[0.0, 0.3], [0.7, 1.0]]\n", ""),
               {"spec.yaml:4: contacts", "'HL'"});
  expect_error(replace(kValid, "  position: [0.0, 0.0, 0.29]\n", ""),
               {"spec.yaml:9: initial", "'position'"});
  expect_error(replace(kValid, "  rpy: [0.0, 0.0, 0.0]\n", ""), {"initial", "'rpy'"});
  expect_error(replace(kValid, "final:\n  rpy: [0.0, 0.0, 3.14]\n", ""),
               {"missing required field 'final'"});
  expect_error(replace(kValid, "  rpy: [0.0, 0.0, 3.14]\n", "  position: [1, 2]\n"),
               {"spec.yaml:12: final.position", "expected 3 numbers, got 2"});
  expect_error(replace(kValid, "duration: 1.0", "duration: fast"),
               {"spec.yaml:2: duration", "expected a number"});
  expect_error(replace(kValid, "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: [[0.0, 0.3, 0.5]]"),
               {"spec.yaml:4: contacts.FR[0]", "expected 2 numbers, got 3"});
  expect_error(replace(kValid, "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: stance"),
               {"spec.yaml:4: contacts.FR", "list of stance intervals"});
}

TEST_F(MotionSpecYaml, UnknownRobotListsTheKnownOnes) {
  expect_error(replace(kValid, "robot: mini_cheetah", "robot: spot"),
               {"spec.yaml:1: robot", "unknown robot 'spot'", "known robots: a1, mini_cheetah"});
  expect_error(replace(kValid, "robot: mini_cheetah", "robot: ../robots/a1"),
               {"unknown robot '../robots/a1'"});
  const std::string msg = message_of([&] {
    parse_motion_spec(YamlNode::load_string(kValid, "spec.yaml"), robots_.path() + "/nowhere", "x");
  });
  EXPECT_NE(msg.find("known robots: none"), std::string::npos) << msg;
}

TEST_F(MotionSpecYaml, ScheduleMustLieInsideTheHorizon) {
  expect_error(replace(kValid, "  HL: [[0.0, 0.3], [0.7, 1.0]]", "  HL: [[0.0, 0.3], [0.7, 1.2]]"),
               {"spec.yaml:7: contacts.HL[1]", "end 1.2 s is beyond the duration 1 s"});
  expect_error(replace(kValid, "  FL: [[0.0, 0.3], [0.7, 1.0]]", "  FL: [[-0.1, 0.3], [0.7, 1.0]]"),
               {"spec.yaml:5: contacts.FL[0]", "start -0.1 s is negative"});
}

TEST_F(MotionSpecYaml, ScheduleMustNotOverlapItself) {
  expect_error(replace(kValid, "  HR: [[0.0, 0.3], [0.7, 1.0]]", "  HR: [[0.0, 0.8], [0.7, 1.0]]"),
               {"spec.yaml:6: contacts.HR[1]", "must not overlap"});
  expect_error(replace(kValid, "  HR: [[0.0, 0.3], [0.7, 1.0]]", "  HR: [[0.0, 0.7], [0.7, 1.0]]"),
               {"spec.yaml:6: contacts.HR[1]", "merge them"});
  expect_error(replace(kValid, "  HR: [[0.0, 0.3], [0.7, 1.0]]", "  HR: [[0.7, 1.0], [0.0, 0.3]]"),
               {"spec.yaml:6: contacts.HR[1]", "time order"});
}

TEST_F(MotionSpecYaml, IntervalEndMustFollowStart) {
  expect_error(replace(kValid, "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: [[0.3, 0.3], [0.7, 1.0]]"),
               {"spec.yaml:4: contacts.FR[0]", "end 0.3 s <= start 0.3 s"});
  expect_error(replace(kValid, "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: [[0.0, 0.3], [0.9, 0.8]]"),
               {"contacts.FR[1]", "end 0.8 s <= start 0.9 s"});
}

TEST_F(MotionSpecYaml, TimeStepMustDivideTheDuration) {
  expect_error(replace(kValid, "duration: 1.0", "duration: 1.005"),
               {"spec.yaml:2: duration", "not a whole number of time steps", "0.01"});
  expect_error(kValid + "options: {time_step: 0.03}\n",
               {"spec.yaml:2: duration", "time_step = 0.03"});
  expect_error(
      replace(kValid, "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: [[0.0, 0.305], [0.7, 1.0]]"),
      {"contacts.FR[0]", "0.305 s is not on the knot grid"});
  expect_error(kValid + "options: {time_step: 0}\n", {"options.time_step", "must be positive"});
  expect_error(kValid + "options: {consensus_iterations: 0}\n",
               {"options.consensus_iterations", "must be in 1..64, got 0"});
  expect_error(kValid + "options: {kinematic_box: [0.2, 0.0, 0.1]}\n",
               {"options.kinematic_box", "positive"});
  expect_error(kValid + "options: {max_normal_force: -1}\n", {"options.max_normal_force"});
  expect_error(kValid + "options: {force_rate: -1}\n", {"options.force_rate", ">= 0 N/s"});
  expect_error(kValid + "options: {force_rate: .inf}\n", {"options.force_rate", "finite"});
  expect_error(kValid + "options: {swing_clearance: 0.5}\n",
               {"options.swing_clearance", "[0, 0.2] m", "0.5"});
  expect_error(kValid + "options: {wholebody_tracking: {feet_swing: -1}}\n",
               {"options.wholebody_tracking.feet_swing", "finite weight >= 0", "-1"});
  expect_error(kValid + "options: {wholebody_tracking: {com: .nan}}\n",
               {"options.wholebody_tracking.com"});
  expect_error(kValid + "options: {wholebody_tracking: {feet: 10}}\n",
               {"unknown field 'feet'", "feet_swing", "base_orientation"});
  expect_error(kValid + "options: {first_iteration_tracking: {feet_swing: -5}}\n",
               {"options.first_iteration_tracking.feet_swing", "finite weight >= 0", "-5"});
  expect_error(kValid + "options: {first_iteration_tracking: {swing: 10}}\n",
               {"unknown field 'swing'", "feet_swing"});
  expect_error(kValid + "options: {friction: -0.5}\n", {"options.friction", "must be positive"});
}

TEST_F(MotionSpecYaml, UnknownKeysAreNamedWhereTheyAre) {
  expect_error(kValid + "durtion: 2.0\n",
               {"spec.yaml:13: durtion", "unknown field 'durtion'", "allowed:"});
  expect_error(kValid + "options:\n  tme_step: 0.02\n",
               {"spec.yaml:14: options.tme_step", "unknown field 'tme_step'"});
  expect_error(replace(kValid, "  HL: [[0.0, 0.3], [0.7, 1.0]]", "  RR: [[0.0, 0.3], [0.7, 1.0]]"),
               {"spec.yaml:7: contacts.RR", "unknown field 'RR'", "FR, FL, HR, HL"});
  expect_error(replace(kValid, "  rpy: [0.0, 0.0, 3.14]", "  yaw: 3.14"),
               {"spec.yaml:12: final.yaw", "unknown field 'yaw'"});
  expect_error(kValid + "terrain:\n  boxes: [{x: [0, 1], y: [0, 1], hieght: 0.2}]\n",
               {"spec.yaml:14: terrain.boxes[0].hieght", "unknown field 'hieght'"});
  expect_error(kValid + "terrain:\n  stairs: []\n",
               {"spec.yaml:14: terrain.stairs", "unknown field"});
}

TEST_F(MotionSpecYaml, TerrainIsValidated) {
  expect_error(kValid + "terrain:\n  gaps: [{x: [2.0, 1.0], y: [0, 1]}]\n",
               {"spec.yaml:14: terrain.gaps[0].x", "min < max"});
  expect_error(
      kValid + "terrain:\n  inclines: [{x: [0, 1], y: [0, 1], origin: [0, 0, 0], angle: 1.6}]\n",
      {"terrain.inclines[0].angle", "(-pi/2, pi/2)"});
  expect_error(kValid + "terrain:\n  inclines: [{x: [0, 1], y: [0, 1], angle: 0.2}]\n",
               {"terrain.inclines[0]", "missing required field 'origin'"});
}

TEST_F(MotionSpecYaml, WaypointsAreValidated) {
  expect_error(kValid + "waypoints:\n  - {time: 1.0, rpy: [0, 0, 1]}\n",
               {"spec.yaml:14: waypoints[0].time", "strictly inside"});
  expect_error(kValid + "waypoints:\n  - {time: 0.505, rpy: [0, 0, 1]}\n",
               {"waypoints[0].time", "knot grid"});
  expect_error(
      kValid + "waypoints:\n  - {time: 0.6, rpy: [0, 0, 1]}\n  - {time: 0.5, rpy: [0, 0, 1]}\n",
      {"spec.yaml:15: waypoints[1].time", "must increase"});
  expect_error(kValid + "waypoints:\n  - {time: 0.5}\n", {"waypoints[0]", "constrains nothing"});
  expect_error(kValid + "waypoints:\n  - {rpy: [0, 0, 1]}\n",
               {"waypoints[0]", "missing required field 'time'"});
  expect_error(kValid + "waypoints:\n  - {time: 0.5, joints: [0, 1]}\n",
               {"waypoints[0].joints", "expected 12 numbers"});
}

TEST_F(MotionSpecYaml, StanceFeetMustBeOnTheTerrain) {
  const std::string feet =
      "  feet:\n"
      "    FR: [0.19, -0.115, 0.0]\n"   // 12
      "    FL: [0.19, 0.115, 0.0]\n"    // 13
      "    HR: [-0.19, -0.115, 0.0]\n"  // 14
      "    HL: [-0.19, 0.115, 0.0]\n";  // 15
  const std::string with_feet = replace(kValid, "final:\n", feet + "final:\n");
  EXPECT_TRUE(parse(with_feet).initial.feet.has_value());
  EXPECT_DOUBLE_EQ(parse(with_feet).initial.feet->col(index(Leg::HR)).x(), -0.19);
  expect_error(replace(with_feet, "FL: [0.19, 0.115, 0.0]", "FL: [0.19, 0.115, 0.05]"),
               {"spec.yaml:13: initial.feet.FL", "in stance at t = 0 s", "z = 0.05 m",
                "height at (0.19, 0.115) is 0 m"});
  expect_error(with_feet + "terrain:\n  gaps: [{x: [0.1, 0.3], y: [-1, 1]}]\n",
               {"spec.yaml:12: initial.feet.FR", "no support"});
  // A swing foot above the ground is fine.
  EXPECT_NO_THROW(parse(replace(
      replace(with_feet, "  HL: [[0.0, 0.3], [0.7, 1.0]]", "  HL: [[0.1, 0.3], [0.7, 1.0]]"),
      "HL: [-0.19, 0.115, 0.0]", "HL: [-0.19, 0.115, 0.05]")));
  expect_error(replace(replace(with_feet, "  HL: [[0.0, 0.3], [0.7, 1.0]]",
                               "  HL: [[0.1, 0.3], [0.7, 1.0]]"),
                       "HL: [-0.19, 0.115, 0.0]", "HL: [-0.19, 0.115, -0.05]"),
               {"spec.yaml:15: initial.feet.HL", "in swing", "below the terrain"});
  expect_error(replace(with_feet, "    HL: [-0.19, 0.115, 0.0]\n", ""), {"initial.feet", "'HL'"});
}

TEST(KnownRobots, ListsYamlStemsSorted) {
  TempDir dir;
  dir.write("mini_cheetah.yaml", "");
  dir.write("a1.yaml", "");
  dir.write("a1.urdf", "");
  EXPECT_EQ(known_robots(dir.path()), (std::vector<std::string>{"a1", "mini_cheetah"}));
  EXPECT_TRUE(known_robots(dir.path() + "/missing").empty());
}

TEST(QuaternionFromRpy, MatchesTheZyxConvention) {
  // First and last columns of Rz(y) Ry(p) Rx(r), written out by hand.
  const double r = 0.1, p = -0.2, y = 0.3;
  const Mat3 R = quaternion_from_rpy(Vec3(r, p, y)).toRotationMatrix();
  const Vec3 first(std::cos(y) * std::cos(p), std::sin(y) * std::cos(p), -std::sin(p));
  const Vec3 last(std::cos(y) * std::sin(p) * std::cos(r) + std::sin(y) * std::sin(r),
                  std::sin(y) * std::sin(p) * std::cos(r) - std::cos(y) * std::sin(r),
                  std::cos(p) * std::cos(r));
  EXPECT_LT((R.col(0) - first).norm(), 1e-15);
  EXPECT_LT((R.col(2) - last).norm(), 1e-15);
  // A pure yaw of pi turns +x into -x.
  EXPECT_LT(
      (quaternion_from_rpy(Vec3(0, 0, std::numbers::pi)) * Vec3::UnitX() + Vec3::UnitX()).norm(),
      1e-15);
}

// Plan size is bounded where a spec is read, so local planning cannot run away (60,001 knots
// once ran to the machine's 4 GB cap) and every spec that loads fits a Trajectory sample.
TEST_F(MotionSpecYaml, KnotsAndIterationsAreBounded) {
  const std::string long_spec =
      replace(replace(replace(replace(replace(kValid, "duration: 1.0", "duration: 600.0"),
                                      "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: [[0.0, 600.0]]"),
                              "  FL: [[0.0, 0.3], [0.7, 1.0]]", "  FL: [[0.0, 600.0]]"),
                      "  HR: [[0.0, 0.3], [0.7, 1.0]]", "  HR: [[0.0, 600.0]]"),
              "  HL: [[0.0, 0.3], [0.7, 1.0]]", "  HL: [[0.0, 600.0]]");
  expect_error(long_spec, {"spec.yaml:2: duration", "gives 60001 knots, at most 1024 are allowed"});
  // 10.23 s at 0.01 s is 1024 knots: the most there may be.
  const std::string at_most =
      replace(replace(replace(replace(replace(kValid, "duration: 1.0", "duration: 10.23"),
                                      "  FR: [[0.0, 0.3], [0.7, 1.0]]", "  FR: [[0.0, 10.23]]"),
                              "  FL: [[0.0, 0.3], [0.7, 1.0]]", "  FL: [[0.0, 10.23]]"),
                      "  HR: [[0.0, 0.3], [0.7, 1.0]]", "  HR: [[0.0, 10.23]]"),
              "  HL: [[0.0, 0.3], [0.7, 1.0]]", "  HL: [[0.0, 10.23]]");
  EXPECT_EQ(parse(at_most).knot_count(), 1024);
  expect_error(kValid + "options: {consensus_iterations: 65}\n",
               {"spec.yaml:13: options.consensus_iterations", "must be in 1..64, got 65"});
  expect_error(kValid + "options: {consensus_iterations: 2147483647}\n",
               {"must be in 1..64, got 2147483647"});
  EXPECT_EQ(parse(kValid + "options: {consensus_iterations: 64}\n").options.consensus_iterations,
            64);
}

}  // namespace
}  // namespace mato::motion
