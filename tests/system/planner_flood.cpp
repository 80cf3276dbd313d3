// A flood of plan ids against mato-cen over real DDS (issue 23, item 6): finished plans are
// disposed and unregistered once keep_plans newer ones finished, so a status reader that joins
// late gets at most keep_plans entries (it got every disposed one: 3,156 after a flood), and
// mato-cen's memory grows a fraction of what it did (3.5 kB per refused id; docs/planning.md
// "Floods of ids" has the figures and what still grows).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <thread>
#include <utility>

#include "planner_test_support.hpp"

namespace mato::test::planner {
namespace {

// Resident memory of process `pid` (kB), from /proc.
long resident_kb(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line))
    if (line.starts_with("VmRSS:")) return std::stol(line.substr(6));
  return -1;
}

// Sends refused requests (an unknown robot) from one live writer and waits until every one has
// been answered.
class Flooder {
 public:
  // `retire`: unregister each request once answered (a polite client); otherwise its instances
  // stay registered in mato-cen's request reader while this writer lives.
  Flooder(const motion::MotionSpec& spec, bool retire) : spec_(spec), retire_(retire) {
    spec_.robot = "no_such_robot";
  }

  bool flood(std::uint64_t first, std::uint64_t count, double timeout_s) {
    for (std::uint64_t id = first; id < first + count; ++id) {
      dds::Sample<mato_msg_PlanRequest> msg = dds::to_msg(spec_, id);
      requests_.publish(msg);
    }
    const bool answered = statuses_.wait_all(
        first, count, [](const mato_msg_PlanStatus& s) { return s.state == mato_msg_PLAN_FAILED; },
        timeout_s);
    for (std::uint64_t id = first; retire_ && id < first + count; ++id) {
      mato_msg_PlanRequest key{};
      key.plan_id = id;
      requests_.unregister(key);
    }
    return answered;
  }

 private:
  motion::MotionSpec spec_;
  bool retire_;
  StatusLog statuses_;
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Writer<mato_msg_PlanRequest> requests_{participant_, dds::topics::plan_request};
};

// What a status reader that joins now is sent: every entry, alive or disposed.
std::size_t late_joiner_entries() {
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Reader<mato_msg_PlanStatus> reader(participant, dds::topics::plan_status);
  std::size_t entries = 0;
  const Nanoseconds end = monotonic_ns() + 2 * kSecond;
  while (monotonic_ns() < end) {
    if (!reader.wait_for_data(100'000'000)) continue;
    entries += reader.take_loaned(256).size();
  }
  return entries;
}

// The fewest entries late joiners got within `timeout_s`: right after a flood, samples that the
// flood's own reader has not acknowledged yet may still reach one.
std::size_t settled_late_joiner_entries(std::size_t wanted, double timeout_s) {
  const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
  std::size_t fewest = late_joiner_entries();
  while (fewest > wanted && monotonic_ns() < end) fewest = std::min(fewest, late_joiner_entries());
  return fewest;
}

// Resident memory of mato-cen after a first flood of 3,000 ids (it sets the high-water marks
// of the heap and of Cyclone's caches) and after two more as large (kB).
std::pair<long, long> memory_over_floods(Flooder& flooder, pid_t cen) {
  std::pair<long, long> kb{-1, -1};
  if (!flooder.flood(1, 3000, 300)) return kb;
  std::this_thread::sleep_for(std::chrono::seconds(2));
  kb.first = resident_kb(cen);
  if (!flooder.flood(10'000, 3000, 300) || !flooder.flood(20'000, 3000, 300)) return {-1, -1};
  std::this_thread::sleep_for(std::chrono::seconds(2));
  kb.second = resident_kb(cen);
  return kb;
}

TEST(PlannerFlood, FinishedPlansAreUnregisteredSoHistoryAndMemoryStayFlat) {
  auto cen = start_cen();
  Flooder flooder(load(write_stand_motion("planner_flood_stand", 1)), false);

  const auto [before_kb, after_kb] = memory_over_floods(flooder, cen->pid());
  ASSERT_GE(before_kb, 0) << "a flood was not answered";
  const std::size_t entries = settled_late_joiner_entries(16, 20);
  std::printf(
      "mato-cen resident memory %ld kB after 3000 refused ids, %ld kB after 6000 more (%+ld kB); "
      "a late status reader got %zu entries\n",
      before_kb, after_kb, after_kb - before_kb, entries);
  EXPECT_LE(entries, 16u) << "keep_plans (16) finished plans stay published, no more";
  // Measured: +3.3 to +7 MB with the instances unregistered, +21 MB (3.5 kB per id) without.
  EXPECT_LT(after_kb - before_kb, 10 * 1024)
      << "6000 refused ids grew mato-cen by " << after_kb - before_kb << " kB";
}

// Cyclone keeps a reader's instance per key while a writer that registered it lives, taken or
// not. The same floods from a writer that unregisters each answered request, beside the live
// flooder's figure above: measured +4.6 to +5.8 MB against +2.2 to +2.9 MB (three runs), so
// unregistering does not make a flood cheaper (docs/planning.md, "Floods of ids").
TEST(PlannerFlood, AFloodFromARetiringClientIsBoundedToo) {
  auto cen = start_cen();
  Flooder flooder(load(write_stand_motion("planner_flood_stand_retired", 1)), true);
  const auto [before_kb, after_kb] = memory_over_floods(flooder, cen->pid());
  ASSERT_GE(before_kb, 0) << "a flood was not answered";
  std::printf(
      "retiring client: mato-cen resident memory %ld kB after 3000 refused ids, %ld kB after 6000 more "
      "(%+ld kB)\n",
      before_kb, after_kb, after_kb - before_kb);
  EXPECT_LT(after_kb - before_kb, 10 * 1024)
      << "6000 retired ids grew mato-cen by " << after_kb - before_kb << " kB";
}

}  // namespace
}  // namespace mato::test::planner
