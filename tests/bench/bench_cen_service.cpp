// mato-cen's throughput as a planner fleet (docs/planning.md, "Planner fleet"): a batch of ten
// plans (0.3 s stands, one iteration each: the solves are short, so the figure is dominated by
// how the plans are spread) through P mato-cen and W mato-wbd on a loopback domain. One
// benchmark iteration is the whole batch, from the requests to the last terminal PlanStatus;
// the processes start (and plan one warm-up request) before the clock runs.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "mato/dds/convert_plan.hpp"
#include "mato/dds/dds.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace mato {
namespace {

const std::string kDeploy = MATO_DEPLOY_DIR;
constexpr int kBatch = 10;
constexpr Nanoseconds kSecond = 1'000'000'000;

motion::MotionSpec stand() {
  const std::string path =
      (std::filesystem::temp_directory_path() / "bench_cen_service_stand.yaml").string();
  std::ofstream out(path);
  out << "name: bench_stand\nrobot: mini_cheetah\nduration: 0.3\ncontacts:\n";
  for (const char* leg : {"FR", "FL", "HR", "HL"}) out << "  " << leg << ": [[0.0, 0.3]]\n";
  out << "initial:\n  position: [0.0, 0.0, 0.29]\n  rpy: [0.0, 0.0, 0.0]\n  feet:\n"
      << "    FR: [0.19, -0.115, 0.0]\n    FL: [0.19, 0.115, 0.0]\n"
      << "    HR: [-0.19, -0.115, 0.0]\n    HL: [-0.19, 0.115, 0.0]\n"
      << "final:\n  position: [0.0, 0.0, 0.31]\n  rpy: [0.0, 0.0, 0.0]\n"
      << "options:\n  consensus_iterations: 1\n";
  out.close();
  return motion::load_motion_spec(path, kDeploy + "/robots");
}

bool terminal(mato_msg_PlanState s) {
  return s == mato_msg_PLAN_CONVERGED || s == mato_msg_PLAN_NOT_CONVERGED ||
         s == mato_msg_PLAN_FAILED || s == mato_msg_PLAN_CANCELLED;
}

// Sends plans first..first+count-1 and waits for all; the number that did not finish done.
int plan_batch(dds::Writer<mato_msg_PlanRequest>& requests,
               dds::Reader<mato_msg_PlanStatus>& statuses, const motion::MotionSpec& spec,
               std::uint64_t first, int count) {
  for (int i = 0; i < count; ++i) {
    dds::Sample<mato_msg_PlanRequest> msg =
        dds::to_msg(spec, first + static_cast<std::uint64_t>(i));
    requests.publish(msg);
  }
  std::map<std::uint64_t, mato_msg_PlanState> ended;
  const Nanoseconds end = monotonic_ns() + 300 * kSecond;
  while (static_cast<int>(ended.size()) < count && monotonic_ns() < end) {
    statuses.wait_for_data(50'000'000);
    for (auto& r : statuses.take_valid(64))
      if (r.meta.instance_alive && r.data->plan_id >= first && terminal(r.data->state))
        ended[r.data->plan_id] = r.data->state;
  }
  int bad = count - static_cast<int>(ended.size());
  for (const auto& [id, s] : ended)
    bad += s == mato_msg_PLAN_NOT_CONVERGED || s == mato_msg_PLAN_CONVERGED ? 0 : 1;
  return bad;
}

void BM_FleetBatchOfTen(benchmark::State& state) {
  const auto planners = static_cast<int>(state.range(0));
  const auto workers = static_cast<int>(state.range(1));
  setenv("CYCLONEDDS_URI", ("file://" + kDeploy + "/dds/loopback.xml").c_str(), 0);
  setenv("MATO_DOMAIN_ID", "88", 0);
  std::vector<std::unique_ptr<test::ChildProcess>> processes;
  for (int p = 0; p < planners; ++p)
    processes.push_back(std::make_unique<test::ChildProcess>(
        MATO_CEN_EXECUTABLE,
        std::vector<std::string>{"--robots", kDeploy + "/robots", "--planner",
                                 "bench-cen-" + std::to_string(p), "--log-level", "warn"}));
  for (int w = 0; w < workers; ++w)
    processes.push_back(std::make_unique<test::ChildProcess>(
        MATO_WBD_EXECUTABLE,
        std::vector<std::string>{"--robots", kDeploy + "/robots", "--worker",
                                 "bench-wbd-" + std::to_string(w), "--log-level", "warn"}));
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Writer<mato_msg_PlanRequest> requests(participant, dds::topics::plan_request);
  dds::Reader<mato_msg_PlanStatus> statuses(participant, dds::topics::plan_status);
  const motion::MotionSpec spec = stand();
  // Ids from the clock, so that a planner never sees one twice across repetitions.
  std::uint64_t next_id = static_cast<std::uint64_t>(wall_ns());
  if (plan_batch(requests, statuses, spec, next_id, planners) !=
      0) {  // warm-up: robots loaded, peers found
    state.SkipWithError("the warm-up plans did not finish");
    return;
  }
  next_id += 1000;
  const Nanoseconds started = monotonic_ns();
  for (auto _ : state) {
    if (plan_batch(requests, statuses, spec, next_id, kBatch) != 0) {
      state.SkipWithError("a plan of the batch did not finish done");
      break;
    }
    next_id += 1000;
  }
  const auto plans = static_cast<double>(state.iterations() * kBatch);
  state.counters["plans/s"] = benchmark::Counter(plans, benchmark::Counter::kIsRate);
  // The unit. Not a kIsRate counter: Google Benchmark would print it as "plans/min=.../s".
  state.counters["plans/min"] = 60.0 * plans / to_seconds(monotonic_ns() - started);
  for (auto& p : processes) p->send_signal(SIGTERM);
  for (auto& p : processes) p->wait_exit(10 * kSecond);
}
BENCHMARK(BM_FleetBatchOfTen)
    ->ArgNames({"planners", "workers"})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 2})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
}  // namespace mato
