// Who may speak for a planner of the fleet or a worker, as mato-cen applies the binding rule
// (tested itself in test_name_binding.cpp): claims count only from the participant bound to
// their planner (planner_roster.hpp), this planner's own name only from its own participant;
// claims of a planner not heard yet wait for its heartbeat, bounded in number and age
// (parked_claims.hpp); whole-body answers count only from the worker's own participant, and a
// forged heartbeat cannot stop or busy a worker (worker_roster.hpp). Pure logic: no DDS.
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

mato_msg_PlannerStatus status(const std::string& planner,
                              mato_msg_PlannerState state = mato_msg_PLANNER_SERVING) {
  mato_msg_PlannerStatus s{};
  dds::assign(s.planner, planner);
  s.state = state;
  s.heartbeat_period_s = 0.5;
  return s;
}

TEST(PlannerRoster, ClaimsCountOnlyFromTheParticipantThatHeartbeatsThePlanner) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  EXPECT_EQ(roster.claim_source("cen-b", kB), Source::Unbound);
  EXPECT_EQ(roster.heard(status("cen-b"), kB, 1), std::nullopt);
  EXPECT_EQ(roster.claim_source("cen-b", kB), Source::Verified);
  EXPECT_EQ(roster.claim_source("cen-b", kRogue), Source::Forged);
  EXPECT_EQ(roster.claim_source("cen-b", ""), Source::Forged);
  // A forged "cen-b stops" is refused in the binding's words.
  const auto why = roster.heard(status("cen-b", mato_msg_PLANNER_STOPPING), kRogue, 2);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("participant bbbbbbbbbbbbbbbb... heartbeats that planner"));
  EXPECT_EQ(roster.others_alive(3), 1);
}

TEST(PlannerRoster, OnlyItsHeartbeatOrAVerifiedClaimKeepsAPlannerAlive) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  roster.heard_from("cen-ghost", 1);  // a claim alone does not make a planner
  EXPECT_FALSE(roster.alive("cen-ghost", 2));
  EXPECT_EQ(*roster.dead("cen-ghost", 2), "was never heard");

  mato_msg_PlannerStatus slow = status("cen-b");
  slow.heartbeat_period_s = 10.0;  // the fleet's configured timeout counts, not the sender's period
  ASSERT_EQ(roster.heard(slow, kB, 0), std::nullopt);
  EXPECT_THAT(*roster.dead("cen-b", kTimeout + 1),
              HasSubstr("went silent: no heartbeat for 3.0 s, timeout 3.0 s"));
  roster.heard_from("cen-b", 2 * kTimeout);  // a verified claim refreshes it
  EXPECT_TRUE(roster.alive("cen-b", 2 * kTimeout + kTimeout / 2));
}

TEST(PlannerRoster, ItsOwnNameIsItsOwnParticipantsForGood) {
  PlannerRoster roster("cen-a", kSelf, kTimeout);
  EXPECT_EQ(roster.heard(status("cen-a"), kSelf, 1),
            std::nullopt);  // its own heartbeat, looped back
  const auto why = roster.heard(status("cen-a"), kB, 1);
  ASSERT_TRUE(why);
  EXPECT_THAT(
      *why,
      HasSubstr("names this planner, 'cen-a': refused (give every mato-cen its own --planner)"));
  EXPECT_EQ(roster.claim_source("cen-a", kSelf), Source::Verified);
  EXPECT_EQ(roster.claim_source("cen-a", kB), Source::Forged);
  EXPECT_TRUE(roster.alive("cen-a", 100 * kTimeout));
  EXPECT_EQ(roster.dead("cen-a", 100 * kTimeout), std::nullopt);
  EXPECT_EQ(roster.others_alive(1), 0);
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
  EXPECT_EQ(released.claims[0].second.state,
            mato_msg_CLAIM_BID);  // arrival order: the later one wins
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

mato_msg_WorkerStatus worker(const std::string& name,
                             mato_msg_WorkerState state = mato_msg_WORKER_IDLE) {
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

  // A forged "wbd-1 is stopping" or "busy" is refused: the worker stays alive and idle.
  const auto why = roster.heard(worker("wbd-1", mato_msg_WORKER_STOPPING), kRogue, 2);
  ASSERT_TRUE(why);
  EXPECT_THAT(
      *why,
      HasSubstr("a WorkerStatus naming 'wbd-1' from participant cccccccccccccccc...: refused, "
                "participant bbbbbbbbbbbbbbbb... heartbeats that worker"));
  EXPECT_TRUE(roster.heard(worker("wbd-1", mato_msg_WORKER_BUSY), kRogue, 2));
  EXPECT_EQ(roster.dead("wbd-1", 3), std::nullopt);
  EXPECT_EQ(roster.pick("", 7, 3), "wbd-1");
}

TEST(WorkerRoster, PicksAnAliveIdleWorkerAndSaysWhyNone) {
  WorkerRoster roster(kTimeout);
  ASSERT_EQ(roster.heard(worker("wbd-1"), kB, 0), std::nullopt);
  ASSERT_EQ(roster.heard(worker("wbd-2", mato_msg_WORKER_BUSY), kRogue, 0), std::nullopt);
  EXPECT_EQ(roster.pick("wbd-2", 7, 1), "wbd-1") << "the preferred one is busy";
  roster.mark_busy("wbd-1");
  EXPECT_EQ(roster.pick("", 7, 1), std::nullopt);
  EXPECT_EQ(roster.why_none_free(1), "all 2 mato-wbd workers alive are busy");
  ASSERT_EQ(roster.heard(worker("wbd-1"), kB, 2), std::nullopt);  // its heartbeat says idle again
  EXPECT_EQ(roster.pick("", 7, 2), "wbd-1");
  ASSERT_EQ(roster.heard(worker("wbd-1", mato_msg_WORKER_STOPPING), kB, 3), std::nullopt);
  EXPECT_EQ(roster.dead("wbd-1", 4), "mato-wbd worker 'wbd-1' stopped");
  EXPECT_EQ(roster.dead("wbd-3", 4), "mato-wbd worker 'wbd-3' was never heard");
  EXPECT_EQ(roster.alive_count(4), 1);
}

}  // namespace
}  // namespace mato::cen_service
