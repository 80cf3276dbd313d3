#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "mato/motion/trajectory.hpp"
#include "test_support.hpp"

namespace mato::motion {
namespace {

using test::message_of;

// A knot with every field filled from `rng`, the base turned by `yaw` about a fixed tilted axis.
TrajectoryKnot random_knot(std::mt19937& rng, double time, double angle) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const auto fill = [&](auto& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = u(rng);
  };
  TrajectoryKnot k;
  k.time = time;
  fill(k.q);
  const Quat orientation(Eigen::AngleAxisd(angle, Vec3(1.0, 2.0, 3.0).normalized()));
  k.q.segment<4>(3) << orientation.x(), orientation.y(), orientation.z(), orientation.w();
  fill(k.v);
  fill(k.tau);
  fill(k.forces);
  fill(k.h);
  fill(k.com);
  fill(k.feet);
  for (auto& c : k.contacts) c = u(rng) > 0.0;
  return k;
}

Trajectory sample_trajectory() {
  std::mt19937 rng(7);
  Trajectory t;
  t.robot = "mini_cheetah";
  t.motion = "test";
  t.knots = {random_knot(rng, 0.0, 0.1), random_knot(rng, 0.01, 0.4), random_knot(rng, 0.03, 1.3)};
  return t;
}

TEST(Trajectory, InterpolationReproducesTheKnotsExactly) {
  const Trajectory t = sample_trajectory();
  for (const TrajectoryKnot& k : t.knots) EXPECT_EQ(interpolate(t, k.time), k) << "t = " << k.time;
}

TEST(Trajectory, LinearBetweenKnots) {
  const Trajectory t = sample_trajectory();
  const TrajectoryKnot& a = t.knots[1];
  const TrajectoryKnot& b = t.knots[2];
  for (double alpha : {0.25, 0.5, 0.9}) {
    const double time = a.time + alpha * (b.time - a.time);
    const TrajectoryKnot k = interpolate(t, time);
    const auto expect_lerp = [&](const auto& got, const auto& x, const auto& y, const char* what) {
      EXPECT_LT((got - (x + alpha * (y - x))).cwiseAbs().maxCoeff(), 1e-14)
          << what << " at alpha " << alpha;
    };
    EXPECT_DOUBLE_EQ(k.time, time);
    expect_lerp(k.q.head<3>(), a.q.head<3>(), b.q.head<3>(), "base position");
    expect_lerp(k.q.tail<kNumJoints>(), a.q.tail<kNumJoints>(), b.q.tail<kNumJoints>(), "joints");
    expect_lerp(k.v, a.v, b.v, "v");
    expect_lerp(k.tau, a.tau, b.tau, "tau");
    expect_lerp(k.forces, a.forces, b.forces, "forces");
    expect_lerp(k.h, a.h, b.h, "h");
    expect_lerp(k.com, a.com, b.com, "com");
    expect_lerp(k.feet, a.feet, b.feet, "feet");
    EXPECT_EQ(k.contacts, a.contacts);  // held from the knot before
  }
}

TEST(Trajectory, OrientationIsSlerpedAndStaysUnit) {
  const Trajectory t = sample_trajectory();
  const Vec3 axis = Vec3(1.0, 2.0, 3.0).normalized();
  for (int i = 0; i <= 300; ++i) {
    const double time = 0.03 * i / 300.0;
    const TrajectoryKnot k = interpolate(t, time);
    EXPECT_NEAR(k.q.segment<4>(3).norm(), 1.0, 1e-15);
    // Rotations about one axis: slerp is linear in the angle (0.1 -> 0.4 -> 1.3 rad).
    const double angle = time <= 0.01 ? 0.1 + 0.3 * time / 0.01 : 0.4 + 0.9 * (time - 0.01) / 0.02;
    const Quat expected(Eigen::AngleAxisd(angle, axis));
    EXPECT_NEAR(k.orientation().angularDistance(expected), 0.0, 1e-9) << "t = " << time;
  }
}

TEST(Trajectory, SlerpTakesTheShortArcWhateverTheQuaternionSign) {
  Trajectory t = sample_trajectory();
  t.knots.resize(2);
  // Same rotation stored as q and -q: the interpolated orientation must not move.
  t.knots[1].q.segment<4>(3) = -t.knots[0].q.segment<4>(3);
  for (double time : {0.002, 0.005, 0.008}) {
    EXPECT_NEAR(interpolate(t, time).orientation().angularDistance(t.knots[0].orientation()), 0.0,
                1e-12);
  }
}

TEST(Trajectory, ClampsOutsideTheGrid) {
  const Trajectory t = sample_trajectory();
  EXPECT_EQ(interpolate(t, -1.0), t.knots.front());
  EXPECT_EQ(interpolate(t, 5.0), t.knots.back());
  EXPECT_EQ(segment_index(t, -1.0), 0u);
  EXPECT_EQ(segment_index(t, 0.015), 1u);
  EXPECT_EQ(segment_index(t, 0.03), 1u);
  EXPECT_DOUBLE_EQ(t.duration(), 0.03);
  Trajectory single = t;
  single.knots.resize(1);
  EXPECT_EQ(interpolate(single, 0.5), t.knots.front());
}

TEST(Trajectory, ChecksNameTheBadKnot) {
  EXPECT_NO_THROW(check_trajectory(sample_trajectory()));
  Trajectory t = sample_trajectory();
  t.knots[2].time = 0.01;
  EXPECT_NE(message_of([&] { check_trajectory(t); }).find("knot 2: time 0.01 s is not after"),
            std::string::npos);
  t = sample_trajectory();
  t.knots[1].q[5] += 0.1;
  EXPECT_NE(message_of([&] { check_trajectory(t); }).find("knot 1 (t = 0.01 s): base quaternion"),
            std::string::npos);
  t = sample_trajectory();
  t.knots[0].h[4] = std::nan("");
  EXPECT_NE(
      message_of([&] { check_trajectory(t); }).find("knot 0 (t = 0 s) holds a non-finite value"),
      std::string::npos);
  EXPECT_NE(message_of([] { interpolate(Trajectory{}, 0.0); }).find("no knots"), std::string::npos);
}

TEST(Trajectory, DefaultKnotIsAValidIdentityPose) {
  Trajectory t;
  t.knots.resize(1);
  EXPECT_NO_THROW(check_trajectory(t));
  EXPECT_EQ(t.knots[0].orientation().coeffs(), Quat::Identity().coeffs());
}

}  // namespace
}  // namespace mato::motion
