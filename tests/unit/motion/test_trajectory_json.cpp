#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "mato/motion/trajectory_json.hpp"
#include "test_support.hpp"

namespace mato::motion {
namespace {

using test::message_of;
using test::TempDir;

// Values chosen to stress a text round trip: thirds, subnormals, huge and tiny magnitudes.
Trajectory awkward_trajectory(int knots) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  const auto value = [&]() { return std::ldexp(mantissa(rng), exponent(rng) / 10); };
  Trajectory t;
  t.robot = "a1";
  t.motion = "round \"trip\"";
  for (int i = 0; i < knots; ++i) {
    TrajectoryKnot k;
    k.time = i / 3.0;
    for (Eigen::Index j = 0; j < k.q.size(); ++j) k.q[j] = value();
    const Quat orientation =
        Quat(Eigen::AngleAxisd(0.1 * i + 1.0 / 7.0, Vec3(1.0, -1.0, 0.5).normalized()));
    k.q.segment<4>(3) << orientation.x(), orientation.y(), orientation.z(), orientation.w();
    for (Eigen::Index j = 0; j < k.v.size(); ++j) k.v[j] = value();
    for (Eigen::Index j = 0; j < k.tau.size(); ++j) k.tau[j] = value();
    for (Eigen::Index j = 0; j < k.forces.size(); ++j) k.forces.data()[j] = value();
    for (Eigen::Index j = 0; j < k.h.size(); ++j) k.h[j] = value();
    for (Eigen::Index j = 0; j < k.com.size(); ++j) k.com[j] = value();
    for (Eigen::Index j = 0; j < k.feet.size(); ++j) k.feet.data()[j] = value();
    k.contacts = {i % 2 == 0, i % 3 == 0, true, false};
    t.knots.push_back(k);
  }
  t.knots[0].tau[0] = std::numeric_limits<double>::denorm_min();
  t.knots[0].tau[1] = std::numeric_limits<double>::max();
  t.knots[0].tau[2] = -0.0;
  return t;
}

TEST(TrajectoryJson, RoundTripIsExact) {
  const Trajectory t = awkward_trajectory(25);
  const Trajectory back = trajectory_from_json(trajectory_to_json(t), "memory");
  EXPECT_EQ(back, t);
  EXPECT_TRUE(std::signbit(back.knots[0].tau[2]));
  EXPECT_EQ(trajectory_from_json(trajectory_to_json(t, 2), "memory"), t);  // indented too
}

TEST(TrajectoryJson, ExtraObjectsSuchAsACheckReportAreIgnored) {
  // `mato plan --out` adds mato check's report as a "check" object; the file stays a trajectory.
  const Trajectory t = awkward_trajectory(3);
  std::string text = trajectory_to_json(t);
  ASSERT_EQ(text.back(), '}');
  text.insert(text.size() - 1,
              R"(,"check":{"verdict":"fail","checks":{"joint_effort":{"worst":30.0}}})");
  EXPECT_EQ(trajectory_from_json(text, "memory"), t);
}

TEST(TrajectoryJson, FileRoundTrip) {
  TempDir dir;
  const Trajectory t = awkward_trajectory(4);
  const std::string path = dir.path() + "/plan.json";
  save_trajectory(t, path);
  EXPECT_EQ(load_trajectory(path), t);
  EXPECT_NE(message_of([&] { load_trajectory(dir.path() + "/none.json"); }).find("cannot open"),
            std::string::npos);
}

TEST(TrajectoryJson, LayoutIsColumnar) {
  const auto text = trajectory_to_json(awkward_trajectory(2));
  for (const char* key : {"\"format\":\"mato.trajectory\"", "\"version\":1", "\"time\":[0.0,",
                          "\"contacts\":[[true,true,true,false]"}) {
    EXPECT_NE(text.find(key), std::string::npos) << key;
  }
}

TEST(TrajectoryJson, BadFilesNameTheField) {
  const std::string good = trajectory_to_json(awkward_trajectory(3));
  const auto error_after = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return message_of([&] { trajectory_from_json(text, "plan.json"); });
  };
  EXPECT_NE(error_after("\"tau\":", "\"torque\":").find("plan.json: missing field 'tau'"),
            std::string::npos);
  EXPECT_NE(error_after("\"format\":\"mato.trajectory\"", "\"format\":\"other\"").find("'format'"),
            std::string::npos);
  EXPECT_NE(error_after("\"version\":1", "\"version\":2").find("version"), std::string::npos);
  EXPECT_NE(error_after("[true,true,true,false]", "[1,true,true,false]")
                .find("contacts[0][0]: expected true or false"),
            std::string::npos);
  EXPECT_NE(error_after("\"time\":[0.0,", "\"time\":[\"zero\",").find("time[0]: expected a number"),
            std::string::npos);
  EXPECT_NE(error_after("\"time\":[0.0,", "\"time\":[").find("field 'q' has 3 entries, expected 2"),
            std::string::npos);
  EXPECT_NE(error_after("\"time\":[0.0,", "\"time\":[0.5,").find("knot 1"),
            std::string::npos);  // not increasing
  EXPECT_NE(message_of([] {
              trajectory_from_json("{\"format\": ", "plan.json");
            }).find("plan.json: JSON syntax error"),
            std::string::npos);
  // One number short in q of the first knot.
  std::string text = good;
  const auto q = text.find("\"q\":[[") + 6;
  text.erase(q, text.find(',', q) - q + 1);
  EXPECT_NE(message_of([&] {
              trajectory_from_json(text, "plan.json");
            }).find("q[0]: expected an array of 19 numbers"),
            std::string::npos);
}

}  // namespace
}  // namespace mato::motion
