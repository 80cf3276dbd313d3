// The real-time loop helper (mato::core, reused by mato-mpc): the absolute-deadline schedule
// and its overrun / latency accounting, checked exactly on a simulated clock; the real clock
// only for properties that hold on any machine (no timing thresholds).
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "mato/core/error.hpp"
#include "mato/core/realtime.hpp"

namespace mato {
namespace {

// Time moves only when the loop sleeps (to the deadline plus the next scripted latency) or
// when the test says work was done.
class ScriptedClock final : public LoopClock {
 public:
  explicit ScriptedClock(Nanoseconds start) : now_(start) {}
  Nanoseconds now() const override { return now_; }
  void sleep_until(Nanoseconds deadline) const override {
    const Nanoseconds latency = next_ < latencies_.size() ? latencies_[next_++] : 0;
    now_ = std::max(now_, deadline) + latency;
  }
  void work(Nanoseconds duration) { now_ += duration; }
  void script_latencies(std::vector<Nanoseconds> latencies) { latencies_ = std::move(latencies); }

 private:
  mutable Nanoseconds now_;
  std::vector<Nanoseconds> latencies_;
  mutable std::size_t next_ = 0;
};

constexpr Nanoseconds kPeriod = 2'000'000;

TEST(PeriodicLoop, DeadlinesAreAbsoluteSoLatencyNeverAccumulates) {
  ScriptedClock clock(1'000'000'000);
  clock.script_latencies(std::vector<Nanoseconds>(100, 70'000));  // every wake-up 70 us late
  PeriodicLoop loop(kPeriod, clock);
  const Nanoseconds first = loop.wait_next();
  EXPECT_EQ(first, 1'000'000'000 + kPeriod);
  for (int k = 1; k < 100; ++k) {
    clock.work(300'000);
    EXPECT_EQ(loop.wait_next(), first + k * kPeriod);
  }
  EXPECT_EQ(loop.total_stats().cycles, 100u);
  EXPECT_EQ(loop.total_stats().overruns, 0u);
  EXPECT_EQ(loop.total_stats().max_latency, 70'000);
  EXPECT_EQ(loop.total_stats().min_latency, 70'000);
  EXPECT_DOUBLE_EQ(loop.total_stats().mean_latency, 70'000.0);
  EXPECT_EQ(loop.total_stats().max_work, 300'000);
  EXPECT_EQ(loop.total_stats().work_cycles, 99u);
}

TEST(PeriodicLoop, OverrunSkipsToTheNextFutureDeadlineAndCountsTheMissedOnes) {
  ScriptedClock clock(0);
  PeriodicLoop loop(kPeriod, clock);
  const Nanoseconds d0 = loop.wait_next();  // 2 ms
  clock.work(5'100'000);                    // until 7.1 ms: deadlines 4 and 6 ms are gone
  const Nanoseconds d1 = loop.wait_next();
  EXPECT_EQ(d1, d0 + 3 * kPeriod);  // 8 ms
  EXPECT_EQ(loop.total_stats().overruns, 1u);
  EXPECT_EQ(loop.total_stats().missed_deadlines, 2u);
  clock.work(100'000);
  EXPECT_EQ(loop.wait_next(), d1 + kPeriod);
  EXPECT_EQ(loop.total_stats().overruns, 1u);
}

TEST(PeriodicLoop, WorkEndingExactlyOnTheDeadlineIsNotAnOverrun) {
  ScriptedClock clock(0);
  PeriodicLoop loop(kPeriod, clock);
  loop.wait_next();
  clock.work(kPeriod);
  loop.wait_next();
  EXPECT_EQ(loop.total_stats().overruns, 0u);
}

TEST(PeriodicLoop, LatencyStatisticsAndWindows) {
  ScriptedClock clock(0);
  clock.script_latencies({10'000, 30'000, 20'000, 50'000, 40'000});
  PeriodicLoop loop(kPeriod, clock);
  for (int k = 0; k < 3; ++k) loop.wait_next();
  const LoopStats first = loop.take_stats();
  EXPECT_EQ(first.cycles, 3u);
  EXPECT_EQ(first.min_latency, 10'000);
  EXPECT_EQ(first.max_latency, 30'000);
  EXPECT_DOUBLE_EQ(first.mean_latency, 20'000.0);
  for (int k = 0; k < 2; ++k) loop.wait_next();
  const LoopStats second = loop.take_stats();
  EXPECT_EQ(second.cycles, 2u);
  EXPECT_EQ(second.min_latency, 40'000);
  EXPECT_EQ(second.max_latency, 50'000);
  EXPECT_EQ(loop.total_stats().cycles, 5u);
  EXPECT_EQ(loop.total_stats().max_latency, 50'000);
  EXPECT_DOUBLE_EQ(loop.total_stats().mean_latency, 30'000.0);
}

TEST(PeriodicLoop, RealClockWakesAtOrAfterEachDeadline) {
  PeriodicLoop loop(1'000'000);
  Nanoseconds previous = loop.wait_next();
  for (int k = 0; k < 20; ++k) {
    const Nanoseconds deadline = loop.wait_next();
    EXPECT_GE(monotonic_ns(), deadline);
    EXPECT_GT(deadline, previous);
    EXPECT_EQ((deadline - previous) % 1'000'000, 0);  // whole periods, even after an overrun
    previous = deadline;
  }
  EXPECT_GE(loop.total_stats().min_latency, 0);
  EXPECT_EQ(loop.total_stats().cycles, 21u);
}

TEST(PeriodicLoop, RejectsANonPositivePeriod) { EXPECT_THROW(PeriodicLoop(0), Error); }

TEST(EnterRealtime, SaysWhatItGotInOneLine) {
  EXPECT_THROW(enter_realtime({.lock_memory = false, .fifo_priority = 150}), Error);
  const RealtimeSetup nothing =
      enter_realtime({.lock_memory = false, .fifo_priority = 0, .prefault_stack_bytes = 0});
  EXPECT_EQ(nothing.summary, "realtime: nothing requested");
  // SCHED_FIFO on a thread of its own (granted or refused depending on privileges; either way
  // the summary says so, and the test's own thread keeps its scheduler).
  RealtimeSetup fifo;
  std::thread([&] {
    fifo =
        enter_realtime({.lock_memory = false, .fifo_priority = 10, .prefault_stack_bytes = 4096});
  }).join();
  EXPECT_NE(fifo.summary.find("SCHED_FIFO 10"), std::string::npos) << fifo.summary;
  EXPECT_EQ(fifo.summary.find('\n'), std::string::npos);
  if (!fifo.fifo) {
    EXPECT_NE(fifo.summary.find("WITHOUT"), std::string::npos) << fifo.summary;
  }
}

}  // namespace
}  // namespace mato
