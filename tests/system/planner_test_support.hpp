#pragma once
// Shared by the planner system tests (planner_*.cpp): the mato-cen, mato-wbd and mato binaries
// as child processes on the test's domain (ctest sets MATO_DOMAIN_ID and the loopback profile),
// a cheap motion for plumbing, and a DDS observer that sends requests and cancels and follows
// PlanStatus the way a client would.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "mato/dds/dds.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "system_test_env.hpp"

namespace mato::test::planner {

inline const std::string kDeploy = MATO_DEPLOY_DIR;
inline const std::string kRobots = kDeploy + "/robots";

// A four-leg stance in which the base rises 2 cm in 0.3 s (31 knots): both solvers take about
// a second, so the tests spend their time on plumbing, not on optimisation.
inline std::string write_stand_motion(const std::string& name, int iterations) {
  const std::string path = std::string(MATO_BINARY_DIR) + "/" + name + ".yaml";
  std::ofstream out(path);
  out << "name: " << name << "\nrobot: mini_cheetah\nduration: 0.3\ncontacts:\n";
  for (const char* leg : {"FR", "FL", "HR", "HL"}) out << "  " << leg << ": [[0.0, 0.3]]\n";
  out << "initial:\n  position: [0.0, 0.0, 0.29]\n  rpy: [0.0, 0.0, 0.0]\n  feet:\n"
      << "    FR: [0.19, -0.115, 0.0]\n    FL: [0.19, 0.115, 0.0]\n"
      << "    HR: [-0.19, -0.115, 0.0]\n    HL: [-0.19, 0.115, 0.0]\n"
      << "final:\n  position: [0.0, 0.0, 0.31]\n  rpy: [0.0, 0.0, 0.0]\n"
      << "options:\n  consensus_iterations: " << iterations << "\n";
  return path;
}

inline motion::MotionSpec load(const std::string& path) {
  return motion::load_motion_spec(path, kRobots);
}

// `args` may name the planner (--planner) and set its timeouts.
inline std::unique_ptr<ChildProcess> start_cen(std::vector<std::string> args = {}) {
  args.insert(args.begin(),
              {"--robots", kRobots, "--motions", kDeploy + "/motions", "--log-level", "info"});
  return std::make_unique<ChildProcess>(MATO_CEN_EXECUTABLE, args);
}

inline std::unique_ptr<ChildProcess> start_wbd(const std::string& worker) {
  return std::make_unique<ChildProcess>(
      MATO_WBD_EXECUTABLE, std::vector<std::string>{"--robots", kRobots, "--worker", worker});
}

// Waits until a PlannerStatus heartbeat of `planner` arrives.
inline bool wait_for_planner(const std::string& planner, double timeout_s) {
  dds::Participant participant(dds::DomainConfig::from_environment());
  dds::Reader<mato_msg_PlannerStatus> reader(participant, dds::topics::planner_status);
  const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
  while (monotonic_ns() < end) {
    reader.wait_for_data(50'000'000);
    for (auto& r : reader.take_valid(16))
      if (r.meta.instance_alive && dds::text_of(r.data->planner) == planner) return true;
  }
  return false;
}

// `mato plan ... --json` to its end: exit status and the JSON line it printed.
struct CliPlan {
  int status = -1;
  nlohmann::json json;
};

inline CliPlan run_mato_plan(const std::vector<std::string>& args, double timeout_s) {
  std::vector<std::string> all{"plan", "--json", "--quiet"};
  all.insert(all.end(), args.begin(), args.end());
  ChildProcess mato(MATO_CLI_EXECUTABLE, all);
  CliPlan result;
  const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
  while (monotonic_ns() < end) {
    std::optional<std::string> line = mato.read_line(end - monotonic_ns());
    if (!line) break;
    if (!line->empty() && line->front() == '{') result.json = nlohmann::json::parse(*line);
  }
  result.status = mato.wait_exit(5 * kSecond).value_or(-1);
  return result;
}

// A client over DDS: requests, cancels, and the newest PlanStatus of every plan id.
class Observer {
 public:
  void request(const motion::MotionSpec& spec, std::uint64_t id) {
    dds::Sample<mato_msg_PlanRequest> msg = dds::to_msg(spec, id);
    request_writer_.publish(msg);
  }
  // Sends a raw (possibly malformed) request.
  void request(dds::Sample<mato_msg_PlanRequest>& msg) { request_writer_.publish(msg); }
  void cancel(std::uint64_t id, const std::string& reason) {
    dds::Sample<mato_msg_PlanCancel> msg;
    msg->plan_id = id;
    dds::assign(msg->reason, reason);
    cancel_writer_.publish(msg);
  }

  // Waits until plan `id`'s status satisfies `done`; the status seen last (nullopt: none).
  template <typename Done>
  std::optional<mato_msg_PlanStatus> wait(std::uint64_t id, Done done, double timeout_s) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
    for (;;) {
      pump();
      if (auto it = latest_.find(id); it != latest_.end() && done(it->second)) return it->second;
      if (monotonic_ns() >= end) break;
      status_reader_.wait_for_data(50'000'000);
    }
    auto it = latest_.find(id);
    return it == latest_.end() ? std::nullopt : std::optional(it->second);
  }
  std::optional<mato_msg_PlanStatus> wait_terminal(std::uint64_t id, double timeout_s) {
    return wait(
        id, [](const mato_msg_PlanStatus& s) { return terminal(s.state); }, timeout_s);
  }
  // The iterations listed by the latest status of plan `id` seen by wait().
  const std::vector<mato_msg_IterationSummary>& iterations(std::uint64_t id) {
    return iterations_[id];
  }
  // Every state plan `id` was seen in, in order (consecutive repeats merged).
  const std::vector<mato_msg_PlanState>& states(std::uint64_t id) { return states_[id]; }
  std::size_t running_samples(std::uint64_t id) const {
    auto it = running_count_.find(id);
    return it == running_count_.end() ? 0 : it->second;
  }
  // The DDS writers (publication handles) plan `id`'s statuses came from, and the planners
  // they named.
  const std::set<dds_instance_handle_t>& writers(std::uint64_t id) { return writers_[id]; }
  const std::set<std::string>& planners(std::uint64_t id) { return planners_[id]; }

  static bool terminal(mato_msg_PlanState s) {
    return s == mato_msg_PLAN_CONVERGED || s == mato_msg_PLAN_NOT_CONVERGED ||
           s == mato_msg_PLAN_FAILED || s == mato_msg_PLAN_CANCELLED;
  }
  static std::string error(const mato_msg_PlanStatus& s) {
    return std::string(dds::text_of(s.error));
  }

 private:
  void pump() {
    for (auto& r : status_reader_.take_valid(64)) {
      if (!r.meta.instance_alive) continue;
      const mato_msg_PlanStatus& s = r.data.get();
      // The flat part is kept as a copy; the sequence of iterations apart, as plain values.
      mato_msg_PlanStatus flat = s;
      flat.iterations = {};
      latest_[s.plan_id] = flat;
      const auto listed = dds::elements(s.iterations);
      iterations_[s.plan_id].assign(listed.begin(), listed.end());
      std::vector<mato_msg_PlanState>& seen = states_[s.plan_id];
      if (seen.empty() || seen.back() != s.state) seen.push_back(s.state);
      if (s.state == mato_msg_PLAN_RUNNING) ++running_count_[s.plan_id];
      writers_[s.plan_id].insert(r.meta.publication);
      planners_[s.plan_id].insert(std::string(dds::text_of(s.planner)));
    }
  }

  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Reader<mato_msg_PlanStatus> status_reader_{participant_, dds::topics::plan_status};
  dds::Writer<mato_msg_PlanRequest> request_writer_{participant_, dds::topics::plan_request};
  dds::Writer<mato_msg_PlanCancel> cancel_writer_{participant_, dds::topics::plan_cancel};
  std::map<std::uint64_t, mato_msg_PlanStatus> latest_;
  std::map<std::uint64_t, std::vector<mato_msg_IterationSummary>> iterations_;
  std::map<std::uint64_t, std::vector<mato_msg_PlanState>> states_;
  std::map<std::uint64_t, std::size_t> running_count_;
  std::map<std::uint64_t, std::set<dds_instance_handle_t>> writers_;
  std::map<std::uint64_t, std::set<std::string>> planners_;
};

// Every plan's newest status as mato-cen sent it, including statuses whose instance was
// disposed by the time they were taken (Observer skips those): after a flood, mato-cen disposes
// finished plans within milliseconds of their last status.
class StatusLog {
 public:
  // Waits until each of the `count` ids from `first` has a status satisfying `done`.
  template <typename Done>
  bool wait_all(std::uint64_t first, std::uint64_t count, Done done, double timeout_s) {
    const Nanoseconds end = monotonic_ns() + to_nanoseconds(timeout_s);
    for (;;) {
      for (auto& r : reader_.take(256)) {
        mato_msg_PlanStatus flat = r.data.get();  // sequences not needed: the flat part only
        flat.iterations = {};
        latest_[r.data->plan_id] = flat;
      }
      std::uint64_t satisfied = 0;
      for (std::uint64_t id = first; id < first + count; ++id)
        if (auto it = latest_.find(id); it != latest_.end() && done(it->second)) ++satisfied;
      if (satisfied == count) return true;
      if (monotonic_ns() >= end) return false;
      reader_.wait_for_data(100'000'000);
    }
  }
  const mato_msg_PlanStatus& at(std::uint64_t id) const { return latest_.at(id); }

 private:
  dds::Participant participant_{dds::DomainConfig::from_environment()};
  dds::Reader<mato_msg_PlanStatus> reader_{participant_, dds::topics::plan_status};
  std::map<std::uint64_t, mato_msg_PlanStatus> latest_;
};

}  // namespace mato::test::planner
