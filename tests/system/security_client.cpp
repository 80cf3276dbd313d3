// A DDS participant that acts as whoever its environment says (MATO_DDS_SECURITY and
// MATO_DDS_IDENTITY, or neither: unauthenticated) and tries one thing on the domain, for
// security_system.cpp. It prints one line per event, for the test to read:
//   refused <reason>          Cyclone would not create the participant or the writer
//   writing                   the writer exists; samples go out from now on
//   matched <n>               readers matched after --seconds (0: nobody took the samples)
// Modes:
//   joint-command             JointCommand at 500 Hz (legs disabled, zero gains)
//   plan-request --id N --motion FILE   one PlanRequest for that motion
//   plan-cancel --id N        one PlanCancel
//   worker-status --worker NAME        an idle worker's heartbeat at 10 Hz
//   wholebody-answer --id N   a WholeBodyReference for plan N, iteration 1, as if solved
#include <iostream>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "mato/dds/dds.hpp"
#include "mato/motion/motion_spec_yaml.hpp"

namespace {

using namespace mato;
using namespace mato::dds;
constexpr Nanoseconds kSecond = 1'000'000'000;

void say(const std::string& line) { std::cout << line << std::endl; }

// Calls `send` every `period` for `seconds`, then reports how many readers matched.
template <typename T, typename Send>
int run(Writer<T>& writer, double seconds, Nanoseconds period, Send send) {
  say("writing");
  const Nanoseconds end = monotonic_ns() + static_cast<Nanoseconds>(seconds * 1e9);
  std::uint32_t matched = 0;
  while (monotonic_ns() < end) {
    send();
    matched = std::max(matched, writer.matched().current_count);
    std::this_thread::sleep_for(std::chrono::nanoseconds(period));
  }
  say(fmt::format("matched {}", std::max(matched, writer.matched().current_count)));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("mato DDS security test client");
  double seconds = 3.0;
  std::uint64_t id = 0;
  std::string motion_file, worker, robots_dir;
  app.add_option("--seconds", seconds, "how long to keep trying");
  app.require_subcommand(1);
  auto* command = app.add_subcommand("joint-command");
  auto* request = app.add_subcommand("plan-request");
  request->add_option("--id", id)->required();
  request->add_option("--motion", motion_file)->required();
  request->add_option("--robots", robots_dir)->required();
  auto* cancel = app.add_subcommand("plan-cancel");
  cancel->add_option("--id", id)->required();
  auto* status = app.add_subcommand("worker-status");
  status->add_option("--worker", worker)->required();
  auto* answer = app.add_subcommand("wholebody-answer");
  answer->add_option("--id", id)->required();
  CLI11_PARSE(app, argc, argv);

  std::optional<Participant> participant;
  try {
    participant.emplace(DomainConfig::from_environment());
  } catch (const std::exception& e) {
    say(std::string("refused participant: ") + e.what());
    return 0;
  }
  try {
    if (*command) {
      Writer<mato_msg_JointCommand> writer(*participant, topics::joint_command);
      mato_msg_JointCommand msg = to_msg(JointCommandData{});
      return run(writer, seconds, 2'000'000, [&] { writer.publish(msg); });
    }
    if (*request) {
      Writer<mato_msg_PlanRequest> writer(*participant, topics::plan_request);
      Sample<mato_msg_PlanRequest> msg =
          to_msg(motion::load_motion_spec(motion_file, robots_dir), id);
      bool sent = false;
      return run(writer, seconds, kSecond / 20, [&] {
        if (!sent && writer.matched().current_count > 0) writer.publish(msg), sent = true;
      });
    }
    if (*cancel) {
      Writer<mato_msg_PlanCancel> writer(*participant, topics::plan_cancel);
      Sample<mato_msg_PlanCancel> msg;
      msg->plan_id = id;
      assign(msg->reason, "security test");
      bool sent = false;
      return run(writer, seconds, kSecond / 20, [&] {
        if (!sent && writer.matched().current_count > 0) writer.publish(msg), sent = true;
      });
    }
    if (*status) {
      Writer<mato_msg_WorkerStatus> writer(*participant, topics::worker_status);
      Sample<mato_msg_WorkerStatus> msg;
      assign(msg->worker, worker);
      msg->state = mato_msg_WORKER_IDLE;
      msg->heartbeat_period_s = 0.1;
      return run(writer, seconds, kSecond / 10, [&] { writer.publish(msg); });
    }
    Writer<mato_msg_WholeBodyReference> writer(*participant, topics::wholebody_reference);
    Sample<mato_msg_WholeBodyReference> msg;
    msg->plan_id = id;
    msg->iteration = 1;
    assign(msg->worker, "ghost");
    msg->usable = false;
    assign(msg->reason, "answered by a participant that is not a worker");
    return run(writer, seconds, kSecond / 10, [&] { writer.publish(msg); });
  } catch (const std::exception& e) {
    say(std::string("refused writer: ") + e.what());
    return 0;
  }
}
