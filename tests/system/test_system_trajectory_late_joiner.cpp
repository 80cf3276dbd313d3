// Two processes exchange a full 240-knot Trajectory over DDS on the loopback profile. The
// writer publishes first; the reader process starts only afterwards and must still get it
// (transient-local), bit for bit. The writer then stops cleanly on SIGTERM.
#include <csignal>
#include <iostream>

#include <gtest/gtest.h>

#include "system_test_env.hpp"

namespace mato::test {
namespace {

TEST(SystemTrajectory, LateJoiningProcessReceivesTheLatchedPlanExactly) {
  ChildProcess writer(peer_executable(),
                      {"publish-trajectory", "--plan-id", "4242", "--knots", "240"});
  const auto published = writer.read_line(30 * kSecond);
  ASSERT_TRUE(published.has_value()) << "the writer never published";
  ASSERT_EQ(*published, "published 240");

  // Started after the sample was written: only durability can bring it.
  ChildProcess reader(peer_executable(), {"--timeout-s", "30", "receive-trajectory", "--plan-id",
                                          "4242", "--knots", "240"});
  const auto received = reader.read_line(40 * kSecond);
  ASSERT_TRUE(received.has_value()) << "the reader printed nothing";
  const auto fields = fields_of(*received);
  EXPECT_EQ(fields.at(""), "received") << *received;
  EXPECT_EQ(fields.at("knots"), "240");
  EXPECT_EQ(fields.at("match"), "1");
  EXPECT_EQ(reader.wait_exit(10 * kSecond), 0);
  std::cout << "late-joiner delivery (reader process start to full plan): " << fields.at("after_ms")
            << " ms\n";
  ::testing::Test::RecordProperty("late_joiner_ms", fields.at("after_ms"));

  writer.send_signal(SIGTERM);
  EXPECT_EQ(writer.wait_exit(10 * kSecond), 0) << "the writer did not stop cleanly on SIGTERM";
}

TEST(SystemTrajectory, AReaderWaitingForAnotherPlanTimesOutCleanly) {
  ChildProcess writer(peer_executable(), {"publish-trajectory", "--plan-id", "1", "--knots", "10"});
  ASSERT_EQ(writer.read_line(30 * kSecond), "published 10");
  ChildProcess reader(peer_executable(),
                      {"--timeout-s", "1", "receive-trajectory", "--plan-id", "2"});
  const auto line = reader.read_line(20 * kSecond);
  ASSERT_TRUE(line.has_value());
  EXPECT_EQ(fields_of(*line).at(""), "timeout");
  EXPECT_EQ(reader.wait_exit(10 * kSecond), 3);
  writer.send_signal(SIGINT);
  EXPECT_EQ(writer.wait_exit(10 * kSecond), 0);
}

}  // namespace
}  // namespace mato::test
