// Who may speak for a planner of the fleet or a worker (planner_roster.hpp, parked_claims.hpp,
// worker_roster.hpp): a name is bound to the participant that heartbeats it; heartbeats, claims
// and whole-body answers naming it from another participant are refused while that one is
// alive; claims of a planner not heard yet wait for its heartbeat, bounded in number and age.
// Pure logic: no DDS.
#include <gtest/gtest.h>

#include <string>

#include <gmock/gmock.h>

#include "mato/dds/sample.hpp"
#include "parked_claims.hpp"
#include "planner_roster.hpp"
#include "worker_roster.hpp"

namespace mato::cen_service {
namespace {

using ::testing::HasSubstr;
using Source = PlannerRoster::Source;

constexpr Nanoseconds kTimeout = 3'000'000'000;
const std::string kSelf = "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
const std::string kB = "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb";
const std::string kRogue = "cccccccccccccccccccccccccccccccc";

mato_msg_PlannerStatus status(const std::string& planner, mato_msg_PlannerState state = mato_msg_PLANNER_SERVING) {
  mato_msg_PlannerStatus s{};
  dds::assign(s.planner, planner);
  s.state = state;
  s.heartbeat_period_s = 0.5;
  return s;
}

TEST(PlannerRoster, ANameBelongsToTheParticipantThatHeartbeatsIt) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  EXPECT_EQ(roster.claim_source("cen-b", kB), Source::Unbound);
  EXPECT_EQ(roster.heard(status("cen-b"), kB, 1), std::nullopt);
  EXPECT_EQ(roster.participant_of("cen-b"), kB);
  EXPECT_EQ(roster.claim_source("cen-b", kB), Source::Verified);
  EXPECT_EQ(roster.claim_source("cen-b", kRogue), Source::Forged);
  EXPECT_EQ(roster.claim_source("cen-b", ""), Source::Forged);

  // Another participant saying cen-b stops: refused, cen-b stays alive.
  const auto why = roster.heard(status("cen-b", mato_msg_PLANNER_STOPPING), kRogue, 2);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("naming 'cen-b' from participant cccccccccccccccc..."));
  EXPECT_THAT(*why, HasSubstr("participant bbbbbbbbbbbbbbbb... heartbeats that planner"));
  EXPECT_TRUE(roster.alive("cen-b", 3));
  EXPECT_EQ(roster.participant_of("cen-b"), kB);
}

TEST(PlannerRoster, OnlyItsHeartbeatKeepsAPlannerAlive) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  roster.heard_from("cen-ghost", 1);  // a claim alone does not make a planner
  EXPECT_FALSE(roster.alive("cen-ghost", 2));
  EXPECT_EQ(roster.others_alive(2), 0);
  EXPECT_EQ(*roster.dead("cen-ghost", 2), "was never heard");

  ASSERT_EQ(roster.heard(status("cen-b"), kB, 0), std::nullopt);
  roster.heard_from("cen-b", 2 * kTimeout);  // a verified claim refreshes it
  EXPECT_TRUE(roster.alive("cen-b", 2 * kTimeout + kTimeout / 2));
}

TEST(PlannerRoster, ADeadPlannersNameMayBeTakenByANewParticipant) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  ASSERT_EQ(roster.heard(status("cen-b"), kB, 0), std::nullopt);
  EXPECT_TRUE(roster.heard(status("cen-b"), kRogue, kTimeout));  // still alive: refused
  // Restarted under the same name, after the old process went silent.
  EXPECT_EQ(roster.heard(status("cen-b"), kRogue, kTimeout + 1), std::nullopt);
  EXPECT_EQ(roster.participant_of("cen-b"), kRogue);
  // Or at once once it said it stops.
  ASSERT_EQ(roster.heard(status("cen-c", mato_msg_PLANNER_STOPPING), kB, 0), std::nullopt);
  EXPECT_EQ(roster.heard(status("cen-c"), kSelf + "x", 1), std::nullopt);
}

TEST(PlannerRoster, ItsOwnNameFromElsewhereIsRefused) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  EXPECT_EQ(roster.heard(status("cen-a"), kSelf, 1), std::nullopt);  // its own heartbeat, looped back
  const auto why = roster.heard(status("cen-a"), kB, 1);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("names this planner, 'cen-a': refused (give every mato-cen its own --planner)"));
  EXPECT_EQ(roster.claim_source("cen-a", kSelf), Source::Verified);
  EXPECT_EQ(roster.claim_source("cen-a", kB), Source::Forged);
  EXPECT_EQ(roster.others_alive(1), 0);
}

TEST(PlannerRoster, ASenderThatHasLeftIsNotBound) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  const auto why = roster.heard(status("cen-b"), "", 1);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("from a writer that has left"));
  EXPECT_EQ(roster.claim_source("cen-b", kB), Source::Unbound);
}

TEST(PlannerRoster, ManyNamesAreBounded) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  for (std::size_t i = 0; i < PlannerRoster::kMaxPlanners; ++i) {
    const std::string n = std::to_string(i);  // (not "p" + n: GCC 12 warns a false -Wrestrict there)
    ASSERT_EQ(roster.heard(status(std::string("p").append(n)), std::string(kB).append(n), 0), std::nullopt);
  }
  const auto full = roster.heard(status("one-more"), kRogue, 1);
  ASSERT_TRUE(full);
  EXPECT_THAT(*full, HasSubstr("256 planners are known already"));
  // Once the others have been silent for ten timeouts they make room.
  EXPECT_EQ(roster.heard(status("one-more"), kRogue, 10 * kTimeout + 1), std::nullopt);
  EXPECT_TRUE(roster.alive("one-more", 10 * kTimeout + 2));
}

Claim owned(std::uint32_t attempt = 0) { return {attempt, mato_msg_CLAIM_OWNED, true, 0}; }

TEST(ParkedClaims, ClaimsWaitForTheirPlannersHeartbeatAndCountOnlyFromItsParticipant) {
  ParkedClaims parked(8, kTimeout);
  EXPECT_TRUE(parked.park(1, "cen-b", kB, {0, mato_msg_CLAIM_BID, true, 0}, 1));
  EXPECT_TRUE(parked.park(1, "cen-b", kB, owned(), 2));
  EXPECT_TRUE(parked.park(2, "cen-b", kRogue, owned(), 3));  // someone else naming cen-b
  EXPECT_TRUE(parked.park(3, "cen-c", kRogue, owned(), 4));
  const ParkedClaims::Released released = parked.release("cen-b", kB);
  ASSERT_EQ(released.claims.size(), 2u);
  EXPECT_EQ(released.claims[0].first, 1u);
  EXPECT_EQ(released.claims[0].second.state, mato_msg_CLAIM_BID);  // arrival order: the later one wins
  EXPECT_EQ(released.claims[1].second.state, mato_msg_CLAIM_OWNED);
  EXPECT_EQ(released.refused, 1u);
  EXPECT_EQ(parked.size(), 1u);  // cen-c's still waits
}

TEST(ParkedClaims, ClaimsOfANameThatNeverHeartbeatsExpireAndAreBounded) {
  ParkedClaims parked(3, kTimeout);
  EXPECT_TRUE(parked.park(1, "cen-ghost", kRogue, owned(), 0));
  EXPECT_TRUE(parked.park(2, "cen-ghost", kRogue, owned(), 1));
  EXPECT_TRUE(parked.park(3, "cen-other", kRogue, owned(), 2));
  EXPECT_FALSE(parked.park(4, "cen-ghost", kRogue, owned(), 3)) << "full";
  EXPECT_TRUE(parked.expire(kTimeout).empty());
  const std::vector<ParkedClaims::Expired> expired = parked.expire(kTimeout + 2);
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0].planner, "cen-ghost");
  EXPECT_EQ(expired[0].participant, kRogue);
  EXPECT_EQ(expired[0].count, 2u);
  EXPECT_EQ(parked.size(), 1u);
  EXPECT_TRUE(parked.park(4, "cen-ghost", kRogue, owned(), kTimeout + 3)) << "room again";
}

mato_msg_WorkerStatus worker(const std::string& name, mato_msg_WorkerState state = mato_msg_WORKER_IDLE) {
  mato_msg_WorkerStatus s{};
  dds::assign(s.worker, name);
  s.state = state;
  s.heartbeat_period_s = 0.5;
  return s;
}

TEST(WorkerRoster, OnlyTheParticipantThatHeartbeatsAWorkerAnswersForIt) {
  WorkerRoster roster(kTimeout);
  EXPECT_FALSE(roster.speaks_for("wbd-1", kB)) << "never heard";
  ASSERT_EQ(roster.heard(worker("wbd-1"), kB, 1), std::nullopt);
  EXPECT_TRUE(roster.speaks_for("wbd-1", kB));
  EXPECT_FALSE(roster.speaks_for("wbd-1", kRogue));
  EXPECT_FALSE(roster.speaks_for("wbd-1", ""));

  // A forged "wbd-1 is stopping" is refused: the worker stays alive and idle.
  const auto why = roster.heard(worker("wbd-1", mato_msg_WORKER_STOPPING), kRogue, 2);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("naming 'wbd-1' from participant cccccccccccccccc...: refused, participant "
                              "bbbbbbbbbbbbbbbb... heartbeats that worker"));
  EXPECT_EQ(roster.dead("wbd-1", 3), std::nullopt);
  EXPECT_EQ(roster.pick("", 7, 3), "wbd-1");

  // Once it went silent a new process may take the name (a restarted worker).
  EXPECT_EQ(roster.heard(worker("wbd-1"), kRogue, kTimeout + 2), std::nullopt);
  EXPECT_TRUE(roster.speaks_for("wbd-1", kRogue));
  EXPECT_FALSE(roster.speaks_for("wbd-1", kB));
  EXPECT_TRUE(roster.heard(worker("wbd-2"), "", 1)) << "a sender that has left is not bound";
}

TEST(WorkerRoster, ManyNamesAreBounded) {
  WorkerRoster roster(kTimeout);
  for (std::size_t i = 0; i < WorkerRoster::kMaxWorkers; ++i) {
    const std::string n = std::to_string(i);
    ASSERT_EQ(roster.heard(worker(std::string("w").append(n)), std::string(kB).append(n), 0), std::nullopt);
  }
  const auto full = roster.heard(worker("one-more"), kRogue, 1);
  ASSERT_TRUE(full);
  EXPECT_THAT(*full, HasSubstr("256 workers are known already"));
  EXPECT_EQ(roster.heard(worker("one-more"), kRogue, 10 * kTimeout + 1), std::nullopt);
  EXPECT_EQ(roster.alive_count(10 * kTimeout + 2), 1);
}

}  // namespace
}  // namespace mato::cen_service
