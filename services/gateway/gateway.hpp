#pragma once
// mato-gateway's loop: DDS <-> spine SPI + IMU through the safety layer and the state
// estimator, at a fixed rate on absolute deadlines (docs/gateway.md). A thin shell: every
// decision is in mato::hardware (SafetyLayer, SpineLink, Vn100Reader) and mato::estimation.
//
// It comes up disarmed (damping) and with the persisted e-stop latch restored; an ArmRequest
// from an operator arms it (docs/gateway.md, "Arming and the e-stop latch").
//
// Each cycle: take EStop, ArmRequest and JointCommand samples (invalid ones are counted and
// dropped), poll the IMU, let the safety layer choose the command, exchange it with both boards,
// estimate the base, publish RobotState; GatewayStatus at status_rate and on every mode change.
#include <atomic>
#include <memory>
#include <optional>
#include <thread>

#include "estop_latch.hpp"
#include "gateway_config.hpp"
#include "mato/core/realtime.hpp"
#include "mato/core/systemd_notify.hpp"
#include "mato/dds/dds.hpp"
#include "mato/dds/intruder_watch.hpp"
#include "mato/estimation/state_estimator.hpp"
#include "mato/hardware/imu.hpp"
#include "mato/hardware/safety.hpp"
#include "mato/hardware/spine_board_emulator.hpp"
#include "mato/hardware/spine_link.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::hardware {
class EmulatedRobot;
}

namespace mato::gateway {

class Gateway {
 public:
  // Loads the robot, opens the spine and the IMU (or starts the emulated robot), joins DDS.
  // Throws mato::Error naming what could not be set up.
  explicit Gateway(GatewayConfig config);
  ~Gateway();
  Gateway(const Gateway&) = delete;
  Gateway& operator=(const Gateway&) = delete;

  // Runs until SIGINT / SIGTERM, or for `duration` seconds; leaves the legs disabled.
  int run(std::optional<double> duration);

 private:
  struct Emulation;

  void take_commands(double now);
  void take_estops(double now);
  void take_arm_requests();
  void poll_imu(double now);
  hardware::SafetyState safety_state(double now) const;
  hardware::JointVector measured_effort(const hardware::JointCommand& sent) const;
  void publish_state(const hardware::JointVector& effort, double now, double dt);
  void publish_status(double now, const hardware::SafetyOutput& out, bool stopped,
                      PeriodicLoop& loop);
  void log_throttled(double now, const std::string& text);

  GatewayConfig config_;
  model::Robot robot_;
  hardware::SpineConversion conversion_;
  hardware::SpineBoardLimits board_limits_;
  hardware::SafetyLayer safety_;
  estimation::StateEstimator estimator_;
  std::unique_ptr<hardware::SpineLink> link_;
  std::unique_ptr<hardware::ImuSource> imu_;
  std::unique_ptr<Emulation>
      emulation_;  // after link_ and imu_: its thread stops before they close

  dds::Participant participant_;
  dds::Reader<mato_msg_JointCommand> command_reader_;
  service::EStopLatch estops_;  // persisted (services/common/estop_latch.hpp)
  service::ArmRequests arm_requests_;
  dds::Writer<mato_msg_RobotState> state_writer_;
  dds::Writer<mato_msg_GatewayStatus> status_writer_;
  dds::IntruderWatch
      intruders_;  // strangers writing JointCommand or ArmRequest, named in the status

  std::optional<hardware::ImuSample> imu_sample_;
  double imu_time_ = -1e9;
  double loop_start_ = 0.0;  // s, monotonic: RobotState.sim_time_ns counts from here
  bool estimate_valid_ = false;
  std::uint64_t invalid_states_ = 0;
  std::optional<hardware::SafetyMode> published_mode_;
  double next_status_ = 0.0;
  double last_log_ = -1e9;
  RealtimeSetup realtime_;
};

}  // namespace mato::gateway
