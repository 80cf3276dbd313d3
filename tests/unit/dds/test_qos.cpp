// QoS profiles: their Cyclone settings, lookup by name, and what matches with what, as
// reported by the status listeners (including the deadline rule: a reader's requested
// deadline is met only by a writer offering one at least as strict).
#include <atomic>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dds_test_env.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/writer.hpp"

namespace mato::dds {
namespace {

using test::kSecond;
using test::PrivateTopic;
constexpr Nanoseconds kMillisecond = 1'000'000;

TEST(QosProfiles, AreWhatTheirNamesPromise) {
  QosPtr sensor = make_qos(profiles::sensor_data);
  dds_reliability_kind_t reliability{};
  dds_duration_t blocking = 0;
  ASSERT_TRUE(dds_qget_reliability(sensor.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_BEST_EFFORT);
  dds_history_kind_t history{};
  int32_t depth = 0;
  ASSERT_TRUE(dds_qget_history(sensor.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_LAST);
  EXPECT_EQ(depth, 1);

  QosPtr latched = make_qos(profiles::latched);
  dds_durability_kind_t durability{};
  ASSERT_TRUE(dds_qget_durability(latched.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_TRANSIENT_LOCAL);
  ASSERT_TRUE(dds_qget_reliability(latched.get(), &reliability, &blocking));
  EXPECT_EQ(reliability, DDS_RELIABILITY_RELIABLE);

  QosPtr command = make_qos(profiles::command);
  ASSERT_TRUE(dds_qget_durability(command.get(), &durability));
  EXPECT_EQ(durability, DDS_DURABILITY_VOLATILE);
  dds_duration_t deadline = 0;
  ASSERT_TRUE(dds_qget_deadline(command.get(), &deadline));
  EXPECT_EQ(deadline, DDS_INFINITY);

  QosPtr with_deadline = make_qos(profiles::command.with_deadline(5 * kMillisecond));
  ASSERT_TRUE(dds_qget_deadline(with_deadline.get(), &deadline));
  EXPECT_EQ(deadline, 5 * kMillisecond);

  QosPtr keep_all = make_qos(profiles::latched.with_history_depth(0));
  ASSERT_TRUE(dds_qget_history(keep_all.get(), &history, &depth));
  EXPECT_EQ(history, DDS_HISTORY_KEEP_ALL);
}

TEST(QosProfiles, AreFoundByNameAndUnknownNamesAreListed) {
  EXPECT_EQ(qos_profile("latched").durability, Durability::TransientLocal);
  EXPECT_EQ(qos_profile("sensor_data").reliability, Reliability::BestEffort);
  EXPECT_EQ(all_profiles().size(), 3u);
  try {
    qos_profile("latchd");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "unknown QoS profile 'latchd' (known: sensor_data, command, latched)");
  }
  EXPECT_THROW(profiles::command.with_deadline(-1), Error);
}

class QosMatching : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::use_loopback_profile("12"); }
  Participant participant{DomainConfig::from_environment()};

  // Waits until `flag` is set; every wait in a test has a timeout.
  static bool eventually(const std::atomic<bool>& flag, Nanoseconds timeout = 5 * kSecond) {
    const Nanoseconds deadline = monotonic_ns() + timeout;
    while (!flag && monotonic_ns() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return flag;
  }
};

TEST_F(QosMatching, MatchIsReportedToBothListeners) {
  PrivateTopic topic(topics::plan_request);
  std::atomic<bool> writer_matched{false}, reader_matched{false};
  WriterEvents writer_events;
  writer_events.on_matched = [&](const MatchedStatus& s) { writer_matched = s.current_count == 1; };
  ReaderEvents reader_events;
  reader_events.on_matched = [&](const MatchedStatus& s) { reader_matched = s.current_count == 1; };
  Writer<mato_msg_PlanRequest> writer(participant, topic.spec(), writer_events);
  Reader<mato_msg_PlanRequest> reader(participant, topic.spec(), reader_events);
  EXPECT_TRUE(eventually(writer_matched));
  EXPECT_TRUE(eventually(reader_matched));
}

TEST_F(QosMatching, ReaderRequestingADeadlineRejectsAWriterOfferingNone) {
  PrivateTopic topic(topics::robot_state);
  std::atomic<bool> offered_incompatible{false}, requested_incompatible{false};
  std::string offered_policy, requested_policy;
  WriterEvents writer_events;
  writer_events.on_incompatible_qos = [&](const IncompatibleQosStatus& s) {
    offered_policy = std::string(s.last_policy);
    offered_incompatible = true;
  };
  ReaderEvents reader_events;
  reader_events.on_incompatible_qos = [&](const IncompatibleQosStatus& s) {
    requested_policy = std::string(s.last_policy);
    requested_incompatible = true;
  };
  Reader<mato_msg_RobotState> reader(participant, topic.spec(),
                                     topic.qos.with_deadline(10 * kMillisecond), reader_events);
  Writer<mato_msg_RobotState> writer(participant, topic.spec(), topic.qos, writer_events);
  ASSERT_TRUE(eventually(requested_incompatible));
  ASSERT_TRUE(eventually(offered_incompatible));
  EXPECT_EQ(requested_policy, "deadline");
  EXPECT_EQ(offered_policy, "deadline");
  EXPECT_EQ(reader.matched().current_count, 0u);
  EXPECT_EQ(writer.matched().current_count, 0u);
}

TEST_F(QosMatching, ALooserOfferedDeadlineIsIncompatibleAStricterOneMatches) {
  PrivateTopic topic(topics::robot_state);
  Reader<mato_msg_RobotState> reader(participant, topic.spec(),
                                     topic.qos.with_deadline(10 * kMillisecond));
  std::atomic<bool> incompatible{false};
  WriterEvents loose_events;
  loose_events.on_incompatible_qos = [&](const IncompatibleQosStatus&) { incompatible = true; };
  Writer<mato_msg_RobotState> loose(participant, topic.spec(),
                                    topic.qos.with_deadline(20 * kMillisecond), loose_events);
  ASSERT_TRUE(eventually(incompatible));
  Writer<mato_msg_RobotState> strict(participant, topic.spec(),
                                     topic.qos.with_deadline(5 * kMillisecond));
  ASSERT_TRUE(strict.wait_for_readers(1, 5 * kSecond));
  EXPECT_EQ(reader.matched().current_count, 1u);
  EXPECT_EQ(loose.matched().current_count, 0u);
}

TEST_F(QosMatching, BestEffortWriterCannotServeAReliableReader) {
  PrivateTopic topic(topics::joint_command);
  std::atomic<bool> incompatible{false};
  std::string policy;
  ReaderEvents events;
  events.on_incompatible_qos = [&](const IncompatibleQosStatus& s) {
    policy = std::string(s.last_policy);
    incompatible = true;
  };
  Reader<mato_msg_JointCommand> reader(participant, topic.spec(), events);  // reliable
  Writer<mato_msg_JointCommand> writer(participant, topic.spec(), profiles::sensor_data);
  ASSERT_TRUE(eventually(incompatible));
  EXPECT_EQ(policy, "reliability");
}

TEST_F(QosMatching, VolatileWriterCannotServeATransientLocalReader) {
  PrivateTopic topic(topics::trajectory);
  std::atomic<bool> incompatible{false};
  std::string policy;
  ReaderEvents events;
  events.on_incompatible_qos = [&](const IncompatibleQosStatus& s) {
    policy = std::string(s.last_policy);
    incompatible = true;
  };
  Reader<mato_msg_Trajectory> reader(participant, topic.spec(), events);  // latched
  Writer<mato_msg_Trajectory> writer(participant, topic.spec(), profiles::command);
  ASSERT_TRUE(eventually(incompatible));
  EXPECT_EQ(policy, "durability");
}

TEST_F(QosMatching, MissedDeadlinesAreReportedOnBothSides) {
  PrivateTopic topic(topics::robot_state);
  std::atomic<bool> offered_missed{false}, requested_missed{false};
  WriterEvents writer_events;
  writer_events.on_deadline_missed = [&](const CountStatus& s) {
    offered_missed = s.total_count > 0;
  };
  ReaderEvents reader_events;
  reader_events.on_deadline_missed = [&](const CountStatus& s) {
    requested_missed = s.total_count > 0;
  };
  const QosProfile qos = topic.qos.with_deadline(20 * kMillisecond);
  Reader<mato_msg_RobotState> reader(participant, topic.spec(), qos, reader_events);
  Writer<mato_msg_RobotState> writer(participant, topic.spec(), qos, writer_events);
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * kSecond));
  mato_msg_RobotState msg{};
  writer.publish(msg);  // one sample starts the instance's deadline clock, then silence
  EXPECT_TRUE(eventually(offered_missed));
  EXPECT_TRUE(eventually(requested_missed));
}

TEST_F(QosMatching, LivelinessChangesWhenTheWriterGoes) {
  PrivateTopic topic(topics::controller_status);
  std::atomic<int> alive{-1};
  ReaderEvents events;
  events.on_liveliness_changed = [&](const LivelinessChangedStatus& s) {
    alive = static_cast<int>(s.alive_count);
  };
  Reader<mato_msg_ControllerStatus> reader(participant, topic.spec(), events);
  {
    Writer<mato_msg_ControllerStatus> writer(participant, topic.spec());
    mato_msg_ControllerStatus status{};
    writer.publish(status);
    const Nanoseconds deadline = monotonic_ns() + 5 * kSecond;
    while (alive != 1 && monotonic_ns() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    EXPECT_EQ(alive, 1);
  }
  const Nanoseconds deadline = monotonic_ns() + 5 * kSecond;
  while (alive != 0 && monotonic_ns() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(alive, 0);
}

TEST(QosPolicyNames, NameTheCommonPolicies) {
  EXPECT_EQ(qos_policy_name(DDS_DEADLINE_QOS_POLICY_ID), "deadline");
  EXPECT_EQ(qos_policy_name(DDS_RELIABILITY_QOS_POLICY_ID), "reliability");
  EXPECT_EQ(qos_policy_name(DDS_DURABILITY_QOS_POLICY_ID), "durability");
  EXPECT_EQ(qos_policy_name(9999), "other");
}

}  // namespace
}  // namespace mato::dds
