#pragma once
// mato-sim's configuration: the world (mato::sim::SimConfig, section `sim`), how the service
// drives it (section `service`) and where it meets the others (section `dds`). Defaults come
// from the motion (gravity, friction) and are overridden by the file, then by the command line.
#include <cstdint>
#include <optional>
#include <string>

#include "mato/dds/domain.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/sim/sim_config.hpp"
#include "mato/sim/spawn.hpp"

namespace mato::sim_service {

// Real time: paced to the wall clock, publishes every `publish_every` steps, reports the
// real-time factor and overruns. Lock-step: advances `steps_per_command` steps per received
// JointCommand and then publishes, as fast as the commands come (deterministic).
enum class ClockMode { RealTime, LockStep };

// Ranges of the service's numbers, the same in the config file and on the command line (beyond
// them a number is an operator's typo, and a duration of 1e300 s overflows the int64 ns clock).
inline constexpr int kMaxStepsPerCommand = 1000;     // physics steps per JointCommand (lock-step)
inline constexpr int kMaxPublishEvery = 1000;        // physics steps per RobotState
inline constexpr double kMaxDuration = 1e6;          // s of sim time (11.6 days)
inline constexpr double kMinCommandTimeout = 0.001;  // s of sim time
inline constexpr double kMaxCommandTimeout = 10.0;   // s
inline constexpr double kMaxPeriod = 60.0;           // s: status_period, lockstep_resend
inline constexpr double kMaxSpawnDropHeight = 10.0;  // m (as a SimControl reset's, kMaxDropHeight)

struct ServiceConfig {
  sim::SimConfig sim;
  ClockMode clock = ClockMode::RealTime;
  int steps_per_command = 2;     // lock-step: physics steps per command (2 = a 500 Hz controller)
  int publish_every = 1;         // real time: RobotState every N physics steps
  double command_timeout = 0.1;  // s of sim time without a valid command -> damping
  sim::SpawnOptions spawn;       // standing or in the air
  bool hold_until_first_command = true;  // hold the spawn pose with the YAML gains, else limp
  std::string log_path;                  // full-rate CSV; empty: none
  // The persisted e-stop latch; empty: the state directory's mato-sim.estop
  // (services/common/state_directory.hpp), filled in by main.
  std::string estop_file;
  double status_period = 1.0;    // s of wall time between status lines
  double lockstep_resend = 0.1;  // s of wall time without a command before the state is re-sent
  double duration = 0.0;         // s of sim time to run, 0 = until stopped
  // Model error (sim/perturbation.hpp): ranges file (empty: the nominal robot), the seed that
  // draws the instance, and where to write the instance as JSON (empty: the log line only).
  std::string perturbation_ranges;
  std::uint64_t perturbation_seed = 0;
  std::string perturbation_record;
  dds::DomainConfig dds = dds::DomainConfig::from_environment();
};

const char* to_string(ClockMode mode);
ClockMode parse_clock_mode(const std::string& text);             // "realtime" | "lockstep"
sim::SpawnMode parse_spawn_mode(const std::string& text);        // "standing" | "air"
std::uint64_t parse_perturbation_seed(const std::string& text);  // decimal, [0, 2^64)

// The physics step of a motion without gravity (s).
inline constexpr double kFreeFloatingTimeStep = 2.5e-4;

// Defaults seeded from the motion: gravity, the planner's friction coefficient, and the step:
// 1 ms with 2 steps per command, or kFreeFloatingTimeStep with 8 (and RobotState every 4th)
// for a motion without gravity.
ServiceConfig default_config(const motion::MotionSpec& spec);
// Reads `path` (sections sim, service, dds; all optional) over `defaults`.
ServiceConfig load_service_config(const std::string& path, const ServiceConfig& defaults);
void validate(const ServiceConfig& config);

}  // namespace mato::sim_service
