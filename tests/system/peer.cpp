// mato_dds_peer: the other process of the system tests. One mode per role; it reports on
// stdout, one line per event, and exits 0 on success. Every wait has a timeout, so a peer
// left alone ends by itself (exit 4) even if its test forgot it.
//
//   publish-trajectory --plan-id N --knots K    publish once (latched), wait for SIGTERM
//   receive-trajectory --plan-id N --knots K    wait for that plan, compare bit for bit
//   stream-state --count N --rate-hz R          after "go" on stdin, publish N RobotStates
//   receive-state --count N                     print "ready" once matched, check every sample
//   discover --index I --expect N               find N participants and N announcements
#include <poll.h>
#include <time.h>
#include <unistd.h>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "mato/core/log.hpp"
#include "mato/dds/dds.hpp"
#include "sample_equal.hpp"
#include "test_data.hpp"

namespace {

using namespace mato;
using namespace mato::dds;
constexpr Nanoseconds kSecond = 1'000'000'000;

void say(const std::string& line) {
  std::cout << line << std::endl;  // endl flushes: the test reads line by line
}

// Waits (with a timeout) for the line "go" on stdin.
bool read_go(Nanoseconds timeout) {
  pollfd fd{STDIN_FILENO, POLLIN, 0};
  if (poll(&fd, 1, static_cast<int>(timeout / 1'000'000)) <= 0) return false;
  std::string line;
  return std::getline(std::cin, line) && line == "go";
}

// Blocks until SIGTERM / SIGINT (exit 0) or the lifetime runs out (exit 4).
int wait_for_stop(const Participant& participant, SignalStop& stop, Nanoseconds lifetime) {
  WaitSet waitset(participant);
  waitset.stop_when(stop.guard());
  return waitset.run(lifetime) ? 0 : 4;
}

int publish_trajectory(std::uint64_t plan_id, std::uint32_t knots, Nanoseconds lifetime) {
  Participant participant;
  SignalStop stop(participant);
  Writer<mato_msg_Trajectory> writer(participant, topics::trajectory);
  auto trajectory = mato::test::make_trajectory(plan_id, knots);
  writer.publish(trajectory);
  say(fmt::format("published {}", knots));
  return wait_for_stop(participant, stop, lifetime);
}

int receive_trajectory(std::uint64_t plan_id, std::uint32_t knots, Nanoseconds timeout) {
  const Nanoseconds start = monotonic_ns();
  Participant participant;
  Reader<mato_msg_Trajectory> reader(participant, topics::trajectory);
  const Nanoseconds deadline = start + timeout;
  while (monotonic_ns() < deadline) {
    reader.wait_for_data(std::max<Nanoseconds>(deadline - monotonic_ns(), 0));
    for (auto& received : reader.take_valid()) {
      if (received.data->plan_id != plan_id) continue;
      auto expected = mato::test::make_trajectory(plan_id, knots);
      expected->header = received.data->header;  // stamped by the sender
      const bool same = mato::dds::test::same_content(received.data.get(), expected.get());
      say(fmt::format("received knots {} match {} after_ms {:.1f}", received.data->knots._length,
                      same ? 1 : 0, static_cast<double>(monotonic_ns() - start) / 1e6));
      return same ? 0 : 2;
    }
  }
  say(fmt::format("timeout rejected {}", reader.rejected_count()));
  return 3;
}

int stream_state(std::uint64_t count, double rate_hz, Nanoseconds timeout) {
  Participant participant;
  Writer<mato_msg_RobotState> writer(participant, topics::robot_state);
  if (!writer.wait_for_readers(1, timeout)) {
    say("no reader");
    return 3;
  }
  say("matched");
  if (!read_go(timeout)) {
    say("no go");
    return 3;
  }
  const Nanoseconds period = static_cast<Nanoseconds>(1e9 / rate_hz);
  timespec next{};
  clock_gettime(CLOCK_MONOTONIC, &next);
  std::uint64_t late = 0;
  for (std::uint64_t seq = 1; seq <= count; ++seq) {
    mato_msg_RobotState msg = mato::test::make_robot_state(seq);
    writer.publish(msg);  // seq 1, 2, ... as generated
    next.tv_nsec += period;
    while (next.tv_nsec >= kSecond) {
      next.tv_nsec -= kSecond;
      ++next.tv_sec;
    }
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    if (now.tv_sec > next.tv_sec || (now.tv_sec == next.tv_sec && now.tv_nsec > next.tv_nsec))
      ++late;
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &next, nullptr);
  }
  say(fmt::format("sent count {} late {}", count, late));
  return 0;
}

int receive_state(std::uint64_t count, Nanoseconds timeout) {
  Participant participant;
  Reader<mato_msg_RobotState> reader(participant, topics::robot_state);
  if (!reader.wait_for_writers(1, timeout)) {
    say("no writer");
    return 3;
  }
  say("ready");
  std::uint64_t received = 0, mismatches = 0, out_of_order = 0, last_seq = 0;
  std::vector<double> latency_us;
  latency_us.reserve(count);
  WaitSet waitset(participant);
  waitset.on_data(reader, [&] {
    for (const auto& r : reader.take_valid()) {
      const Nanoseconds now = wall_ns();
      const mato_msg_RobotState& got = r.data.get();
      mato_msg_RobotState expected = mato::test::make_robot_state(got.header.seq);
      expected.header.stamp_ns = got.header.stamp_ns;
      if (!mato::dds::test::same_content(got, expected)) ++mismatches;
      if (got.header.seq <= last_seq) ++out_of_order;
      last_seq = got.header.seq;
      ++received;
      latency_us.push_back(static_cast<double>(now - got.header.stamp_ns) / 1e3);
      if (got.header.seq >= count) waitset.stop();
    }
  });
  // Ends at the last sample, or when the stream has been silent for 2 s (its end was lost).
  const Nanoseconds deadline = monotonic_ns() + timeout;
  while (!waitset.stop_requested() && monotonic_ns() < deadline)
    if (waitset.dispatch(2 * kSecond) == 0 && received > 0) break;
  std::sort(latency_us.begin(), latency_us.end());
  const auto percentile = [&](double p) {
    return latency_us.empty() ? 0.0
                              : latency_us[static_cast<std::size_t>(p * (latency_us.size() - 1))];
  };
  say(fmt::format(
      "received count {} mismatches {} out_of_order {} rejected {} last_seq {} p50_us {:.1f} p99_us {:.1f} "
      "max_us {:.1f}",
      received, mismatches, out_of_order, reader.rejected_count(), last_seq, percentile(0.5),
      percentile(0.99), latency_us.empty() ? 0.0 : latency_us.back()));
  return mismatches == 0 && out_of_order == 0 && reader.rejected_count() == 0 ? 0 : 2;
}

int discover(int index, std::size_t expect, Nanoseconds timeout, Nanoseconds lifetime) {
  const Nanoseconds start = monotonic_ns();
  Participant participant;
  SignalStop stop(participant);
  Writer<mato_msg_EStop> writer(participant, topics::estop);
  Reader<mato_msg_EStop> reader(participant, topics::estop);
  mato_msg_EStop hello{};
  assign(hello.source, fmt::format("peer-{}", index));
  writer.publish(hello);
  std::set<std::string> sources;
  const Nanoseconds deadline = start + timeout;
  std::size_t participants = 0;
  while (monotonic_ns() < deadline) {
    reader.wait_for_data(kSecond / 20);
    for (const auto& r : reader.take_valid()) sources.emplace(text_of(r.data->source));
    participants = participant.discovered_participants();
    if (sources.size() >= expect && participants >= expect) {
      say(fmt::format("discovered participants {} sources {} after_ms {:.1f}", participants,
                      sources.size(), static_cast<double>(monotonic_ns() - start) / 1e6));
      return wait_for_stop(participant, stop, lifetime);
    }
  }
  say(fmt::format("timeout participants {} sources {}", participants, sources.size()));
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"mato DDS system test peer"};
  app.require_subcommand(1);
  std::uint64_t plan_id = 1, count = 1000;
  std::uint32_t knots = 240;
  double rate_hz = 1000.0, timeout_s = 30.0, lifetime_s = 120.0;
  int index = 0;
  std::size_t expect = 16;
  app.add_option("--timeout-s", timeout_s, "longest wait for what the mode waits for");
  app.add_option("--lifetime-s", lifetime_s, "longest wait for SIGTERM");
  for (const char* mode : {"publish-trajectory", "receive-trajectory"}) {
    auto* sub = app.add_subcommand(mode);
    sub->add_option("--plan-id", plan_id);
    sub->add_option("--knots", knots);
  }
  app.add_subcommand("stream-state")->add_option("--count", count);
  app.get_subcommand("stream-state")->add_option("--rate-hz", rate_hz);
  app.add_subcommand("receive-state")->add_option("--count", count);
  auto* discover_cmd = app.add_subcommand("discover");
  discover_cmd->add_option("--index", index);
  discover_cmd->add_option("--expect", expect);
  CLI11_PARSE(app, argc, argv);

  mato::setup_logging("mato_dds_peer", "warn");
  const auto timeout = static_cast<Nanoseconds>(timeout_s * 1e9);
  const auto lifetime = static_cast<Nanoseconds>(lifetime_s * 1e9);
  try {
    const std::string mode = app.get_subcommands().front()->get_name();
    if (mode == "publish-trajectory") return publish_trajectory(plan_id, knots, lifetime);
    if (mode == "receive-trajectory") return receive_trajectory(plan_id, knots, timeout);
    if (mode == "stream-state") return stream_state(count, rate_hz, timeout);
    if (mode == "receive-state") return receive_state(count, timeout);
    return discover(index, expect, timeout, lifetime);
  } catch (const std::exception& e) {
    std::cerr << "mato_dds_peer: " << e.what() << "\n";
    say(std::string("error ") + e.what());
    return 1;
  }
}
