// mato-sim: the ODE simulator as a process. JointCommand in, RobotState out; real time or
// lock-step (docs/sim.md). main only parses, builds and turns errors into exit statuses:
// anything wrong with the robot, motion or config files is one line on stderr and exit 2
// (its own, "mato-sim: error: ...": mato-sim also exits 2 when it fails while running).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "control_client.hpp"
#include "control_signals.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/participant.hpp"
#include "mato/dds/signal_stop.hpp"
#include "mato/motion/motion_spec_yaml.hpp"
#include "mato/sim/ode_runtime.hpp"
#include "operator_request.hpp"
#include "perturbed_world.hpp"
#include "service_config.hpp"
#include "service_main.hpp"
#include "sim_service.hpp"
#include "state_directory.hpp"
#include "user_signals.hpp"

namespace {

struct Options {
  std::string motion;
  std::string robots_dir;
  std::string robot;
  std::string config;
  std::string clock;
  std::optional<int> steps_per_command;
  std::optional<double> time_step;
  std::string spawn;
  std::optional<double> drop_height;
  std::optional<double> duration;
  std::optional<double> command_timeout;
  std::string log;
  std::string perturbation;
  std::string seed;
  std::string perturbation_record;
  std::string estop_file;
};

mato::sim_service::ServiceConfig build_config(const Options& o,
                                              const mato::motion::MotionSpec& spec) {
  using namespace mato::sim_service;
  ServiceConfig config = default_config(spec);
  if (!o.config.empty()) config = load_service_config(o.config, config);
  if (!o.clock.empty()) config.clock = parse_clock_mode(o.clock);
  if (o.steps_per_command) config.steps_per_command = *o.steps_per_command;
  if (o.time_step) config.sim.time_step = *o.time_step;
  if (!o.spawn.empty()) config.spawn.mode = parse_spawn_mode(o.spawn);
  if (o.drop_height) config.spawn.drop_height = *o.drop_height;
  if (o.duration) config.duration = *o.duration;
  if (o.command_timeout) config.command_timeout = *o.command_timeout;
  if (!o.log.empty()) config.log_path = o.log;
  if (!o.perturbation.empty()) config.perturbation_ranges = o.perturbation;
  if (!o.seed.empty()) config.perturbation_seed = parse_perturbation_seed(o.seed);
  if (!o.perturbation_record.empty()) config.perturbation_record = o.perturbation_record;
  if (!o.estop_file.empty()) config.estop_file = o.estop_file;
  if (config.estop_file.empty())
    config.estop_file = (mato::service::state_directory() / "mato-sim.estop").string();
  validate(config);
  return config;
}

}  // namespace

int main(int argc, char** argv) {
  // Before any thread exists (DDS starts its own), so that every thread blocks them.
  // The control signals (control_signals.hpp); a failure is one line and exit 1.
  if (const int status = mato::service::block_user_signals_or_fail("mato-sim")) return status;

  mato::service::CommandLine command_line(
      "mato-sim: ODE simulator of a mato robot (JointCommand in, RobotState out)", "mato-sim");
  CLI::App& app = command_line.app();
  Options o;
  app.add_option(
      "--motion", o.motion,
      "motion spec (YAML): robot, terrain, gravity, initial pose (required to simulate)");
  app.add_option("--robots-dir", o.robots_dir,
                 "directory of <robot>.yaml (default: <motion dir>/../robots)");
  app.add_option("--robot", o.robot, "robot YAML (default: <robots-dir>/<motion's robot>.yaml)");
  app.add_option("--config", o.config, "sim config (YAML: sim, service, dds sections)");
  app.add_option("--clock", o.clock, "realtime | lockstep");
  using mato::service::seconds_in;
  using mato::service::whole_number_in;
  namespace ss = mato::sim_service;
  app.add_option("--steps-per-command", o.steps_per_command,
                 "lock-step: physics steps per JointCommand")
      ->check(whole_number_in(1, ss::kMaxStepsPerCommand));
  // ODE's integrator is first order: a free-floating robot's angular momentum drifts in
  // proportion to the step (docs/sim.md, "Time step"), so momentum-only motions step finer.
  app.add_option("--time-step", o.time_step,
                 "physics step (s), ODE's dWorldStep; default the config's (1 ms)")
      ->check(mato::service::number_in(1e-5, 0.01, "s"));
  app.add_option("--spawn", o.spawn, "standing | air");
  app.add_option("--drop-height", o.drop_height, "spawn in the air this high above the pose (m)")
      ->check(mato::service::number_in(0.0, ss::kMaxSpawnDropHeight, "m"));
  app.add_option("--duration", o.duration,
                 "stop after this much sim time (s); 0 runs until stopped")
      ->check(seconds_in(0.0, ss::kMaxDuration));
  app.add_option("--command-timeout", o.command_timeout,
                 "sim time without a valid command before damping (s)")
      ->check(seconds_in(ss::kMinCommandTimeout, ss::kMaxCommandTimeout));
  app.add_option("--log", o.log, "write the full-rate CSV log here");
  app.add_option("--perturbation", o.perturbation,
                 "model-error ranges (YAML, e.g. deploy/perturbations/nominal.yaml)");
  app.add_option("--seed", o.seed, "seed that draws the perturbation instance (default 0)");
  app.add_option("--perturbation-record", o.perturbation_record,
                 "write the drawn instance here (one line of JSON)");
  app.add_option(
      "--estop-file", o.estop_file,
      "persisted e-stop latch (default: $STATE_DIRECTORY/mato-sim.estop, else /var/lib/mato/mato-sim.estop)");
  // The operator's tools for a simulator that is already running (docs/sim.md).
  app.require_subcommand(0, 1);
  mato::sim_service::ControlClientOptions control;
  CLI::App* control_cmd = app.add_subcommand(
      "control", "send a SimControl request and print the SimStatus answering it");
  control_cmd->add_option("request", control.request, "reset | pause | resume | step | gravity")
      ->required();
  control_cmd->add_option("--steps", control.steps, "step: physics steps")
      ->check(whole_number_in(1, ss::kMaxStepsPerRequest));
  control_cmd->add_option("--spawn", control.spawn, "reset: configured | standing | air");
  control_cmd
      ->add_option("--drop-height", control.drop_height, "reset, air: m (0: the simulator's own)")
      ->check(mato::service::number_in(0.0, ss::kMaxDropHeight, "m"));
  control_cmd->add_option("--gravity", control.gravity, "gravity: x y z (m/s^2)")
      ->expected(3)
      ->check(mato::service::number_in(-ss::kMaxGravity, ss::kMaxGravity, "m/s^2"));
  control_cmd->add_option("--timeout", control.timeout, "s to wait for the simulator's answer")
      ->check(mato::service::wait_seconds())
      ->capture_default_str();
  double status_timeout = 10.0;
  CLI::App* status_cmd = app.add_subcommand("status", "print the simulator's latest SimStatus");
  status_cmd->add_option("--timeout", status_timeout, "s to wait for a SimStatus")
      ->check(mato::service::wait_seconds())
      ->capture_default_str();
  if (const auto exit_status = command_line.parse(argc, argv)) return *exit_status;
  if (control_cmd->parsed() || status_cmd->parsed()) {
    try {
      const mato::dds::DomainConfig domain = mato::dds::DomainConfig::from_environment();
      return control_cmd->parsed()
                 ? mato::sim_service::run_control_client(control, domain, std::cout, std::cerr)
                 : mato::sim_service::run_status_client(status_timeout, domain, std::cout,
                                                        std::cerr);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mato-sim: error: %s\n", e.what());
      return 2;
    }
  }
  if (o.motion.empty()) {
    std::fprintf(stderr, "mato-sim: error: --motion is required to simulate\n");
    return 2;
  }

  try {
    namespace fs = std::filesystem;
    const std::string robots_dir =
        !o.robots_dir.empty() ? o.robots_dir
                              : (fs::path(o.motion).parent_path() / ".." / "robots").string();
    const mato::motion::MotionSpec spec = mato::motion::load_motion_spec(o.motion, robots_dir);
    const std::string robot_yaml =
        !o.robot.empty() ? o.robot : (fs::path(robots_dir) / (spec.robot + ".yaml")).string();
    const mato::model::Robot robot = mato::model::load_robot(robot_yaml);
    const mato::sim_service::WorldInputs world =
        mato::sim_service::world_inputs(build_config(o, spec), robot, spec);
    mato::sim::ensure_ode_initialized();

    mato::dds::Participant participant(world.config.dds);
    mato::dds::SignalStop stop(participant);
    mato::sim_service::ControlSignals controls;
    mato::sim_service::SimService service(world.config, world.robot, world.spec, participant,
                                          world.perturbation);
    mato::SystemdNotifier notifier;
    const int status = service.run(stop, controls, notifier);
    std::printf("%s\n", service.summary().c_str());
    std::fflush(stdout);
    return status;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mato-sim: error: %s\n", e.what());
    return 2;
  }
}
