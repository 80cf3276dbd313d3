// The planning services' binding rule (name_binding.hpp), once for all its users: a name
// belongs to the participant that heartbeats it; a dead one's (silent past its lease, or
// stopping) may be taken by a new participant; a reserved name from elsewhere is refused; the
// names kept are bounded. Pure logic: no DDS.
#include <gtest/gtest.h>

#include <string>

#include <gmock/gmock.h>

#include "name_binding.hpp"

namespace mato::planning {
namespace {

using ::testing::HasSubstr;

constexpr Nanoseconds kLease = 3'000'000'000;
const std::string kA = "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa";
const std::string kB = "bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb";
const std::string kRogue = "cccccccccccccccccccccccccccccccc";
constexpr Heartbeat kServing{kLease, false};
constexpr Heartbeat kStopping{kLease, true};

NameBinding<> binding() { return NameBinding<>({"PlannerStatus", "planner"}, 256); }

TEST(NameBinding, ANameBelongsToTheParticipantThatHeartbeatsIt) {
  NameBinding<> names = binding();
  EXPECT_EQ(names.participant_of("cen-b"), std::nullopt);
  EXPECT_FALSE(names.speaks_for("cen-b", kB)) << "never heard";
  EXPECT_EQ(names.heard("cen-b", kB, kServing, 1), std::nullopt);
  EXPECT_EQ(names.participant_of("cen-b"), kB);
  EXPECT_TRUE(names.speaks_for("cen-b", kB));
  EXPECT_FALSE(names.speaks_for("cen-b", kRogue));
  EXPECT_FALSE(names.speaks_for("cen-b", ""));

  // Another participant saying cen-b stops: refused, cen-b stays alive and bound.
  const auto why = names.heard("cen-b", kRogue, kStopping, 2);
  ASSERT_TRUE(why);
  EXPECT_EQ(
      *why,
      "a PlannerStatus naming 'cen-b' from participant cccccccccccccccc...: refused, participant "
      "bbbbbbbbbbbbbbbb... heartbeats that planner");
  EXPECT_TRUE(names.alive("cen-b", 3));
  EXPECT_EQ(names.participant_of("cen-b"), kB);
}

TEST(NameBinding, ADeadNameMayBeTakenByANewParticipant) {
  NameBinding<> names = binding();
  ASSERT_EQ(names.heard("cen-b", kB, kServing, 0), std::nullopt);
  EXPECT_TRUE(names.heard("cen-b", kRogue, kServing, kLease)) << "still alive: refused";
  EXPECT_EQ(names.dead("cen-b", kLease), std::nullopt);
  // Restarted under the same name, after the old process went silent.
  EXPECT_EQ(names.dead("cen-b", kLease + 1), "went silent: no heartbeat for 3.0 s, timeout 3.0 s");
  EXPECT_EQ(names.heard("cen-b", kRogue, kServing, kLease + 1), std::nullopt);
  EXPECT_EQ(names.participant_of("cen-b"), kRogue);
  // Or at once once it said it stops.
  ASSERT_EQ(names.heard("cen-c", kB, kStopping, 0), std::nullopt);
  EXPECT_EQ(names.dead("cen-c", 0), "stopped");
  EXPECT_EQ(names.heard("cen-c", kRogue, kServing, 1), std::nullopt);
  EXPECT_EQ(names.dead("cen-ghost", 1), "was never heard");
}

TEST(NameBinding, OtherProofOfLifeRefreshesButDoesNotBind) {
  NameBinding<> names = binding();
  names.refresh("cen-ghost", 1);
  EXPECT_FALSE(names.alive("cen-ghost", 2));
  ASSERT_EQ(names.heard("cen-b", kB, kServing, 0), std::nullopt);
  names.refresh("cen-b", 2 * kLease);
  EXPECT_TRUE(names.alive("cen-b", 2 * kLease + kLease / 2));
}

TEST(NameBinding, AReservedNameFromElsewhereIsRefused) {
  NameBinding<> names = binding();
  names.reserve("cen-a", kA, "give every mato-cen its own --planner");
  EXPECT_EQ(names.heard("cen-a", kA, kServing, 1), std::nullopt);  // its own heartbeat, looped back
  const auto why = names.heard("cen-a", kB, kServing, 1);
  ASSERT_TRUE(why);
  EXPECT_EQ(
      *why,
      "a PlannerStatus from participant bbbbbbbbbbbbbbbb... names this planner, 'cen-a': refused (give "
      "every mato-cen its own --planner)");
  EXPECT_TRUE(names.heard("cen-a", kB, kServing, 100 * kLease)) << "never dead";
  EXPECT_TRUE(names.speaks_for("cen-a", kA));
  EXPECT_FALSE(names.speaks_for("cen-a", kB));
  EXPECT_TRUE(names.alive("cen-a", 100 * kLease));
  EXPECT_TRUE(names.entries().empty()) << "not among the names heard";
}

TEST(NameBinding, ASenderThatHasLeftIsNotBound) {
  NameBinding<> names = binding();
  const auto why = names.heard("cen-b", "", kServing, 1);
  ASSERT_TRUE(why);
  EXPECT_THAT(*why, HasSubstr("naming 'cen-b' from a writer that has left: refused"));
  EXPECT_EQ(names.participant_of("cen-b"), std::nullopt);
}

TEST(NameBinding, ManyNamesAreBounded) {
  NameBinding<> names({"WorkerStatus", "worker"}, 4);
  for (int i = 0; i < 4; ++i) {
    const std::string n =
        std::to_string(i);  // (not "w" + n: GCC 12 warns a false -Wrestrict there)
    ASSERT_EQ(names.heard(std::string("w").append(n), std::string(kB).append(n), kServing, 0),
              std::nullopt);
  }
  const auto full = names.heard("one-more", kRogue, kServing, 1);
  ASSERT_TRUE(full);
  EXPECT_EQ(*full, "a WorkerStatus naming 'one-more': refused, 4 workers are known already");
  EXPECT_TRUE(names.heard("one-more", kRogue, kServing, 10 * kLease))
      << "silent, but not for ten leases";
  // Once the others have been silent for ten leases they make room.
  EXPECT_EQ(names.heard("one-more", kRogue, kServing, 10 * kLease + 1), std::nullopt);
  EXPECT_EQ(names.entries().size(), 1u);
}

TEST(NameBinding, KeepsWhatItsUserKnowsOfAName) {
  struct Load {
    bool busy = false;
  };
  NameBinding<Load> names({"WorkerStatus", "worker"}, 8);
  ASSERT_EQ(names.heard("wbd-1", kB, kServing, 0), std::nullopt);
  names.find("wbd-1")->extra.busy = true;
  ASSERT_EQ(names.heard("wbd-1", kB, kServing, 1), std::nullopt);
  EXPECT_TRUE(names.find("wbd-1")->extra.busy) << "a heartbeat rebinds, it does not reset";
  EXPECT_EQ(names.find("wbd-2"), nullptr);
}

}  // namespace
}  // namespace mato::planning
