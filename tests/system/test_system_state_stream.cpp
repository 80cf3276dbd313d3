// A 1 kHz RobotState stream between two processes on the sensor_data profile (best effort,
// keep last 1): every sample that arrives is exactly the one sent with its sequence number,
// in order. Loss and latency are measured and printed (not asserted: they depend on load).
#include <iostream>

#include <gtest/gtest.h>

#include "system_test_env.hpp"

namespace mato::test {
namespace {

TEST(SystemStateStream, OneKilohertzStreamArrivesExactlyAndInOrder) {
  constexpr int kCount = 2000;
  ChildProcess receiver(peer_executable(),
                        {"--timeout-s", "30", "receive-state", "--count", std::to_string(kCount)});
  ChildProcess streamer(peer_executable(), {"--timeout-s", "30", "stream-state", "--count",
                                            std::to_string(kCount), "--rate-hz", "1000"});
  ASSERT_EQ(streamer.read_line(30 * kSecond), "matched");
  ASSERT_EQ(receiver.read_line(30 * kSecond), "ready");
  streamer.write_line("go");

  const auto sent = streamer.read_line(30 * kSecond);
  ASSERT_TRUE(sent.has_value());
  EXPECT_EQ(fields_of(*sent).at("count"), std::to_string(kCount)) << *sent;
  EXPECT_EQ(streamer.wait_exit(10 * kSecond), 0);

  const auto report = receiver.read_line(30 * kSecond);
  ASSERT_TRUE(report.has_value());
  const auto fields = fields_of(*report);
  ASSERT_EQ(fields.at(""), "received") << *report;
  EXPECT_EQ(fields.at("mismatches"), "0");
  EXPECT_EQ(fields.at("out_of_order"), "0");
  EXPECT_EQ(fields.at("rejected"), "0");
  // Best effort may drop a few, but a stream on loopback that loses half is broken.
  EXPECT_GE(std::stoi(fields.at("count")), kCount / 2) << *report;
  EXPECT_EQ(receiver.wait_exit(10 * kSecond), 0);
  std::cout << "1 kHz RobotState: " << *report << "; sender: " << *sent << "\n";
  ::testing::Test::RecordProperty("latency_p50_us", fields.at("p50_us"));
  ::testing::Test::RecordProperty("latency_p99_us", fields.at("p99_us"));
  ::testing::Test::RecordProperty("received", fields.at("count"));
}

}  // namespace
}  // namespace mato::test
