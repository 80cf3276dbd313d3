// Where a sample came from (the writer's participant GUID, dds/origin.hpp) and what a writer
// keeps of an instance it disposed: a late joiner still gets the disposal until the writer
// unregisters the instance.
#include <cstdint>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "dds_test_env.hpp"
#include "mato/dds/origin.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/writer.hpp"

namespace mato::dds {
namespace {

using test::kSecond;
using test::PrivateTopic;

class Origin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { test::use_loopback_profile("18"); }
  Participant participant{DomainConfig::from_environment()};
};

mato_msg_PlanCancel cancel(std::uint64_t plan_id) {
  mato_msg_PlanCancel msg{};
  msg.plan_id = plan_id;
  assign(msg.reason, "test");
  return msg;
}

// The sender of the one sample `reader` holds.
std::optional<std::string> sender(Reader<mato_msg_PlanCancel>& reader) {
  if (!reader.wait_for_data(5 * kSecond)) return std::nullopt;
  auto samples = reader.take(1);
  if (samples.size() != 1) return std::nullopt;
  return writer_participant(reader, samples.front().meta.publication);
}

TEST_F(Origin, SamplesNameTheirWritersParticipant) {
  PrivateTopic topic(topics::plan_cancel);
  Reader<mato_msg_PlanCancel> reader(participant, topic.spec());
  Participant other(DomainConfig::from_environment());
  Writer<mato_msg_PlanCancel> own_a(participant, topic.spec()), own_b(participant, topic.spec());
  Writer<mato_msg_PlanCancel> foreign(other, topic.spec());
  for (auto* w : {&own_a, &own_b, &foreign}) ASSERT_TRUE(w->wait_for_readers(1, 5 * kSecond));

  mato_msg_PlanCancel msg = cancel(1);
  own_a.publish(msg);
  const std::optional<std::string> a = sender(reader);
  msg = cancel(2);
  own_b.publish(msg);
  const std::optional<std::string> b = sender(reader);
  msg = cancel(3);
  foreign.publish(msg);
  const std::optional<std::string> f = sender(reader);
  ASSERT_TRUE(a && b && f);
  EXPECT_EQ(a->size(), 32u);
  EXPECT_EQ(*a, *b) << "two writers of one participant are one sender";
  EXPECT_NE(*a, *f) << "another participant is another sender";
  EXPECT_FALSE(writer_participant(reader, 0));  // no such writer
  EXPECT_EQ(participant_guid(participant), *a)
      << "a participant knows its own GUID in the same form";
  EXPECT_EQ(participant_guid(other), *f);
}

// Counts the instances a fresh reader gets from the writer's history, alive or not.
std::size_t instances_seen_by_late_joiner(const Participant& participant,
                                          const TopicSpec<mato_msg_PlanCancel>& spec) {
  Reader<mato_msg_PlanCancel> late(participant, spec);
  std::size_t seen = 0;
  const Nanoseconds end = monotonic_ns() + kSecond;
  while (monotonic_ns() < end) {
    if (!late.wait_for_data(100'000'000)) continue;
    auto loaned = late.take_loaned(64);
    seen += loaned.size();
  }
  return seen;
}

TEST_F(Origin, UnregisteredInstancesAreNotKeptForLateJoiners) {
  PrivateTopic topic(topics::plan_cancel);
  Writer<mato_msg_PlanCancel> writer(participant, topic.spec());
  for (std::uint64_t id = 1; id <= 10; ++id) {
    mato_msg_PlanCancel msg = cancel(id);
    writer.publish(msg);
    writer.dispose(msg);
    if (id > 5) writer.unregister(msg);
  }
  // The five disposed-only instances reach a late joiner (as disposals); the unregistered do not.
  EXPECT_EQ(instances_seen_by_late_joiner(participant, topic.spec()), 5u);
}

}  // namespace
}  // namespace mato::dds
