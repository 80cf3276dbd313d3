#include "control_client.hpp"

#include <ostream>

#include <spdlog/fmt/fmt.h>

#include "mato/core/error.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/writer.hpp"
#include "operator_request.hpp"

namespace mato::sim_service {

namespace {

constexpr Nanoseconds kPoll = 50'000'000;

const char* drives_name(mato_msg_SimDrives drives) {
  switch (drives) {
    case mato_msg_SIM_DRIVES_COMMAND: return "command";
    case mato_msg_SIM_DRIVES_DAMPING: return "damping";
    case mato_msg_SIM_DRIVES_OFF: return "off";
  }
  return "?";
}

mato_msg_SimControl control_of(const ControlClientOptions& o) {
  mato_msg_SimControl msg{};
  if (o.request == "reset") {
    msg.request = mato_msg_SIM_RESET;
    if (o.spawn == "configured") msg.spawn = mato_msg_SIM_SPAWN_CONFIGURED;
    else if (o.spawn == "standing") msg.spawn = mato_msg_SIM_SPAWN_STANDING;
    else if (o.spawn == "air") msg.spawn = mato_msg_SIM_SPAWN_AIR;
    else fail("--spawn must be configured, standing or air, got '{}'", o.spawn);
    msg.drop_height = o.drop_height;
  } else if (o.request == "pause") {
    msg.request = mato_msg_SIM_PAUSE;
  } else if (o.request == "resume") {
    msg.request = mato_msg_SIM_RESUME;
  } else if (o.request == "step") {
    msg.request = mato_msg_SIM_STEP;
    msg.steps = o.steps;
  } else if (o.request == "gravity") {
    msg.request = mato_msg_SIM_SET_GRAVITY;
    ensure(o.gravity.size() == 3, "gravity needs --gravity x y z (3 numbers), got {}",
           o.gravity.size());
    for (int i = 0; i < 3; ++i) msg.gravity[i] = o.gravity[static_cast<std::size_t>(i)];
  } else {
    fail("unknown request '{}': reset, pause, resume, step or gravity", o.request);
  }
  if (std::optional<std::string> problem = out_of_range(msg))
    fail("{}", *problem);  // mato-sim would refuse it
  return msg;
}

// The newest status satisfying `pred` before the deadline.
template <typename Pred>
std::optional<mato_msg_SimStatus> wait_status(dds::Reader<mato_msg_SimStatus>& reader,
                                              Nanoseconds deadline, Pred&& pred) {
  while (monotonic_ns() < deadline) {
    for (auto& received : reader.take_valid(32))
      if (pred(received.data.get())) return received.data.get();
    reader.wait_for_data(kPoll);
  }
  return std::nullopt;
}

}  // namespace

std::string describe(const mato_msg_SimStatus& s) {
  return fmt::format(
      "clock={} paused={} drives={} estopped={} armed={} timed_out={} sim_time={:.6f} steps={} resets={} rtf={:.3f} "
      "overruns={} commands={}/{}/{} timeouts={} gravity=({}, {}, {}) message=\"{}\"",
      s.clock == mato_msg_SIM_CLOCK_REALTIME ? "realtime" : "lockstep", s.paused ? 1 : 0,
      drives_name(s.drives), s.estopped ? 1 : 0, s.armed ? 1 : 0, s.command_timed_out ? 1 : 0,
      static_cast<double>(s.sim_time_ns) / 1e9, s.steps, s.resets, s.real_time_factor, s.overruns,
      s.commands_received, s.commands_accepted, s.commands_rejected, s.command_timeouts,
      s.gravity[0], s.gravity[1], s.gravity[2], dds::text_of(s.message));
}

int run_control_client(const ControlClientOptions& options, const dds::DomainConfig& domain,
                       std::ostream& out, std::ostream& err) {
  mato_msg_SimControl msg = control_of(options);  // bad options throw before DDS starts
  const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(options.timeout);
  dds::Participant participant(domain);
  dds::Writer<mato_msg_SimControl> writer(participant, dds::topics::sim_control);
  dds::Reader<mato_msg_SimStatus> reader(participant, dds::topics::sim_status);
  // The latched status tells how many requests the simulator had handled before ours: the
  // answer is the first status past that count carrying our seq (every run of this tool
  // starts its writer's seq at 1, so the seq alone would match an older answer).
  const std::optional<mato_msg_SimStatus> before =
      writer.wait_for_readers(1, deadline - monotonic_ns())
          ? wait_status(reader, deadline, [](const mato_msg_SimStatus&) { return true; })
          : std::nullopt;
  if (!before) {
    err << "mato-sim control: no simulator on domain " << participant.domain_id() << " within "
        << options.timeout << " s\n";
    return 2;
  }
  writer.publish(msg);
  const std::uint64_t seq = writer.last_seq();
  const std::uint64_t handled = before->controls_handled;
  const std::optional<mato_msg_SimStatus> answer =
      wait_status(reader, deadline, [&](const mato_msg_SimStatus& s) {
        return s.controls_handled > handled && s.last_control_seq == seq;
      });
  if (!answer) {
    err << "mato-sim control: no answer to '" << options.request << "' within " << options.timeout
        << " s\n";
    return 2;
  }
  out << "mato-sim control " << options.request << ": "
      << (answer->last_control_ok ? "done" : "refused") << "; " << describe(*answer) << "\n";
  return answer->last_control_ok ? 0 : 1;
}

int run_status_client(double timeout, const dds::DomainConfig& domain, std::ostream& out,
                      std::ostream& err) {
  const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(timeout);
  dds::Participant participant(domain);
  dds::Reader<mato_msg_SimStatus> reader(participant, dds::topics::sim_status);
  const std::optional<mato_msg_SimStatus> status =
      wait_status(reader, deadline, [](const mato_msg_SimStatus&) { return true; });
  if (!status) {
    err << "mato-sim status: no simulator on domain " << participant.domain_id() << " within "
        << timeout << " s\n";
    return 2;
  }
  out << "mato-sim status: " << describe(*status) << "\n";
  return 0;
}

}  // namespace mato::sim_service
