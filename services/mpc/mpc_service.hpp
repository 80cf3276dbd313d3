#pragma once
// mato-mpc: RobotState and Trajectory in, JointCommand out at a fixed rate, ControllerStatus a
// few times per second. Two threads:
//  * the control loop (the caller of run()): absolute-deadline periodic loop (core/realtime),
//    SCHED_FIFO and mlockall where permitted, or one tick per new state with the lock-step
//    clock; each tick takes the newest state, any new plan and operator request from the
//    mailboxes, runs the supervisor (which re-solves the MPC at its own rate), publishes the
//    command and pets the systemd watchdog. Nothing in it allocates (Cyclone's write path
//    aside, see docs/control.md);
//  * a DDS thread: takes and validates samples, converts them, builds plans (checked against
//    the robot), tracks e-stops and execution requests, publishes the status, frees plans no
//    longer used.
#include <array>
#include <atomic>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "mailboxes.hpp"
#include "mato/control/supervisor.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/convert_execution.hpp"
#include "mato/dds/dds.hpp"
#include "mato/dds/intruder_watch.hpp"
#include "mato/estimation/contact_estimator.hpp"
#include "mato/estimation/leg_kinematics.hpp"
#include "mato/estimation/state_estimator.hpp"
#include "operator_signals.hpp"
#include "service_config.hpp"
#include "start_conditions.hpp"

namespace mato::mpc_service {

class MpcService {
 public:
  MpcService(const ServiceConfig& config, dds::Participant& participant);
  ~MpcService();
  MpcService(const MpcService&) = delete;
  MpcService& operator=(const MpcService&) = delete;

  // Runs the control loop until `stop` is requested; returns the exit status.
  int run(const dds::SignalStop& stop, OperatorSignals& operators);

 private:
  struct StatusSnapshot {
    control::SupervisorStatus status;
    LoopStats loop;
  };

  void dds_thread_main();
  void take_states();
  // Counts and logs a RobotState that never reaches the controller (throttled: one line a second).
  void reject_state(const std::string& problem, std::uint64_t seq);
  void take_trajectories();
  void take_estops();
  void take_execution_requests();
  void take_health();
  // One control tick at controller time `now` (s) with the newest state sample.
  void tick(double now, const StateSample& sample, bool have_state, double state_age,
            OperatorSignals& operators);
  void apply(const ExecutionOrder& order);
  void publish_status();
  void publish_command(const control::JointCommand& command, control::Mode mode,
                       std::uint64_t plan_id);
  void note(std::string text);  // shown in the status message for a while
  // Replaces state's base pose and twist by the state estimator's, from data's joints and IMU.
  void estimate_base(const dds::RobotStateData& data, control::RobotState& state);

  ServiceConfig config_;
  model::Robot robot_;
  dds::Participant& participant_;
  dds::Reader<mato_msg_RobotState> state_reader_;
  dds::Reader<mato_msg_Trajectory> trajectory_reader_;
  dds::Reader<mato_msg_EStop> estop_reader_;
  dds::Reader<mato_msg_ExecutionRequest> execution_reader_;
  dds::Reader<mato_msg_GatewayStatus> gateway_status_reader_;
  dds::Reader<mato_msg_SimStatus> sim_status_reader_;
  dds::Writer<mato_msg_JointCommand> command_writer_;
  dds::Writer<mato_msg_ControllerStatus> status_writer_;
  dds::IntruderWatch intruders_;  // strangers writing plans, starts or e-stops, named in the status
  StartConditions start_conditions_;  // before supervisor_, which holds a pointer to it
  control::Supervisor supervisor_;
  estimation::LegKinematics contact_kinematics_;  // contact_source Estimated (DDS thread)
  estimation::ContactEstimator contact_estimator_;
  std::optional<estimation::StateEstimator> base_estimator_;  // estimate_base (DDS thread)
  Nanoseconds last_state_time_ = -1;  // sim time of the last estimator update

  StateMailbox states_;
  std::uint64_t last_state_seq_ = 0;  // DDS thread: lock-step answers each state once
  // RobotStates rejected before the controller: the total (read by the status), the latest
  // reason, and the DDS thread's log throttle.
  std::atomic<std::uint64_t> states_rejected_{0};
  std::mutex rejection_mutex_;
  std::string last_rejection_;
  std::uint64_t rejections_since_log_ = 0;
  Nanoseconds last_rejection_log_ = 0;
  PlanStore plans_;
  ExecutionMailbox execution_;
  SystemdNotifier systemd_;
  std::atomic<bool> estop_{false};
  std::map<std::string, bool> estop_sources_;  // DDS thread only

  std::mutex status_mutex_;
  StatusSnapshot snapshot_;  // written by the loop (try_lock), read by the DDS thread
  std::mutex note_mutex_;
  std::string note_;
  Nanoseconds note_time_ = 0;

  std::atomic<bool> running_{true};
  std::thread dds_thread_;
};

}  // namespace mato::mpc_service
