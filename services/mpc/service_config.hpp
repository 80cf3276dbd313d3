#pragma once
// mato-mpc's configuration (services/mpc/mato-mpc.yaml documents every key): the robot, the
// control library's settings (section `control`, see mato/control/config.hpp), the loop, the
// status rate and the DDS domain. The file overrides the defaults, the command line the file.
#include <optional>
#include <string>
#include <vector>

#include "mato/control/config.hpp"
#include "mato/control/state_bounds.hpp"
#include "mato/core/realtime.hpp"
#include "mato/dds/domain.hpp"
#include "mato/estimation/contact_estimator.hpp"
#include "mato/estimation/state_estimator.hpp"

namespace mato::mpc_service {

// What paces the control loop.
//   Realtime  absolute deadlines at rate_hz on the monotonic clock (the robot)
//   Lockstep  one tick per new RobotState (by header.seq), the controller's time advancing by
//             1 / rate_hz per tick: with mato-sim's lock-step clock (steps_per_command physics
//             steps = one control period) the closed loop is deterministic whatever the load
enum class LoopClock { Realtime, Lockstep };

enum class ContactSource { None, GroundTruth, Estimated };

// What must be healthy before a plan starts (docs/control.md, "Safe starts"):
//   Gateway  the robot: the latest GatewayStatus is fresh, not stopped, armed, RUNNING, without
//            e-stop, orientation, joint-state, IMU or command-timeout faults
//   Sim      the sim role (no gateway): the latest SimStatus is fresh, not e-stopped, not
//            paused, the drives following the commands
//   None     tests that play the robot themselves
enum class HealthSource { Gateway, Sim, None };
const char* to_string(HealthSource source);
const char* to_string(ContactSource source);

struct ServiceConfig {
  std::string robot_yaml;  // deploy/robots/<robot>.yaml
  control::ControlConfig control;
  double rate_hz = 500.0;  // JointCommand rate (the Mini Cheetah's 500 Hz loop)
  LoopClock clock = LoopClock::Realtime;
  double status_rate_hz = 5.0;  // ControllerStatus rate
  RealtimeOptions realtime{.lock_memory = true, .fifo_priority = 80, .cpu = -1};
  std::optional<Vec3> gravity;  // overrides the model's (e.g. zero for reorientation)
  // Where the touchdown handler's contact flags come from, besides its knee-impact detector:
  //   None         none (knee impacts alone)
  //   GroundTruth  RobotState.foot_contact (the simulator's flags; YAML `true`)
  //   Estimated    mato-mpc's own estimate from the measured joint torques and the leg
  //                kinematics (estimation::ContactEstimator: f = -J^-T tau, hysteresis)
  ContactSource contact_source = ContactSource::None;
  estimation::ContactConfig contact_estimator;
  // Where the base pose and twist come from: RobotState's (the simulator's ground truth), or
  // mato-mpc's own estimation::StateEstimator on the measured joints and IMU (YAML
  // `base_state: estimated`, the estimator's settings under `estimator:`).
  bool estimate_base = false;
  estimation::EstimatorConfig estimator;
  HealthSource health = HealthSource::Gateway;
  double health_timeout =
      0.5;  // s: a status older than this is no health (sim: 3 s, its status is 1 Hz)
  // The executed plan ids (control::ExecutedPlans); empty: the state directory's
  // mato-mpc.executed (services/common/state_directory.hpp).
  std::string executed_plans_file;
  // Ranges every RobotState must be in before the controller sees it (YAML `state_bounds`).
  control::StateBounds state_bounds;
  // The processes that may write mato/estop besides none (YAML `estop_writers`): any other is
  // named as an intruder (watched_writers.hpp). An e-stop button's bridge or a dashboard that
  // engages e-stops under its own process name belongs here.
  std::vector<std::string> estop_writers{"mato"};
  dds::DomainConfig dds = dds::DomainConfig::from_environment();
};

// The service's own keys; `control` holds a control config parsed against the robot.
ServiceConfig load_service_config(const std::string& path, const std::string& robot_override);
// Defaults for a robot (no file).
ServiceConfig default_service_config(const std::string& robot_yaml);
void validate(const ServiceConfig& config);
// "realtime" / "lockstep"; anything else throws mato::Error naming what is accepted.
LoopClock parse_loop_clock(const std::string& text);

}  // namespace mato::mpc_service
