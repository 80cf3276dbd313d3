// WaitSet dispatch, guard conditions, stopping from another thread and from a signal.
#include <csignal>
#include <thread>

#include <gtest/gtest.h>

#include "dds_test_env.hpp"
#include "mato/dds/signal_stop.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/waitset.hpp"
#include "mato/dds/writer.hpp"

namespace mato::dds {
namespace {

using test::kSecond;
using test::PrivateTopic;

class WaitSetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::use_loopback_profile("13"); }
  Participant participant{DomainConfig::from_environment()};
};

TEST_F(WaitSetTest, DispatchTimesOutWhenNothingHappens) {
  WaitSet waitset(participant);
  EXPECT_EQ(waitset.dispatch(kSecond / 20), 0u);
  EXPECT_FALSE(waitset.run(kSecond / 20));  // timeout, not stopped
}

TEST_F(WaitSetTest, DataHandlerRunsForEachArrival) {
  PrivateTopic topic(topics::joint_command);
  Reader<mato_msg_JointCommand> reader(participant, topic.spec(), topic.qos.with_history_depth(0));
  Writer<mato_msg_JointCommand> writer(participant, topic.spec());
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * kSecond));
  WaitSet waitset(participant);
  std::vector<std::uint64_t> seen;
  waitset.on_data(reader, [&] {
    for (auto& r : reader.take()) seen.push_back(r.data->header.seq);
    if (seen.size() == 5) waitset.stop();
  });
  std::thread producer([&] {
    mato_msg_JointCommand command{};
    for (int i = 0; i < 5; ++i) {
      writer.publish(command);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
  });
  EXPECT_TRUE(waitset.run(10 * kSecond));
  producer.join();
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_TRUE(waitset.stop_requested());
}

TEST_F(WaitSetTest, GuardHandlerRunsWhenTriggered) {
  WaitSet waitset(participant);
  GuardCondition guard(participant);
  int calls = 0;
  waitset.on_trigger(guard, [&] {
    ++calls;
    guard.reset();
  });
  EXPECT_EQ(waitset.dispatch(0), 0u);
  guard.trigger();
  EXPECT_TRUE(guard.triggered());
  EXPECT_EQ(waitset.dispatch(kSecond), 1u);
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(guard.triggered());
}

TEST_F(WaitSetTest, StopFromAnotherThreadEndsRun) {
  WaitSet waitset(participant);
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    waitset.stop();
  });
  EXPECT_TRUE(waitset.run(10 * kSecond));
  stopper.join();
}

TEST_F(WaitSetTest, SigtermStopsRunThroughSignalStop) {
  WaitSet waitset(participant);
  SignalStop stop(participant);
  waitset.stop_when(stop.guard());
  EXPECT_FALSE(stop.requested());
  std::thread sender([] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    kill(getpid(), SIGTERM);  // the process is not killed: SignalStop handles it
  });
  EXPECT_TRUE(waitset.run(10 * kSecond));
  sender.join();
  EXPECT_TRUE(stop.requested());
  EXPECT_EQ(stop.signal_number(), SIGTERM);
}

TEST_F(WaitSetTest, SigintIsHandledAndOnlyTheFirstSignalIsRemembered) {
  SignalStop stop(participant);
  raise(SIGINT);
  raise(SIGTERM);
  const Nanoseconds deadline = monotonic_ns() + 5 * kSecond;
  while (!stop.guard().triggered() && monotonic_ns() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_TRUE(stop.guard().triggered());
  EXPECT_EQ(stop.signal_number(), SIGINT);
}

TEST_F(WaitSetTest, PreviousHandlersComeBackAndOnlyOneSignalStopAtATime) {
  struct sigaction before {};
  sigaction(SIGTERM, nullptr, &before);
  {
    SignalStop stop(participant);
    struct sigaction during {};
    sigaction(SIGTERM, nullptr, &during);
    EXPECT_NE(during.sa_handler, before.sa_handler);
    EXPECT_THROW(SignalStop second(participant), Error);
  }
  struct sigaction after {};
  sigaction(SIGTERM, nullptr, &after);
  EXPECT_EQ(after.sa_handler, before.sa_handler);
  SignalStop again(participant);  // the slot is free again
}

}  // namespace
}  // namespace mato::dds
