// mato-wbd's planner gate by hand: a reference is served only from the participant that
// heartbeats the planner it names (the binding rule, tested in test_name_binding.cpp); one of
// a planner not heard yet, or of a dead planner's new participant, waits for the heartbeat.
#include <gtest/gtest.h>

#include "mato/dds/sample.hpp"
#include "planner_gate.hpp"

namespace mato::wbd_service {
namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;

mato_msg_PlannerStatus heartbeat(const std::string& planner,
                                 mato_msg_PlannerState state = mato_msg_PLANNER_SERVING) {
  mato_msg_PlannerStatus s{};
  dds::assign(s.planner, planner);
  s.state = state;
  s.heartbeat_period_s = 0.5;  // a lease of 3 s
  return s;
}

PlannerGate::Reference reference(std::uint64_t plan, const std::string& planner,
                                 const std::string& participant) {
  PlannerGate::Reference r;
  r.sample.data->plan_id = plan;
  r.sample.data->iteration = 1;
  r.planner = planner;
  r.participant = participant;
  return r;
}

TEST(PlannerGate, ServesOnlyThePlannersOwnParticipant) {
  PlannerGate gate(4, 5 * kSecond);
  EXPECT_FALSE(gate.heard(heartbeat("cen-a"), "p1", 0));
  EXPECT_EQ(gate.offer(reference(1, "cen-a", "p1"), 0).serve.size(), 1u);
  const PlannerGate::Outcome forged = gate.offer(reference(2, "cen-a", "p2"), 0);
  EXPECT_TRUE(forged.serve.empty());
  ASSERT_EQ(forged.refused.size(), 1u);
  EXPECT_EQ(forged.refused[0],
            "a CentroidalReference for plan 2 iteration 1 naming mato-cen 'cen-a' from participant "
            "p2..., which does not heartbeat that planner: refused, not answered");
  // Another participant cannot take the name while p1 lives.
  EXPECT_TRUE(gate.heard(heartbeat("cen-a"), "p2", kSecond));
  EXPECT_EQ(gate.offer(reference(3, "", "p1"), 0).refused.size(), 1u);  // no planner named
  EXPECT_EQ(gate.parked(), 0u);
}

TEST(PlannerGate, AReferenceWaitsForItsPlannersHeartbeat) {
  PlannerGate gate(2, 5 * kSecond);
  EXPECT_TRUE(gate.offer(reference(1, "cen-b", "p1"), 0).serve.empty());
  EXPECT_TRUE(gate.offer(reference(2, "cen-ghost", "p2"), 0).refused.empty());
  EXPECT_EQ(gate.parked(), 2u);
  EXPECT_EQ(gate.offer(reference(3, "cen-c", "p3"), 0).refused.size(), 1u);  // the park is full
  EXPECT_FALSE(gate.heard(heartbeat("cen-b"), "p1", kSecond));
  const PlannerGate::Outcome bound = gate.release(kSecond);
  ASSERT_EQ(bound.serve.size(), 1u);
  EXPECT_EQ(bound.serve[0].sample.data->plan_id, 1u);
  EXPECT_TRUE(bound.refused.empty());
  const PlannerGate::Outcome expired = gate.release(5 * kSecond);
  ASSERT_EQ(expired.refused.size(), 1u);
  EXPECT_NE(expired.refused[0].find("no heartbeat of that planner from it within 5.0 s"),
            std::string::npos);
  EXPECT_EQ(gate.parked(), 0u);
}

TEST(PlannerGate, ADeadPlannersNamePassesToANewParticipant) {
  PlannerGate gate(4, 5 * kSecond);
  EXPECT_FALSE(gate.heard(heartbeat("cen-a"), "old", 0));
  // Past the lease (6 x 0.5 s) the old participant is dead: a reference from a new one waits
  // for its heartbeat instead of being refused, and is served once it arrives.
  EXPECT_TRUE(gate.offer(reference(1, "cen-a", "new"), 4 * kSecond).refused.empty());
  EXPECT_FALSE(gate.heard(heartbeat("cen-a"), "new", 4 * kSecond));
  EXPECT_EQ(gate.release(4 * kSecond).serve.size(), 1u);
  // The lease is 6 of the planner's own heartbeat periods: within it, refused.
  EXPECT_EQ(gate.offer(reference(2, "cen-a", "old"), 7 * kSecond).refused.size(), 1u);
  EXPECT_TRUE(gate.offer(reference(3, "cen-a", "old"), 7 * kSecond + 1).refused.empty());
  // A stopping planner's name is free at once.
  EXPECT_FALSE(gate.heard(heartbeat("cen-a", mato_msg_PLANNER_STOPPING), "new", 8 * kSecond));
  EXPECT_FALSE(gate.heard(heartbeat("cen-a"), "newer", 8 * kSecond));
}

}  // namespace
}  // namespace mato::wbd_service
