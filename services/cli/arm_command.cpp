// `mato arm [--disarm] [--source NAME] [--reason TEXT] [--timeout S]`: the operator's arm on
// mato/arm (docs/cli.md). A gateway or mato-sim that starts, restarts or was e-stopped damps
// the legs until armed; arming is refused while the e-stop is latched. With a gateway or a
// mato-sim on the domain, waits for its GatewayStatus or SimStatus to say armed (or refused).
#include <cstdio>
#include <optional>
#include <string>

#include <spdlog/fmt/fmt.h>

#include "command.hpp"
#include "command_line.hpp"
#include "delivery.hpp"
#include "mato/dds/dds.hpp"

namespace mato::cli {
namespace {

class ArmCommand final : public Command {
 public:
  std::string name() const override { return "arm"; }
  std::string summary() const override {
    return "arm (or --disarm) the gateway or mato-sim: the legs follow the commands";
  }

  void configure(CLI::App& app) override {
    app.add_flag("--disarm", disarm_, "back to damping");
    app.add_option("--source", source_, "who arms, for the services' logs")->capture_default_str();
    app.add_option("--reason", reason_, "said in the services' logs");
    app.add_option("--timeout", timeout_s_,
                   "seconds to wait for a service that reads mato/arm, and for its answer")
        ->check(service::wait_seconds())
        ->capture_default_str();
    app.footer(
        "Exit status: 0 when delivered (and confirmed by the gateway and mato-sim on the domain), 1 if "
        "nothing reads mato/arm, a service refused (e-stop latched) or did not answer, 2 for bad arguments.");
  }

  int run() override {
    dds::Participant participant(dds::DomainConfig::from_environment());
    dds::Reader<mato_msg_GatewayStatus> gateway_statuses(participant, dds::topics::gateway_status);
    dds::Reader<mato_msg_SimStatus> sim_statuses(participant, dds::topics::sim_status);
    dds::Writer<mato_msg_ArmRequest> writer(participant, dds::topics::arm);
    // Before the request: the refusal counts to compare the answers with.
    Answer<mato_msg_GatewayStatus> gateway("gateway", gateway_statuses);
    Answer<mato_msg_SimStatus> sim("mato-sim", sim_statuses);
    gateway.read_before(300'000'000);
    sim.read_before(0);
    mato_msg_ArmRequest msg{};
    msg.arm = !disarm_;
    dds::assign(msg.source, source_, "--source");
    dds::assign(msg.reason,
                reason_.empty() ? std::string(disarm_ ? "mato arm --disarm" : "mato arm") : reason_,
                "--reason");
    const std::uint32_t readers = deliver(writer, msg, timeout_s_);
    if (readers == 0) {
      std::fprintf(stderr, "mato arm: nothing reads mato/arm on DDS domain %u within %.0f s\n",
                   participant.domain_id(), timeout_s_);
      return 1;
    }
    gateway.read_before(300'000'000);
    sim.read_before(0);
    if (!gateway.before && !sim.before) {  // neither status seen: delivered is all there is to know
      std::printf("%s request delivered to %u reader(s)\n", disarm_ ? "disarm" : "arm", readers);
      return 0;
    }
    const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(timeout_s_);
    while (monotonic_ns() < deadline && !(gateway.done() && sim.done())) {
      gateway.poll(!disarm_);
      sim.poll(!disarm_);
    }
    int status = 0;
    for (const AnswerText& a : {gateway.text(), sim.text()}) {
      if (a.line.empty()) continue;
      std::fprintf(a.ok ? stdout : stderr, "%s\n", a.line.c_str());
      if (!a.ok) status = 1;
    }
    return status;
  }

 private:
  struct AnswerText {
    bool ok = true;
    std::string line;  // empty: that service is not on the domain
  };

  // One service's answer in its status (GatewayStatus or SimStatus: both have armed,
  // arm_refusals and message).
  template <typename Status> struct Answer {
    Answer(const char* name, dds::Reader<Status>& statuses) : who(name), reader(statuses) {}
    const char* who;
    dds::Reader<Status>& reader;
    std::optional<Status> before;
    std::optional<Status> answer;
    bool refused = false;

    void read_before(Nanoseconds wait) {
      if (before) return;
      if (wait > 0) reader.wait_for_data(wait);
      for (auto& r : reader.take_valid(64)) before = r.data.get();
    }
    bool done() const { return !before || answer.has_value(); }
    void poll(bool arm) {
      if (done()) return;
      reader.wait_for_data(50'000'000);
      for (auto& r : reader.take_valid(16)) {
        const Status& s = r.data.get();
        if (s.armed == arm) {
          answer = s;
        } else if (arm && s.arm_refusals > before->arm_refusals) {
          answer = s;
          refused = true;
        }
        if (answer) return;
      }
    }
    AnswerText text() const {
      if (!before) return {};
      if (!answer) return {false, fmt::format("mato arm: the {} did not answer", who)};
      const std::string message(dds::text_of(answer->message));
      if (refused)
        return {false, fmt::format("mato arm: refused by the {}, the e-stop is latched: {}", who,
                                   message)};
      return {true, fmt::format("{} {}: {}", who, answer->armed ? "ARMED" : "disarmed", message)};
    }
  };

  bool disarm_ = false;
  std::string source_ = "operator";
  std::string reason_;
  double timeout_s_ = 10.0;
};

}  // namespace

std::unique_ptr<Command> make_arm_command() { return std::make_unique<ArmCommand>(); }

}  // namespace mato::cli
