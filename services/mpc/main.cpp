// mato-mpc: the online controller as a process (docs/control.md). main parses, builds and
// turns errors into exit statuses (services/common/service_main.hpp): a bad robot or config
// file is one line on stderr, exit 2.
#include <string>

#include "command_line.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/signal_stop.hpp"
#include "mpc_service.hpp"
#include "operator_signals.hpp"
#include "service_config.hpp"
#include "service_main.hpp"
#include "user_signals.hpp"

int main(int argc, char** argv) {
  // The operator signals, before DDS starts its threads; a failure is one line and exit 1.
  if (const int status = mato::service::block_user_signals_or_fail("mato-mpc")) return status;

  mato::service::CommandLine command_line(
      "mato-mpc: online controller (RobotState + Trajectory in, JointCommand out)", "mato-mpc");
  CLI::App& app = command_line.app();
  std::string robot, config_path, controller, clock;
  double rate_hz = 0.0;
  int fifo_priority = -1;
  app.add_option("--robot", robot,
                 "robot YAML (deploy/robots/<robot>.yaml); overrides the config's");
  app.add_option("--config", config_path,
                 "mato-mpc config (YAML; services/mpc/mato-mpc.yaml documents it)");
  app.add_option("--controller", controller,
                 "centroidal_mpc | convex_mpc | joint_pd (overrides the config)");
  app.add_option("--rate-hz", rate_hz, "control rate (Hz)")
      ->check(mato::service::number_in(1.0, 10000.0, "Hz"));
  app.add_option("--clock", clock,
                 "realtime | lockstep (one tick per RobotState, for mato-sim --clock lockstep)");
  app.add_option("--fifo-priority", fifo_priority, "SCHED_FIFO priority 1..99, 0 for none")
      ->check(mato::service::whole_number_in(0, 99));
  if (const auto exit_status = command_line.parse(argc, argv)) return *exit_status;

  using namespace mato::mpc_service;
  const auto built = mato::service::build_config(command_line.process(), [&] {
    ServiceConfig config = config_path.empty() ? default_service_config(robot)
                                               : load_service_config(config_path, robot);
    if (!controller.empty()) {
      if (controller == "centroidal_mpc")
        config.control.kind = mato::control::ControllerKind::CentroidalMpc;
      else if (controller == "convex_mpc")
        config.control.kind = mato::control::ControllerKind::ConvexMpc;
      else if (controller == "joint_pd")
        config.control.kind = mato::control::ControllerKind::JointPd;
      else
        mato::fail("--controller '{}': expected centroidal_mpc, convex_mpc or joint_pd",
                   controller);
    }
    if (rate_hz > 0) config.rate_hz = rate_hz;
    if (!clock.empty()) config.clock = parse_loop_clock(clock);
    if (fifo_priority >= 0) config.realtime.fifo_priority = fifo_priority;
    validate(config);
    return config;
  });
  if (!built) return mato::service::kExitBadConfig;
  const ServiceConfig& config = *built;
  return mato::service::run_or_fail(command_line.process(), [&] {
    mato::dds::Participant participant(config.dds);
    mato::dds::SignalStop stop(participant);
    OperatorSignals operators;
    MpcService service(config, participant);
    return service.run(stop, operators);
  });
}
