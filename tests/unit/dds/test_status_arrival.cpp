// The latched status topics validate on arrival (topics.hpp): a status outside its ranges, from
// any writer, never displaces the last good one in a reader's keep-last history. Before, the
// reader kept the newest sample and dropped it only when taken, so a rogue 1e300 behind a
// healthy GatewayStatus left mato-mpc's start gate with nothing.
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "dds_test_env.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/writer.hpp"

namespace mato::dds {
namespace {

class StatusArrival : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::use_loopback_profile("140"); }
  Participant participant{DomainConfig::from_environment()};
};

// Publishes `good` from one writer and then `bad` from another, and returns what a reader that
// was there all along holds afterwards.
template <Message T>
std::vector<Received<T>> held_after(const Participant& participant, const TopicSpec<T>& topic,
                                    T& good, T& bad, Reader<T>& reader) {
  Writer<T> healthy(participant, topic);
  Writer<T> rogue(participant, topic);
  EXPECT_TRUE(healthy.wait_for_readers(1, 5 * test::kSecond));
  EXPECT_TRUE(rogue.wait_for_readers(1, 5 * test::kSecond));
  healthy.publish(good);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  rogue.publish(bad);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  return reader.take_valid(16);
}

TEST_F(StatusArrival, AGatewayStatusOutOfRangeNeverDisplacesTheGoodOne) {
  test::PrivateTopic topic(topics::gateway_status);
  Reader<mato_msg_GatewayStatus> reader(participant, topic.spec());
  mato_msg_GatewayStatus good{};
  good.mode = mato_msg_GATEWAY_RUNNING;
  good.armed = true;
  good.header.seq = 1;
  mato_msg_GatewayStatus bad = good;
  bad.header.seq = 2;
  bad.loop_latency_mean_ns = 1'000'000;  // above the window's maximum (0)
  const auto held = held_after(participant, topic.spec(), good, bad, reader);
  ASSERT_EQ(held.size(), 1u) << "the out-of-range status displaced the good one";
  EXPECT_EQ(held[0].data->header.seq, 1u);
  EXPECT_EQ(reader.rejected_count(), 1u);
}

TEST_F(StatusArrival, AWorkerStatusOutOfRangeNeverDisplacesTheGoodOne) {
  test::PrivateTopic topic(topics::worker_status);
  Reader<mato_msg_WorkerStatus> reader(participant, topic.spec());
  Sample<mato_msg_WorkerStatus> good;
  assign(good->worker, "w1");
  good->heartbeat_period_s = 0.5;
  good->header.seq = 1;
  Sample<mato_msg_WorkerStatus> bad;
  assign(bad->worker, "w1");  // the same instance
  bad->heartbeat_period_s = 1e12;
  bad->header.seq = 2;
  const auto held = held_after(participant, topic.spec(), good.get(), bad.get(), reader);
  ASSERT_EQ(held.size(), 1u) << "the out-of-range status displaced the good one";
  EXPECT_EQ(held[0].data->header.seq, 1u);
  EXPECT_EQ(reader.rejected_count(), 1u);
}

}  // namespace
}  // namespace mato::dds
