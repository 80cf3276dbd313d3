#pragma once
// mato-sim's loop: a mato::sim::World behind DDS. JointCommand in (through the command gate),
// RobotState out, e-stop and operator controls, the full-rate log, status lines.
#include <cstdint>
#include <memory>
#include <optional>

#include "control_signals.hpp"
#include "estop_monitor.hpp"
#include "mato/dds/reader.hpp"
#include "mato/dds/signal_stop.hpp"
#include "mato/dds/writer.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/sim/command_gate.hpp"
#include "mato/sim/state_log.hpp"
#include "mato/sim/world.hpp"
#include "service_config.hpp"

namespace mato::sim_service {

struct ServiceStats {
  std::uint64_t steps = 0;
  std::uint64_t published = 0;
  std::uint64_t resent = 0;
  std::uint64_t commands_received = 0;
  double wall_seconds = 0.0;
  double sim_seconds = 0.0;  // advanced, resets included
};

class SimService {
 public:
  // Builds the world (throws mato::Error if the robot or terrain cannot be built) and the DDS
  // endpoints on `participant`.
  SimService(ServiceConfig config, const model::Robot& robot, const motion::MotionSpec& spec,
             const dds::Participant& participant);

  // Runs until a stop signal or the configured duration; returns the process exit status.
  int run(const dds::SignalStop& stop, ControlSignals& controls);
  const ServiceStats& stats() const { return stats_; }
  std::string summary() const;

 private:
  void run_realtime(const dds::SignalStop& stop, ControlSignals& controls);
  void run_lockstep(const dds::SignalStop& stop, ControlSignals& controls);
  bool finished() const;
  void poll_controls(ControlSignals& controls);
  // Offers every command that arrived to the gate (real time: the newest valid one wins).
  void take_commands();
  void offer(const mato_msg_JointCommand& msg);
  void reject(const std::string& reason);
  void physics_step();
  void publish();
  void resend();
  void reset();
  void report_status();  // a status line once per status_period of wall time
  sim::JointCommand initial_command() const;

  ServiceConfig config_;
  model::Robot robot_;
  sim::SpawnState spawn_;
  sim::World world_;
  sim::CommandGate gate_;
  std::optional<sim::StateLog> log_;
  dds::Writer<mato_msg_RobotState> state_writer_;
  dds::Reader<mato_msg_JointCommand> command_reader_;
  EStopMonitor estop_;
  mato_msg_RobotState last_state_{};
  bool paused_ = false;
  ServiceStats stats_;
  Nanoseconds wall_start_ = 0;
  Nanoseconds last_publish_wall_ = 0;
  Nanoseconds last_reject_log_ = 0;
  std::uint64_t rejects_since_log_ = 0;
  Nanoseconds last_status_ = 0;
  double status_sim_time_ = 0.0;  // stats_.sim_seconds at the last status line
  std::uint64_t overruns_ = 0;
};

}  // namespace mato::sim_service
