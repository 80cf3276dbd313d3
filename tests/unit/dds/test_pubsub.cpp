// In-process round trips over Cyclone: owned and loaned takes, sequences inside samples,
// transient-local late joiners, keyed instances, disposal.
#include <cmath>
#include <cstring>
#include <memory>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "dds_test_env.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/writer.hpp"
#include "sample_equal.hpp"

namespace mato::dds {
namespace {

using test::kSecond;
using test::PrivateTopic;

class PubSub : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::use_loopback_profile("11"); }
  Participant participant{DomainConfig::from_environment()};
};

mato_msg_RobotState robot_state(double phase) {
  mato_msg_RobotState msg;
  std::memset(&msg, 0, sizeof msg);
  msg.base_source = mato_msg_BASE_GROUND_TRUTH;
  msg.base.position[2] = 0.3 + phase;
  msg.base.orientation[3] = 1.0;
  msg.imu.orientation[3] = 1.0;
  for (int j = 0; j < mato_msg_NUM_JOINTS; ++j) {
    msg.joints.position[j] = std::sin(phase + j);
    msg.joints.velocity[j] = std::cos(phase * j);
    msg.joints.effort[j] = phase - j;
  }
  msg.foot_contact[1] = true;
  return msg;
}

Sample<mato_msg_Trajectory> trajectory(std::uint64_t plan_id, std::uint32_t knots) {
  Sample<mato_msg_Trajectory> sample;
  sample->plan_id = plan_id;
  assign(sample->robot, "mini_cheetah");
  assign(sample->motion, "test_motion");
  resize(sample->knots, knots);
  for (std::uint32_t i = 0; i < knots; ++i) {
    mato_msg_TrajectoryKnot& k = sample->knots._buffer[i];
    k.time_ns = 10'000'000LL * i;
    k.base.orientation[3] = 1.0;
    k.com[0] = 0.001 * i + static_cast<double>(plan_id);
    k.joints.position[11] = -1.0 * i;
    k.in_contact[i % 4] = true;
  }
  return sample;
}

TEST_F(PubSub, RobotStateArrivesBitForBit) {
  PrivateTopic topic(topics::robot_state);
  Reader<mato_msg_RobotState> reader(participant, topic.spec());
  Writer<mato_msg_RobotState> writer(participant, topic.spec());
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * kSecond));

  mato_msg_RobotState sent = robot_state(0.25);
  writer.publish(sent);
  ASSERT_TRUE(reader.wait_for_data(5 * kSecond));
  auto received = reader.take();
  ASSERT_EQ(received.size(), 1u);
  EXPECT_TRUE(test::same_content(received[0].data.get(), sent));
  EXPECT_EQ(received[0].data->header.seq, 1u);
  EXPECT_GT(received[0].data->header.stamp_ns, 0);
  EXPECT_TRUE(received[0].meta.instance_alive);
}

TEST_F(PubSub, PublishNumbersSamplesFromOne) {
  PrivateTopic topic(topics::joint_command);
  Reader<mato_msg_JointCommand> reader(participant, topic.spec(), topic.qos.with_history_depth(0));
  Writer<mato_msg_JointCommand> writer(participant, topic.spec());
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * kSecond));
  mato_msg_JointCommand command{};
  for (int i = 0; i < 3; ++i) writer.publish(command);
  ASSERT_TRUE(writer.wait_for_acks(5 * kSecond));
  auto received = reader.take();
  ASSERT_EQ(received.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(received[i].data->header.seq, i + 1);
  EXPECT_EQ(writer.last_seq(), 3u);
}

TEST_F(PubSub, ValidationOnArrivalKeepsTheGoodSampleABadOneWouldDisplace) {
  PrivateTopic topic(topics::joint_command);  // keep-last 1
  Reader<mato_msg_JointCommand> on_take(participant, topic.spec());
  Reader<mato_msg_JointCommand> on_arrival(participant, topic.spec(), Validation::OnArrival);
  Writer<mato_msg_JointCommand> good(participant, topic.spec());
  Writer<mato_msg_JointCommand> bad(participant, topic.spec());
  ASSERT_TRUE(good.wait_for_readers(2, 5 * kSecond));
  ASSERT_TRUE(bad.wait_for_readers(2, 5 * kSecond));
  mato_msg_JointCommand command{};
  command.kp[0] = 10.0;
  good.publish(command);
  ASSERT_TRUE(good.wait_for_acks(5 * kSecond));
  command.kp[0] = std::nan("");
  bad.publish(command);
  ASSERT_TRUE(bad.wait_for_acks(5 * kSecond));

  // Validated when taken: the NaN has displaced the good sample already.
  EXPECT_TRUE(on_take.take_valid().empty());
  EXPECT_EQ(on_take.rejected_count(), 1u);
  // Validated on arrival: the NaN never entered the history.
  auto kept = on_arrival.take_valid();
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].data->kp[0], 10.0);
  EXPECT_EQ(on_arrival.rejected_count(), 1u);
}

TEST_F(PubSub, TrajectoryWith240KnotsRoundTripsOwnedAndLoaned) {
  PrivateTopic topic(topics::trajectory);
  Writer<mato_msg_Trajectory> writer(participant, topic.spec());
  Reader<mato_msg_Trajectory> owned_reader(participant, topic.spec());
  Reader<mato_msg_Trajectory> loan_reader(participant, topic.spec());
  ASSERT_TRUE(writer.wait_for_readers(2, 5 * kSecond));
  Sample<mato_msg_Trajectory> sent = trajectory(7, 240);
  writer.publish(sent);
  ASSERT_TRUE(writer.wait_for_acks(5 * kSecond));

  auto owned = owned_reader.take();
  ASSERT_EQ(owned.size(), 1u);
  const mato_msg_Trajectory& got = owned[0].data.get();
  EXPECT_EQ(got.plan_id, 7u);
  EXPECT_STREQ(got.robot, "mini_cheetah");
  ASSERT_EQ(got.knots._length, 240u);
  EXPECT_TRUE(test::same_content(got, sent.get()));

  auto loaned = loan_reader.take_loaned();
  ASSERT_EQ(loaned.size(), 1u);
  ASSERT_TRUE(loaned.has_data(0));
  ASSERT_EQ(loaned[0].knots._length, 240u);
  EXPECT_TRUE(test::same_content(loaned[0], sent.get()));
}

TEST_F(PubSub, ALoanIsReturnedSoTheNextTakeWorks) {
  PrivateTopic topic(topics::robot_state);
  Reader<mato_msg_RobotState> reader(participant, topic.spec(), topic.qos.with_history_depth(0));
  Writer<mato_msg_RobotState> writer(participant, topic.spec(), topic.qos.with_history_depth(0));
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * kSecond));
  for (int round = 0; round < 50; ++round) {
    mato_msg_RobotState sent = robot_state(round);
    writer.write(sent);
    ASSERT_TRUE(reader.wait_for_data(5 * kSecond)) << "round " << round;
    auto loaned = reader.take_loaned();
    ASSERT_EQ(loaned.size(), 1u);
    EXPECT_EQ(loaned[0].joints.effort[3], sent.joints.effort[3]);
  }
}

TEST_F(PubSub, LateJoinerGetsTheNewestSampleOfEveryInstance) {
  PrivateTopic topic(topics::plan_status);
  Writer<mato_msg_PlanStatus> writer(participant, topic.spec());
  for (std::uint64_t plan = 1; plan <= 3; ++plan) {
    for (int step = 0; step < 4; ++step) {
      Sample<mato_msg_PlanStatus> status;
      status->plan_id = plan;
      status->progress = 0.25 * step;
      resize(status->iterations, static_cast<std::uint32_t>(step));
      for (int i = 0; i < step; ++i)
        status->iterations._buffer[i].iteration = static_cast<std::uint32_t>(i + 1);
      status->max_iterations = 4;  // a valid status: the topic's readers filter on arrival
      writer.publish(status);
    }
  }
  // Created after everything was written: transient-local replays the writer's history,
  // keep-last 1 per instance.
  Reader<mato_msg_PlanStatus> late(participant, topic.spec());
  ASSERT_TRUE(late.wait_for_writers(1, 5 * kSecond));
  std::vector<Received<mato_msg_PlanStatus>> got;
  const Nanoseconds deadline = monotonic_ns() + 5 * kSecond;
  while (got.size() < 3 && monotonic_ns() < deadline) {
    late.wait_for_data(kSecond / 10);
    for (auto& r : late.take()) got.push_back(std::move(r));
  }
  ASSERT_EQ(got.size(), 3u);
  std::set<std::uint64_t> plans;
  for (const auto& r : got) {
    plans.insert(r.data->plan_id);
    EXPECT_DOUBLE_EQ(r.data->progress, 0.75);
    EXPECT_EQ(r.data->iterations._length, 3u);
  }
  EXPECT_EQ(plans, (std::set<std::uint64_t>{1, 2, 3}));
}

TEST_F(PubSub, VolatileCommandIsNotReplayedToALateJoiner) {
  PrivateTopic topic(topics::joint_command);
  Writer<mato_msg_JointCommand> writer(participant, topic.spec());
  mato_msg_JointCommand command{};
  writer.publish(command);
  Reader<mato_msg_JointCommand> late(participant, topic.spec());
  ASSERT_TRUE(late.wait_for_writers(1, 5 * kSecond));
  EXPECT_FALSE(late.wait_for_data(kSecond / 5));
  writer.publish(command);  // a new one does arrive
  ASSERT_TRUE(late.wait_for_data(5 * kSecond));
  auto got = late.take();
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].data->header.seq, 2u);
}

TEST_F(PubSub, DisposeEndsTheInstanceWithoutData) {
  PrivateTopic topic(topics::estop);
  Reader<mato_msg_EStop> reader(participant, topic.spec());
  Writer<mato_msg_EStop> writer(participant, topic.spec());
  ASSERT_TRUE(writer.wait_for_readers(1, 5 * kSecond));
  mato_msg_EStop stop{};
  assign(stop.source, "cli");
  stop.engaged = true;
  writer.publish(stop);
  ASSERT_TRUE(writer.wait_for_acks(5 * kSecond));
  ASSERT_EQ(reader.take().size(), 1u);
  writer.dispose(stop);
  ASSERT_TRUE(writer.wait_for_acks(5 * kSecond));
  ASSERT_TRUE(reader.wait_for_data(5 * kSecond));
  auto loaned = reader.take_loaned();
  ASSERT_EQ(loaned.size(), 1u);
  EXPECT_FALSE(loaned.has_data(0));
  EXPECT_FALSE(loaned.meta(0).instance_alive);
  EXPECT_THROW(loaned[0], Error);
  EXPECT_TRUE(reader.take().empty());
}

TEST_F(PubSub, ReadersAndWritersMayBeDestroyedInAnyOrder) {
  PrivateTopic topic(topics::robot_state);
  auto writer = std::make_unique<Writer<mato_msg_RobotState>>(participant, topic.spec());
  auto reader = std::make_unique<Reader<mato_msg_RobotState>>(participant, topic.spec());
  writer.reset();
  auto writer2 = std::make_unique<Writer<mato_msg_RobotState>>(participant, topic.spec());
  ASSERT_TRUE(writer2->wait_for_readers(1, 5 * kSecond));
  reader.reset();
  const Nanoseconds deadline = monotonic_ns() + 5 * kSecond;
  while (writer2->matched().current_count > 0 && monotonic_ns() < deadline) {
  }
  EXPECT_EQ(writer2->matched().current_count, 0u);
  EXPECT_EQ(writer2->matched().total_count, 1u);
}

TEST_F(PubSub, WriteLoansFailClearlyWithoutSharedMemory) {
  PrivateTopic topic(topics::robot_state);
  Writer<mato_msg_RobotState> writer(participant, topic.spec());
  if (writer.loans_available()) {
    auto loan = writer.loan();
    loan.get() = robot_state(1.0);
    loan.write();
    SUCCEED();
  } else {
    try {
      writer.loan();
      FAIL() << "a loan without shared memory must throw";
    } catch (const Error& e) {
      EXPECT_THAT(std::string(e.what()), ::testing::HasSubstr("shared-memory"));
    }
  }
}

}  // namespace
}  // namespace mato::dds

namespace mato::dds {
namespace {

TEST_F(PubSub, ASequencePastItsBoundIsNotWritten) {
  PrivateTopic topic(topics::trajectory);
  Writer<mato_msg_Trajectory> writer(participant, topic.spec());
  Sample<mato_msg_Trajectory> too_long = trajectory(1, mato_msg_MAX_KNOTS + 1);
  EXPECT_THROW(writer.write(too_long), Error);
}

}  // namespace
}  // namespace mato::dds
