// `mato execute (--plan-id N | --plan FILE [--force]) [--start | --abort] [--timeout S]
// [--record DIR ...]`: follows one plan's execution on the online controller (mato-mpc),
// optionally starting or aborting it. --plan flies a plan file: judged by mato::check first
// (plan_file_check.hpp), refused when a check fails unless --force, then published on
// mato/trajectory as mato-cen publishes a plan.
//
// The plan's start is taken from the controller's own commands: the first JointCommand that
// carries the plan id answers the RobotState received just before it, whose sim_time_ns is the
// sim time of plan time 0 (exact in lock-step, where state and command alternate: the two
// topics are matched by their writers' stamps, not by the batches they arrive in). The end is
// the state before the first command after that without the plan id. A plan the
// controller rejects (its ControllerStatus says so) ends the wait at once.
#include <cstdio>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include <spdlog/fmt/fmt.h>

#include "command.hpp"
#include "command_line.hpp"
#include "mato/check/report.hpp"
#include "mato/core/clock.hpp"
#include "mato/core/error.hpp"
#include "mato/dds/convert_execution.hpp"
#include "mato/dds/convert_trajectory.hpp"
#include "mato/dds/dds.hpp"
#include "plan_file_check.hpp"
#include "plan_id.hpp"
#include "report_store.hpp"

namespace mato::cli {
namespace {

constexpr const char* kDescription =
    R"(Watches mato/joint_command and mato/robot_state on the DDS domain of MATO_DOMAIN_ID for the
plan's execution by mato-mpc: waits until the controller tracks the plan, then until it stops,
and prints when it started (sim time) and how long it ran. --plan FILE flies a plan file (the
JSON of `mato plan --out`): mato check judges it first (against --motion, else the plan's own
motion in deploy/motions; its table goes to stderr) and a plan that fails a check is not flown
unless --force; then it is published on mato/trajectory under --plan-id (default: a fresh id)
for mato-mpc. --start first asks the controller to start the plan (needed when mato-mpc runs
with auto_start: false; with --plan once the controller holds it); --abort asks it to stop the
plan and returns. A plan mato-mpc rejects ends the wait at once with its reason. --record DIR
writes DIR/flight.json for `mato report` (with --motion, --controller, --robot naming the
flight, or the plan file's motion and robot with --plan, and --record-plan / --record-log the
files in DIR it refers to; --plan FILE is copied there).
Exit status: 0 when the plan ran to its end, 1 when it failed a check, was rejected, or did not
start or end within --timeout, 2 for bad arguments or files.)";

// The reason mato-mpc gave for rejecting plan `id`, if its status says it did. The message is
// "<note>; <controller state> [qp ...]" for a few seconds after a note such as "rejected plan
// <id>: <reason>"; the reason ends at the first "; ".
std::optional<std::string> rejection_of(const mato_msg_ControllerStatus& status, std::uint64_t id) {
  const std::string message(dds::text_of(status.message));
  const std::string prefix = fmt::format("rejected plan {}: ", id);
  if (!message.starts_with(prefix)) return std::nullopt;
  const std::string rest = message.substr(prefix.size());
  return rest.substr(0, rest.find("; "));
}

class ExecuteCommand final : public Command {
 public:
  std::string name() const override { return "execute"; }
  std::string summary() const override {
    return "fly a plan file, or follow (start / abort) a plan's execution on mato-mpc";
  }

  void configure(CLI::App& app) override {
    app.footer(kDescription);
    plan_id_option_ =
        app.add_option("--plan-id", plan_id_, "the plan (as given to `mato plan --plan-id`)")
            ->check(service::whole_number());
    auto* plan = app.add_option("--plan", plan_file_,
                                "plan file to fly (mato.trajectory JSON, from mato plan --out)");
    app.add_flag("--force", force_, "fly the --plan file even when a check fails")->needs(plan);
    app.add_option("--robots", robots_dir_,
                   "--plan: robot directory (default: robots/ beside the motion's folder)")
        ->needs(plan);
    auto* start = app.add_flag("--start", start_, "ask mato-mpc to start the plan");
    app.add_flag("--abort", abort_, "ask mato-mpc to abort the plan, then return")
        ->excludes(start)
        ->excludes(plan);
    app.add_option("--timeout", timeout_s_, "seconds to wait for the start and again for the end")
        ->check(service::wait_seconds())
        ->capture_default_str();
    app.add_option("--record", record_dir_, "write <DIR>/flight.json for mato report");
    app.add_option(
        "--motion", motion_,
        "--plan: the check's motion spec (file or deploy/motions name; default the plan's); "
        "else the flight record's motion name");
    app.add_option("--controller", controller_, "flight record: controller name")
        ->capture_default_str();
    app.add_option("--robot", robot_, "flight record: robot name (with --plan: the plan's)")
        ->capture_default_str();
    app.add_option("--record-plan", record_plan_, "flight record: plan file in DIR")
        ->capture_default_str();
    app.add_option("--record-log", record_log_, "flight record: sim log in DIR")
        ->capture_default_str();
  }

  int run() override {
    ensure(plan_id_option_->count() > 0 || !plan_file_.empty(),
           "execute needs --plan-id N or --plan FILE");
    std::optional<CheckedPlan> checked;
    if (!plan_file_.empty()) {
      checked = check_plan_file(plan_file_, motion_, robots_dir_);
      std::fprintf(stderr, "%s", check::format_table(checked->report).c_str());
      if (!checked->report.passed()) {
        std::fprintf(stderr, "mato execute: plan '%s' fails %d check(s): %s; %s\n",
                     plan_file_.c_str(), checked->report.failed_count(),
                     failed_check_names(checked->report).c_str(),
                     force_ ? "flying it anyway (--force)" : "not flown (--force flies it anyway)");
        if (!force_) return 1;
      }
      if (plan_id_option_->count() == 0) plan_id_ = fresh_plan_id();
    }
    dds::Participant participant(dds::DomainConfig::from_environment());
    dds::SignalStop stop(participant);
    // Every sample kept until taken (keep-all on this side; the topics keep one): the start and
    // the end are single samples, and a reader that keeps the last one misses them whenever
    // this process is slower than the 500 Hz loop.
    dds::Reader<mato_msg_JointCommand> commands(
        participant, dds::topics::joint_command,
        dds::topics::joint_command.qos.with_history_depth(0));
    dds::Reader<mato_msg_RobotState> states(participant, dds::topics::robot_state,
                                            dds::topics::robot_state.qos.with_history_depth(0));
    dds::Reader<mato_msg_ControllerStatus> statuses(participant, dds::topics::controller_status);
    dds::Writer<mato_msg_ExecutionRequest> requests(participant, dds::topics::execution_request);
    std::optional<dds::Writer<mato_msg_Trajectory>>
        plans;  // lives as long as the wait: latched for mato-mpc
    if (checked) {
      plans.emplace(participant, dds::topics::trajectory);
      dds::Sample<mato_msg_Trajectory> msg =
          dds::to_msg(checked->trajectory, plan_id_, checked->robot.config.joint_order());
      plans->publish(msg);
      std::fprintf(stderr, "mato execute: plan '%s' (%s, %zu knots) published as plan id %llu\n",
                   plan_file_.c_str(), checked->spec.name.c_str(), checked->trajectory.size(),
                   static_cast<unsigned long long>(plan_id_));
    }
    if (start_ || abort_) {
      if (checked && !wait_until_held(statuses, stop)) return 1;
      if (!send(requests, stop)) return 1;
      if (abort_) return 0;
    }
    const Nanoseconds timeout = to_nanoseconds(timeout_s_);
    Nanoseconds deadline = monotonic_ns() + timeout;
    std::optional<std::int64_t> last_state_time, start_time, end_time;
    struct PendingState {
      Nanoseconds stamp;
      std::int64_t sim_time;
    };
    struct PendingCommand {
      Nanoseconds stamp;
      std::uint64_t plan_id;
    };
    std::deque<PendingState> pending_states;
    std::deque<PendingCommand> pending_commands;
    while (!end_time && !stop.requested()) {
      if (monotonic_ns() > deadline) {
        std::fprintf(stderr, "mato execute: plan %llu %s within %.0f s\n",
                     static_cast<unsigned long long>(plan_id_),
                     start_time ? "did not end" : "did not start", timeout_s_);
        return 1;
      }
      commands.wait_for_data(20'000'000);
      for (auto& s : statuses.take_valid(16)) {
        if (const auto reason = rejection_of(s.data.get(), plan_id_)) {
          std::fprintf(stderr, "mato execute: mato-mpc rejected plan %llu: %s\n",
                       static_cast<unsigned long long>(plan_id_), reason->c_str());
          return 1;
        }
      }
      // A command answers the last state written before it. Both topics arrive in batches, so
      // they are put back in the order they were written (their writers' wall-clock stamps, one
      // host): a command is matched once a later state has arrived (the states before it are in
      // then), and the end time is the state before the first command without the plan id,
      // not the last state of whatever batch it came in.
      for (auto& s : states.take_valid(1024))
        pending_states.push_back({s.meta.source_timestamp, s.data->sim_time_ns});
      for (auto& c : commands.take_valid(1024))
        pending_commands.push_back({c.meta.source_timestamp, c.data->plan_id});
      // Bounded: without commands (or states) for a long wait, the oldest are matched as they
      // are rather than kept (4096 is seconds of either topic).
      constexpr std::size_t kMaxPending = 4096;
      while (pending_states.size() > kMaxPending && pending_commands.empty()) {
        last_state_time = pending_states.front().sim_time;
        pending_states.pop_front();
      }
      while (!pending_commands.empty() &&
             ((!pending_states.empty() &&
               pending_states.back().stamp > pending_commands.front().stamp) ||
              pending_commands.size() > kMaxPending)) {
        const PendingCommand c = pending_commands.front();
        pending_commands.pop_front();
        while (!pending_states.empty() && pending_states.front().stamp <= c.stamp) {
          last_state_time = pending_states.front().sim_time;
          pending_states.pop_front();
        }
        const bool tracking = c.plan_id == plan_id_;
        if (tracking && !start_time) {
          start_time = last_state_time.value_or(0);
          deadline = monotonic_ns() + timeout;
          std::fprintf(stderr, "mato execute: plan %llu started at sim time %.3f s\n",
                       static_cast<unsigned long long>(plan_id_),
                       1e-9 * static_cast<double>(*start_time));
        } else if (!tracking && start_time && !end_time) {
          end_time = last_state_time.value_or(*start_time);
        }
      }
    }
    if (!end_time) return 1;  // interrupted
    const double start_s = 1e-9 * static_cast<double>(*start_time);
    std::printf("plan %llu: started at sim time %.3f s, tracked for %.3f s\n",
                static_cast<unsigned long long>(plan_id_), start_s,
                1e-9 * static_cast<double>(*end_time - *start_time));
    if (!record_dir_.empty()) record(start_s, checked);
    return 0;
  }

 private:
  void record(double start_s, const std::optional<CheckedPlan>& checked) const {
    namespace fs = std::filesystem;
    const fs::path dir = record_dir_;
    FlightEntry entry{record_dir_,
                      motion_,
                      controller_,
                      robot_,
                      start_s,
                      (dir / record_plan_).string(),
                      (dir / record_log_).string()};
    fs::create_directories(dir);
    if (checked) {
      entry.motion = checked->spec.name;
      entry.robot = checked->spec.robot;
      std::error_code same_error;
      if (!fs::equivalent(plan_file_, entry.plan_path, same_error))
        fs::copy_file(plan_file_, entry.plan_path, fs::copy_options::overwrite_existing);
    }
    write_flight_entry(entry);
  }

  // --plan with --start: the start is sent once mato-mpc holds the plan (its ControllerStatus
  // names it), so that it cannot arrive before the plan does.
  bool wait_until_held(dds::Reader<mato_msg_ControllerStatus>& statuses,
                       const dds::SignalStop& stop) {
    const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(timeout_s_);
    while (!stop.requested()) {
      for (auto& s : statuses.take_valid(16)) {
        if (s.data->plan_id == plan_id_) return true;
        if (const auto reason = rejection_of(s.data.get(), plan_id_)) {
          std::fprintf(stderr, "mato execute: mato-mpc rejected plan %llu: %s\n",
                       static_cast<unsigned long long>(plan_id_), reason->c_str());
          return false;
        }
      }
      if (monotonic_ns() > deadline) {
        std::fprintf(stderr, "mato execute: no mato-mpc took plan %llu within %.0f s\n",
                     static_cast<unsigned long long>(plan_id_), timeout_s_);
        return false;
      }
      statuses.wait_for_data(20'000'000);
    }
    return false;
  }

  // Waits for the controller's reader (the request is volatile: sent before the match, it would
  // be lost), then publishes the request.
  bool send(dds::Writer<mato_msg_ExecutionRequest>& writer, const dds::SignalStop& stop) {
    const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(timeout_s_);
    while (writer.matched().current_count == 0) {
      if (monotonic_ns() > deadline || stop.requested()) {
        std::fprintf(stderr, "mato execute: no mato-mpc on this DDS domain within %.0f s\n",
                     timeout_s_);
        return false;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    mato_msg_ExecutionRequest msg = dds::to_msg(dds::ExecutionRequestData{
        abort_ ? dds::ExecutionCommand::Abort : dds::ExecutionCommand::Start, plan_id_,
        "mato execute"});
    writer.publish(msg);
    return true;
  }

  CLI::Option* plan_id_option_ = nullptr;
  std::uint64_t plan_id_ = 0;
  std::string plan_file_, robots_dir_;
  bool force_ = false, start_ = false, abort_ = false;
  double timeout_s_ = 60.0;
  std::string record_dir_, motion_, controller_ = "centroidal_mpc", robot_ = "mini_cheetah";
  std::string record_plan_ = "plan.json", record_log_ = "sim.csv";
};

}  // namespace

std::unique_ptr<Command> make_execute_command() { return std::make_unique<ExecuteCommand>(); }

}  // namespace mato::cli
