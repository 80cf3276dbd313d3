// Every motion spec in deploy/motions loads against the shipped robots, and the ones the paper
// times carry the paper's timings.
#include <cmath>
#include <filesystem>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "mato/motion/motion_spec_yaml.hpp"

namespace mato::motion {
namespace {

namespace fs = std::filesystem;

const std::string kMotions = std::string(MATO_DEPLOY_DIR) + "/motions";
const std::string kRobots = std::string(MATO_DEPLOY_DIR) + "/robots";

constexpr ContactSet kAll = {true, true, true, true};
constexpr ContactSet kNone = {false, false, false, false};

MotionSpec load(const std::string& name) {
  return load_motion_spec(kMotions + "/" + name + ".yaml", kRobots);
}

std::vector<fs::path> shipped_specs() {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(kMotions)) {
    if (entry.path().extension() == ".yaml") out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ShippedMotions, EverySpecLoadsAndValidates) {
  std::set<std::string> names;
  for (const fs::path& path : shipped_specs()) {
    SCOPED_TRACE(path.string());
    MotionSpec spec;
    ASSERT_NO_THROW(spec = load_motion_spec(path.string(), kRobots));
    EXPECT_EQ(spec.name, path.stem().string());
    EXPECT_FALSE(spec.description.empty());
    EXPECT_EQ(spec.knot_count(), std::lround(spec.duration / spec.options.time_step) + 1);
    // The robot name matches the file name's suffix convention.
    const bool a1_file = path.stem().string().ends_with("_a1");
    EXPECT_EQ(spec.robot, a1_file ? "a1" : "mini_cheetah");
    names.insert(spec.name);
  }
  const std::set<std::string> expected = {"twisting_jump",
                                          "zero_g_reorientation",
                                          "zero_g_reorientation_a1",
                                          "trot",
                                          "canter",
                                          "canter_a1",
                                          "parkour",
                                          "parkour_a1"};
  for (const auto& name : expected)
    EXPECT_TRUE(names.count(name)) << "missing deploy/motions/" << name << ".yaml";
}

TEST(ShippedMotions, TwistingJumpHasThePapersTiming) {
  const MotionSpec spec = load("twisting_jump");
  EXPECT_DOUBLE_EQ(spec.duration, 1.0);
  EXPECT_EQ(spec.contacts.phases(),
            (std::vector<Phase>{{0.0, 0.3, kAll}, {0.3, 0.7, kNone}, {0.7, 1.0, kAll}}));
  EXPECT_DOUBLE_EQ(spec.final.rpy->z(), std::numbers::pi);
  EXPECT_EQ(spec.gravity, Vec3(0.0, 0.0, -9.81));
  EXPECT_FALSE(spec.options.ellipsoid);
  EXPECT_EQ(spec.knot_count(), 101);
}

TEST(ShippedMotions, ZeroGravityReorientation) {
  for (const std::string name : {"zero_g_reorientation", "zero_g_reorientation_a1"}) {
    SCOPED_TRACE(name);
    const MotionSpec spec = load(name);
    EXPECT_DOUBLE_EQ(spec.duration, 2.0);
    EXPECT_EQ(spec.gravity, Vec3::Zero());
    EXPECT_EQ(spec.contacts.phases(), (std::vector<Phase>{{0.0, 2.0, kNone}}));
    EXPECT_TRUE(spec.options.ellipsoid);
    EXPECT_DOUBLE_EQ(spec.final.rpy->z() - spec.initial.rpy->z(), 0.5 * std::numbers::pi);
    EXPECT_FALSE(spec.terrain.supported(0.0, 0.0));
    // Swing feet loosely tracked in the first iteration only; the planner's weight after.
    EXPECT_TRUE(spec.options.first_iteration_tracking[TrackingTerm::FeetSwing].has_value());
    EXPECT_FALSE(spec.options.tracking_in_iteration(2)[TrackingTerm::FeetSwing].has_value());
  }
}

TEST(ShippedMotions, CanterIsARotaryFootfallWithOneFlightPerStride) {
  const MotionSpec mc = load("canter");
  const MotionSpec a1 = load("canter_a1");
  EXPECT_EQ(mc.contacts, a1.contacts);
  EXPECT_DOUBLE_EQ(mc.duration, 1.0);
  // Touchdown order within the first full stride (0.4 - 0.9 s): HL, HR, FR, FL, going round the
  // body.
  std::vector<std::pair<double, int>> landings;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (double t : mc.contacts.touchdowns(leg)) {
      if (t >= 0.4 - 1e-9 && t < 0.9 - 1e-9) landings.emplace_back(t, leg);
    }
  }
  std::sort(landings.begin(), landings.end());
  ASSERT_EQ(landings.size(), 4u);
  EXPECT_EQ(landings[0].second, index(Leg::HL));
  EXPECT_EQ(landings[1].second, index(Leg::HR));
  EXPECT_EQ(landings[2].second, index(Leg::FR));
  EXPECT_EQ(landings[3].second, index(Leg::FL));
  std::vector<Phase> flights;
  for (const Phase& p : mc.contacts.phases()) {
    if (count(p.contacts) == 0) flights.push_back(p);
  }
  EXPECT_EQ(flights, (std::vector<Phase>{{0.32, 0.4, kNone}, {0.82, 0.9, kNone}}));
}

TEST(ShippedMotions, TrotAlternatesDiagonalPairs) {
  const MotionSpec spec = load("trot");
  for (const Phase& p : spec.contacts.phases()) {
    const int n = count(p.contacts);
    EXPECT_TRUE(n == 4 || n == 2) << to_string(p.contacts);
    if (n == 2) {
      EXPECT_EQ(p.contacts[index(Leg::FR)], p.contacts[index(Leg::HL)]);
      EXPECT_EQ(p.contacts[index(Leg::FL)], p.contacts[index(Leg::HR)]);
    }
  }
}

TEST(ShippedMotions, ParkourLandsOnTheInclinesAcrossTheGap) {
  for (const std::string name : {"parkour", "parkour_a1"}) {
    SCOPED_TRACE(name);
    const MotionSpec spec = load(name);
    EXPECT_DOUBLE_EQ(spec.duration, 2.4);
    EXPECT_EQ(spec.terrain.inclines.size(), 2u);
    EXPECT_FALSE(spec.terrain.supported(1.1, 0.0));  // the gap
    ASSERT_EQ(spec.waypoints.size(), 2u);
    for (const Waypoint& w : spec.waypoints) {
      // A landing: every leg touches down at the waypoint, on an incline, within 1 mm of its
      // surface.
      EXPECT_EQ(spec.contacts.contacts(w.time), kAll);
      EXPECT_EQ(spec.contacts.contacts(w.time - 0.01), kNone);
      ASSERT_TRUE(w.pose.feet.has_value());
      for (int leg = 0; leg < kNumLegs; ++leg) {
        const Vec3 foot = w.pose.feet->col(leg);
        const TerrainPoint ground = spec.terrain.at(foot.x(), foot.y());
        EXPECT_TRUE(ground.supported);
        EXPECT_NEAR(foot.z(), ground.height, 1e-3) << leg_name(leg);
        EXPECT_LT(ground.normal.z(), 1.0 - 1e-6)
            << "foot " << leg_name(leg) << " is not on an incline";
      }
      // The trunk sits one standing height along the incline normal from the feet's centre.
      const Vec3 centre = w.pose.feet->rowwise().mean();
      const Vec3 n = spec.terrain.normal(centre.x(), centre.y());
      const double height = (*w.pose.position - centre).dot(n);
      EXPECT_NEAR(height, spec.initial.position->z(), 2e-3);
      EXPECT_NEAR(((*w.pose.position - centre) - height * n).norm(), 0.0, 2e-3);
    }
  }
  EXPECT_EQ(load("parkour").contacts, load("parkour_a1").contacts);
}

}  // namespace
}  // namespace mato::motion
