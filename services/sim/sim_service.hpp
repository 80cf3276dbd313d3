#pragma once
// mato-sim's loop: a mato::sim::World behind DDS. JointCommand in (through the command gate),
// RobotState out; operator requests (mato/sim_control, or signals) and SimStatus out; the
// persisted e-stop latch and arming, with the gateway's contract (services/common/estop_latch.hpp,
// docs/safety.md): it starts disarmed and applies no controller command until an operator's arm;
// the full-rate log; systemd readiness and watchdog.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "control_signals.hpp"
#include "estop_latch.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/signal_stop.hpp"
#include "mato/dds/writer.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/sim/command_gate.hpp"
#include "mato/sim/disturbances.hpp"
#include "mato/sim/state_log.hpp"
#include "mato/sim/world.hpp"
#include "operator_request.hpp"
#include "service_config.hpp"

namespace mato::sim_service {

struct ServiceStats {
  std::uint64_t steps = 0;
  std::uint64_t published = 0;
  std::uint64_t resent = 0;
  std::uint64_t commands_received = 0;
  std::uint64_t resets = 0;
  std::uint64_t controls = 0;  // operator requests handled (signals and sim_control)
  double wall_seconds = 0.0;
  double sim_seconds = 0.0;  // advanced, resets included
};

// A SIM_STEP asks for at most this many physics steps (100 s at 1 kHz), so that one request
// cannot stall the loop for hours.
inline constexpr std::uint32_t kMaxStepsPerRequest = 100'000;

class SimService {
 public:
  // Builds the world (throws mato::Error if the robot or terrain cannot be built) and the DDS
  // endpoints on `participant`.
  // With a perturbation, `robot` and `spec` are the perturbed ones (perturbed_world.hpp); its
  // run-time parts (push, latency, sensor noise: sim::Disturbances) act in the loop.
  SimService(ServiceConfig config, const model::Robot& robot, const motion::MotionSpec& spec,
             const dds::Participant& participant,
             const std::optional<sim::Perturbation>& perturbation = std::nullopt);

  // Runs until a stop signal or the configured duration; returns the process exit status.
  // Tells systemd READY once the first state is out, pings its watchdog every loop, and
  // STOPPING at the end.
  int run(const dds::SignalStop& stop, ControlSignals& controls, SystemdNotifier& notifier);
  const ServiceStats& stats() const { return stats_; }
  std::string summary() const;

 private:
  void run_realtime(const dds::SignalStop& stop, ControlSignals& controls,
                    SystemdNotifier& notifier);
  void run_lockstep(const dds::SignalStop& stop, ControlSignals& controls,
                    SystemdNotifier& notifier);
  bool finished() const;
  // Signals, SimControl requests and e-stops that arrived.
  void poll_controls(ControlSignals& controls);
  void handle(const OperatorRequest& request);
  // Answers a malformed SimControl (last_control_ok false, the reason in SimStatus.message).
  void refuse(const mato_msg_SimControl& msg, const std::string& problem);
  // Carries out the request; returns why not, or an empty string.
  std::string carry_out(const OperatorRequest& request);
  void poll_estop();
  void poll_arm();
  // Offers every command that arrived to the gate (real time: the newest valid one wins).
  void take_commands();
  void offer(const mato_msg_JointCommand& msg);
  void reject(const std::string& reason);
  void physics_step();
  void publish();
  void resend();
  void reset(const sim::SpawnOptions& spawn);
  // SimStatus and a log line once per status_period of wall time, or now if something changed.
  void report_status(SystemdNotifier& notifier);
  void publish_status();
  sim::JointCommand initial_command() const;
  // Commands refused: by the gate, or (real time) dropped on arrival by the command reader.
  std::uint64_t commands_rejected() const {
    return gate_.rejected() + command_reader_.rejected_count();
  }

  ServiceConfig config_;
  model::Robot robot_;
  motion::MotionSpec spec_;
  sim::SpawnState spawn_;
  sim::World world_;
  sim::CommandGate gate_;
  std::optional<sim::Disturbances> disturbances_;
  std::optional<sim::StateLog> log_;
  dds::Writer<mato_msg_RobotState> state_writer_;
  dds::Reader<mato_msg_JointCommand> command_reader_;
  dds::Reader<mato_msg_SimControl> control_reader_;
  dds::Writer<mato_msg_SimStatus> status_writer_;
  service::EStopLatch estop_;
  service::ArmRequests arm_requests_;
  mato_msg_RobotState last_state_{};
  bool paused_ = false;
  ServiceStats stats_;
  Nanoseconds wall_start_ = 0;
  Nanoseconds last_publish_wall_ = 0;
  Nanoseconds last_reject_log_ = 0;
  std::uint64_t rejects_since_log_ = 0;
  Nanoseconds last_persist_log_ = 0;
  Nanoseconds last_status_ = 0;
  double status_sim_time_ = 0.0;   // stats_.sim_seconds at the last periodic status
  double real_time_factor_ = 0.0;  // over the last status period
  bool status_due_ = true;         // something changed since the last SimStatus
  std::uint64_t overruns_ = 0;
  // The last operator request handled, for SimStatus.
  std::uint64_t last_control_seq_ = 0;
  mato_msg_SimRequest last_control_request_ = mato_msg_SIM_RESET;
  bool last_control_ok_ = true;
  std::string last_control_problem_;
};

}  // namespace mato::sim_service
