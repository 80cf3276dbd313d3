// `mato estop engage|release [--source NAME] [--reason TEXT] [--timeout S]`: the operator's
// e-stop on mato/estop (docs/cli.md). The gateway, mato-sim and mato-mpc latch it per source
// and writer: this process's engagement outlives it (its writer gone, a later `mato estop
// release --source NAME` releases it), but a writer that is still alive and engaged is released
// only by itself. The gateway and mato-sim persist the latch across their restarts, and after
// a release both stay disarmed until `mato arm`.
#include <cstdio>
#include <string>

#include "command.hpp"
#include "command_line.hpp"
#include "delivery.hpp"
#include "mato/dds/dds.hpp"

namespace mato::cli {
namespace {

class EStopCommand final : public Command {
 public:
  std::string name() const override { return "estop"; }
  std::string summary() const override {
    return "engage or release the e-stop (mato/estop) of the robot or sim";
  }

  void configure(CLI::App& app) override {
    app.add_option("action", action_, "engage | release")
        ->required()
        ->check(CLI::IsMember({"engage", "release"}));
    app.add_option("--source", source_,
                   "the e-stop source (a release names the source it releases)")
        ->capture_default_str();
    app.add_option("--reason", reason_, "said in the services' logs");
    app.add_option("--timeout", timeout_s_, "seconds to wait for a service that reads mato/estop")
        ->check(service::wait_seconds())
        ->capture_default_str();
    app.footer(
        "The gateway and mato-sim keep the latch across their restarts; after a release both stay "
        "disarmed until `mato arm`.\nExit status: 0 once every service reading mato/estop has the request, "
        "1 if none appeared within --timeout, 2 for bad arguments.");
  }

  int run() override {
    const bool engage = action_ == "engage";
    dds::Participant participant(dds::DomainConfig::from_environment());
    dds::Writer<mato_msg_EStop> writer(participant, dds::topics::estop);
    mato_msg_EStop msg{};
    dds::assign(msg.source, source_, "--source");
    msg.engaged = engage;
    dds::assign(msg.reason,
                reason_.empty() ? std::string(engage ? "mato estop engage" : "mato estop release")
                                : reason_,
                "--reason");
    const std::uint32_t readers = deliver(writer, msg, timeout_s_);
    if (readers == 0) {
      std::fprintf(stderr, "mato estop: nothing reads mato/estop on DDS domain %u within %.0f s\n",
                   participant.domain_id(), timeout_s_);
      return 1;
    }
    std::printf("e-stop %s (source '%s'), delivered to %u reader(s)%s\n",
                engage ? "ENGAGED" : "released", source_.c_str(), readers,
                engage ? "" : "; the gateway and mato-sim stay disarmed until `mato arm`");
    return 0;
  }

 private:
  std::string action_;
  std::string source_ = "operator";
  std::string reason_;
  double timeout_s_ = 10.0;
};

}  // namespace

std::unique_ptr<Command> make_estop_command() { return std::make_unique<EStopCommand>(); }

}  // namespace mato::cli
