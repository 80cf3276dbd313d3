// mato::dds: the 1 kHz RobotState -> JointCommand round trip through a real mato-mpc process
// (lock-step clock: one control tick per RobotState, docs/control.md), on the loopback profile,
// with DDS Security off and on (docs/dds.md, "Security"). Secured, mato-mpc proves the mato-mpc
// identity and this benchmark the mato-sim one, from a fresh `deploy/security/init.sh`
// directory; the governance encrypts JointCommand (submessages signed) and signs RobotState.
// One iteration is one round trip, sent on a 1 ms schedule; p50_us / p99_us / max_us are over
// the iterations of a run, and `lost` counts states that got no command within 100 ms.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "mato/core/realtime.hpp"
#include "mato/dds/dds.hpp"
#include "mato/model/robot_config.hpp"

namespace mato {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;
constexpr Nanoseconds kSecond = 1'000'000'000;

std::filesystem::path work_dir() {
  static const std::filesystem::path dir = [] {
    const auto d =
        std::filesystem::temp_directory_path() / ("bench_dds_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    const std::string init =
        kDeploy + "/security/init.sh " + (d / "security").string() + " --days 2 2>/dev/null";
    if (std::system(init.c_str()) != 0) throw std::runtime_error("security init failed: " + init);
    std::ofstream config(d / "mato-mpc.yaml");
    config << "robot: " << kDeploy << "/robots/mini_cheetah.yaml\n"
           << "loop: {rate_hz: 1000, fifo_priority: 0}\n";
    return d;
  }();
  return dir;
}

dds::DomainConfig domain(bool secured) {
  dds::DomainConfig config = dds::DomainConfig::from_environment();
  config.security.reset();
  if (secured)
    config.security = dds::SecurityConfig::from_directory(work_dir() / "security", "mato-sim");
  return config;
}

// mato-mpc and the robot's side of its two topics.
struct Loop {
  explicit Loop(bool secured)
      : mpc("/usr/bin/env", {std::string("MATO_DDS_SECURITY=") +
                                 (secured ? (work_dir() / "security").string() : ""),
                             "MATO_DDS_IDENTITY=mato-mpc", MATO_MPC_EXECUTABLE, "--config",
                             (work_dir() / "mato-mpc.yaml").string(), "--clock", "lockstep",
                             "--log-level", "warn"}),
        participant(domain(secured)),
        states(participant, dds::topics::robot_state, dds::profiles::command),
        commands(participant, dds::topics::joint_command) {
    const model::RobotConfig robot =
        model::load_robot_config(kDeploy + "/robots/mini_cheetah.yaml");
    state.q[2] = 0.29;
    for (int j = 0; j < kNumJoints; ++j)
      state.q[7 + j] = robot.standing_joints[static_cast<std::size_t>(j)];
    if (!states.wait_for_readers(1, 60 * kSecond))
      throw std::runtime_error("mato-mpc never read RobotState");
  }
  // One state out, one command back; the latency, or -1 after 100 ms.
  Nanoseconds round_trip() {
    mato_msg_RobotState msg = dds::to_msg(state);
    const Nanoseconds sent = monotonic_ns();
    states.publish(msg);
    while (monotonic_ns() - sent < kSecond / 10) {
      commands.wait_for_data(kSecond / 10);
      if (!commands.take(16).empty()) return monotonic_ns() - sent;
    }
    return -1;
  }

  test::ChildProcess mpc;
  dds::Participant participant;
  dds::Writer<mato_msg_RobotState> states;
  dds::Reader<mato_msg_JointCommand> commands;
  dds::RobotStateData state;
};

void BM_StateCommandRoundTrip(benchmark::State& bench) {
  const bool secured = bench.range(0) != 0;
  Loop loop(secured);
  for (int i = 0; i < 500; ++i) loop.round_trip();  // warm up: discovery, key exchange, first ticks
  std::vector<Nanoseconds> latencies;
  latencies.reserve(4096);
  long lost = 0;
  PeriodicLoop pace(kSecond / 1000);
  for (auto _ : bench) {
    pace.wait_next();
    const Nanoseconds latency = loop.round_trip();
    if (latency < 0) {
      ++lost;
      bench.SetIterationTime(0.1);
      continue;
    }
    latencies.push_back(latency);
    bench.SetIterationTime(static_cast<double>(latency) / 1e9);
  }
  std::sort(latencies.begin(), latencies.end());
  auto percentile = [&](double p) {
    if (latencies.empty()) return 0.0;
    const auto at = static_cast<std::size_t>(p * static_cast<double>(latencies.size() - 1));
    return static_cast<double>(latencies[at]) / 1e3;
  };
  bench.counters["p50_us"] = percentile(0.50);
  bench.counters["p99_us"] = percentile(0.99);
  bench.counters["max_us"] = percentile(1.0);
  bench.counters["lost"] = static_cast<double>(lost);
  bench.SetLabel(secured ? "security on" : "security off");
}
BENCHMARK(BM_StateCommandRoundTrip)
    ->ArgName("secured")
    ->Arg(0)
    ->Arg(1)
    ->Iterations(5000)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace mato
