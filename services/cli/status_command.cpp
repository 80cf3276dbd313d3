// `mato status [--wait S]`: every service's status on the DDS domain (docs/cli.md), from the
// latched status topics: the gateway, mato-mpc, mato-sim, each mato-cen and each mato-wbd.
// A service that has stopped may still show its last status (latched); the gateway says so.
#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include "command.hpp"
#include "command_line.hpp"
#include "mato/dds/dds.hpp"
#include "status_lines.hpp"

namespace mato::cli {
namespace {

class StatusCommand final : public Command {
 public:
  std::string name() const override { return "status"; }
  std::string summary() const override { return "every service's status on the DDS domain"; }

  void configure(CLI::App& app) override {
    app.add_option("--wait", wait_s_,
                   "seconds to listen for the services (their statuses are latched)")
        ->check(service::wait_seconds())
        ->capture_default_str();
    app.footer(
        "One line per service: mato-gateway, mato-mpc, mato-sim, each mato-cen and mato-wbd. "
        "Exit status: 0 if any service answered, 1 if none did, 2 for bad arguments.");
  }

  int run() override {
    dds::Participant participant(dds::DomainConfig::from_environment());
    dds::Reader<mato_msg_GatewayStatus> gateway(participant, dds::topics::gateway_status);
    dds::Reader<mato_msg_ControllerStatus> controller(participant, dds::topics::controller_status);
    dds::Reader<mato_msg_SimStatus> sim(participant, dds::topics::sim_status);
    dds::Reader<mato_msg_PlannerStatus> planners(participant, dds::topics::planner_status);
    dds::Reader<mato_msg_WorkerStatus> workers(participant, dds::topics::worker_status);
    std::map<std::string, std::string> lines;  // by service (and instance): the newest line
    const Nanoseconds deadline = monotonic_ns() + to_nanoseconds(wait_s_);
    while (monotonic_ns() < deadline) {
      for (auto& r : gateway.take_valid(16)) lines["1 gateway"] = status_line(r.data.get());
      for (auto& r : controller.take_valid(16)) lines["2 mpc"] = status_line(r.data.get());
      for (auto& r : sim.take_valid(16)) lines["3 sim"] = status_line(r.data.get());
      for (auto& r : planners.take_valid(64))
        lines["4 cen " + std::string(dds::text_of(r.data->planner))] = status_line(r.data.get());
      for (auto& r : workers.take_valid(64))
        lines["5 wbd " + std::string(dds::text_of(r.data->worker))] = status_line(r.data.get());
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    if (lines.empty()) {
      std::fprintf(stderr, "mato status: no service answered on DDS domain %u within %.1f s\n",
                   participant.domain_id(), wait_s_);
      return 1;
    }
    for (const auto& [key, line] : lines) std::printf("%s\n", line.c_str());
    return 0;
  }

 private:
  double wait_s_ = 1.5;
};

}  // namespace

std::unique_ptr<Command> make_status_command() { return std::make_unique<StatusCommand>(); }

}  // namespace mato::cli
