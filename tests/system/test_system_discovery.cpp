// Sixteen participants in sixteen processes on one machine discover each other over the
// loopback profile (unicast, no multicast on lo) and each receives the other fifteen's
// latched announcement; then all stop cleanly on SIGTERM.
#include <algorithm>
#include <csignal>
#include <iostream>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "system_test_env.hpp"

namespace mato::test {
namespace {

TEST(SystemDiscovery, SixteenProcessesFindEachOther) {
  constexpr int kPeers = 16;
  const Nanoseconds start = monotonic_ns();
  std::vector<std::unique_ptr<ChildProcess>> peers;
  for (int i = 0; i < kPeers; ++i)
    peers.push_back(std::make_unique<ChildProcess>(
        peer_executable(),
        std::vector<std::string>{"--timeout-s", "60", "discover", "--index", std::to_string(i),
                                 "--expect", std::to_string(kPeers)}));
  double slowest_ms = 0.0;
  for (int i = 0; i < kPeers; ++i) {
    const auto line = peers[i]->read_line(90 * kSecond);
    ASSERT_TRUE(line.has_value()) << "peer " << i << " printed nothing";
    const auto fields = fields_of(*line);
    ASSERT_EQ(fields.at(""), "discovered") << "peer " << i << ": " << *line;
    EXPECT_GE(std::stoi(fields.at("participants")), kPeers);
    EXPECT_EQ(fields.at("sources"), std::to_string(kPeers));
    slowest_ms = std::max(slowest_ms, std::stod(fields.at("after_ms")));
  }
  const double all_ms = static_cast<double>(monotonic_ns() - start) / 1e6;
  std::cout << "16-process discovery: slowest peer " << slowest_ms
            << " ms after its start, all done " << all_ms << " ms after the first spawn\n";
  ::testing::Test::RecordProperty("slowest_peer_ms", std::to_string(slowest_ms));
  for (auto& peer : peers) peer->send_signal(SIGTERM);
  for (int i = 0; i < kPeers; ++i) EXPECT_EQ(peers[i]->wait_exit(20 * kSecond), 0) << "peer " << i;
}

}  // namespace
}  // namespace mato::test
