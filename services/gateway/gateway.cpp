#include "gateway.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <spdlog/fmt/ranges.h>
#include <spdlog/spdlog.h>

#include "mato/hardware/emulated_robot.hpp"
#include "mato/hardware/serial_port.hpp"

namespace mato::gateway {
namespace {

using hardware::JointCommand;
using hardware::JointVector;
using hardware::SafetyMode;

double now_s() { return to_seconds(monotonic_ns()); }

static_assert(hardware::fault::kCommandTimeout == mato_msg_GATEWAY_FAULT_COMMAND_TIMEOUT &&
                  hardware::fault::kEStop == mato_msg_GATEWAY_FAULT_ESTOP &&
                  hardware::fault::kOrientation == mato_msg_GATEWAY_FAULT_ORIENTATION &&
                  hardware::fault::kNoJointState == mato_msg_GATEWAY_FAULT_NO_JOINT_STATE &&
                  hardware::fault::kNoOrientation == mato_msg_GATEWAY_FAULT_NO_ORIENTATION &&
                  hardware::fault::kCommandRejected == mato_msg_GATEWAY_FAULT_COMMAND_REJECTED &&
                  hardware::fault::kCommandClamped == mato_msg_GATEWAY_FAULT_COMMAND_CLAMPED &&
                  hardware::fault::kSoftStart == mato_msg_GATEWAY_FAULT_SOFT_START &&
                  hardware::fault::kNotArmed == mato_msg_GATEWAY_FAULT_NOT_ARMED,
              "the safety layer's fault bits are GatewayStatus.faults' (status.idl)");

mato_msg_GatewayMode to_msg(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::Disabled: return mato_msg_GATEWAY_DISABLED;
    case SafetyMode::Running: return mato_msg_GATEWAY_RUNNING;
    case SafetyMode::Damping: return mato_msg_GATEWAY_DAMPING;
    case SafetyMode::EStopped: return mato_msg_GATEWAY_ESTOPPED;
    case SafetyMode::Fault: return mato_msg_GATEWAY_FAULT;
  }
  return mato_msg_GATEWAY_FAULT;
}

JointCommand from_dds(const dds::JointCommandData& d) {
  JointCommand c;
  c.q_des = d.q_des;
  c.qd_des = d.qd_des;
  c.kp = d.kp;
  c.kd = d.kd;
  c.tau_ff = d.tau_ff;
  for (std::size_t leg = 0; leg < c.flags.size(); ++leg)
    c.flags[leg] = hardware::spine_flags(d.leg_mode[leg]);
  return c;
}

const model::SpineConfig& spine_of(const model::Robot& robot) {
  ensure(robot.config.spine.has_value(),
         "{}: the robot has no spine table; mato-gateway drives the Mini Cheetah",
         robot.config.yaml_path);
  return *robot.config.spine;
}

hardware::SafetyConfig safety_config(const GatewayConfig& config, const model::Robot& robot) {
  hardware::SafetyConfig safety = hardware::SafetyConfig::from_robot(robot.config);
  if (config.safety) safety = hardware::parse_safety_config(*config.safety, safety);
  ensure(
      config.imu.enabled || !safety.require_orientation,
      "imu.enabled is false but safety.require_orientation is true: the legs could only ever be damped");
  return safety;
}

estimation::EstimatorConfig estimator_config(const GatewayConfig& config) {
  estimation::EstimatorConfig estimator;
  if (config.estimator)
    estimator = estimation::parse_estimator_config(*config.estimator, estimator);
  return estimator;
}

}  // namespace

// The emulated robot and the thread that serves it (at a real-time priority just below the
// loop's, where permitted, so that its replies arrive within the transfer timeout).
struct Gateway::Emulation {
  Emulation(const model::Robot& robot, const GatewayConfig& config) {
    hardware::EmulatedRobotOptions options;
    options.cycle = config.period;
    options.spawn_height = config.emulator_spawn_height;
    options.imu_mounting = config.imu.mounting;
    robot_ = std::make_unique<hardware::EmulatedRobot>(robot, options);
    fifo_priority_ = std::max(0, config.realtime.fifo_priority - 1);
  }
  void start() {
    thread_ = std::thread([this] {
      if (fifo_priority_ > 0)
        enter_realtime(
            {.lock_memory = false, .fifo_priority = fifo_priority_, .prefault_stack_bytes = 0});
      while (!stop_.load(std::memory_order_relaxed)) robot_->serve(5'000'000);
    });
  }
  ~Emulation() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  std::unique_ptr<hardware::EmulatedRobot> robot_;
  int fifo_priority_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

Gateway::Gateway(GatewayConfig config)
    : config_(std::move(config)), robot_(model::load_robot(config_.robot_yaml)),
      conversion_(spine_of(robot_)), board_limits_(hardware::spine_board_limits(robot_.config)),
      safety_(safety_config(config_, robot_)), estimator_(robot_, estimator_config(config_)),
      participant_(config_.dds),
      command_reader_(participant_, dds::topics::joint_command, dds::Validation::OnArrival),
      estops_(participant_, config_.estop_file,
              "mato-gateway"),  // throws if the latch cannot be persisted
      arm_requests_(participant_, "mato-gateway"),
      state_writer_(participant_, dds::topics::robot_state),
      status_writer_(participant_, dds::topics::gateway_status),
      // Who commands the legs: mato-mpc alone; who arms them: an operator's `mato arm`.
      intruders_(participant_, {{std::string(dds::topics::joint_command.name), {"mato-mpc"}},
                                {std::string(dds::topics::arm.name), {"mato"}}}) {
  safety_.set_estop(estops_.engaged());
  spdlog::info("disarmed: damping until an operator arms (mato arm); e-stop latch in {}",
               config_.estop_file);
  std::unique_ptr<hardware::SpiTransport> transport;
  if (config_.spine_mode == SpineMode::Emulated) {
    emulation_ = std::make_unique<Emulation>(robot_, config_);
    const auto reply_timeout = static_cast<Nanoseconds>(0.5 * config_.period * 1e9);
    transport = std::make_unique<hardware::SocketSpiTransport>(emulation_->robot_->take_host_spi(),
                                                               reply_timeout);
    if (config_.imu.enabled) {
      imu_ = std::make_unique<hardware::Vn100Reader>(
          hardware::SerialPort(emulation_->robot_->imu_device(), 921600), config_.imu.mounting);
    }
    emulation_->start();
  } else {
    transport = std::make_unique<hardware::SpidevTransport>(config_.spidev);
    if (config_.imu.enabled) {
      auto reader = std::make_unique<hardware::Vn100Reader>(
          hardware::SerialPort(config_.imu.port, config_.imu.setup.initial_baud),
          config_.imu.mounting);
      if (config_.imu.configure && !reader->configure(config_.imu.setup))
        fail("VN-100 on {}: configuration failed: {}", config_.imu.port, reader->last_error());
      imu_ = std::move(reader);
    }
  }
  spdlog::info("spine: {}; IMU: {}; robot {}; domain {}", transport->describe(),
               imu_ ? imu_->describe() : std::string("none"), robot_.config.robot,
               participant_.domain_id());
  link_ = std::make_unique<hardware::SpineLink>(std::move(transport), conversion_,
                                                hardware::ReplyBounds::from_robot(robot_.config));
}

Gateway::~Gateway() = default;

void Gateway::log_throttled(double now, const std::string& text) {
  if (now - last_log_ < 1.0) return;  // at most one line a second from the loop
  last_log_ = now;
  spdlog::warn("{}", text);
}

void Gateway::take_commands(double now) {
  for (auto& received : command_reader_.take_valid(8)) {
    try {
      const hardware::OfferResult result =
          safety_.offer(from_dds(dds::from_msg(received.data.get())), now);
      if (result.verdict != hardware::Verdict::Accepted)
        log_throttled(
            now, fmt::format("JointCommand {}: {}",
                             result.verdict == hardware::Verdict::Rejected ? "rejected" : "clamped",
                             result.reason));
    } catch (const std::exception& e) {  // from_msg re-validates; never let a sample end the loop
      log_throttled(now, fmt::format("JointCommand dropped: {}", e.what()));
    }
  }
}

void Gateway::take_estops(double now) {
  const service::EStopEvents events = estops_.poll();
  safety_.set_estop(estops_.engaged());
  if (events.clear_requested) safety_.request_clear();
  if (!estops_.persist_error().empty())
    log_throttled(now, "e-stop latch not persisted: " + estops_.persist_error());
}

void Gateway::take_arm_requests() {
  arm_requests_.poll([this] { return safety_.arm(); }, [this] { safety_.disarm(); }, estops_);
}

void Gateway::poll_imu(double now) {
  if (!imu_) return;
  if (std::optional<hardware::ImuSample> sample = imu_->poll()) {
    imu_sample_ = sample;
    imu_time_ = now;
  }
}

hardware::SafetyState Gateway::safety_state(double now) const {
  hardware::SafetyState state;
  state.q = link_->measurement().q;
  state.qd = link_->measurement().qd;
  state.joints_valid =
      link_->missed_in_a_row() < static_cast<std::uint64_t>(config_.spine_max_missed);
  state.orientation_valid = imu_sample_.has_value() && now - imu_time_ <= config_.imu.stale_after;
  if (imu_sample_) state.orientation = imu_sample_->orientation;
  return state;
}

JointVector Gateway::measured_effort(const JointCommand& sent) const {
  const hardware::JointMeasurement& m = link_->measurement();
  JointVector tau = JointVector::Zero();
  for (int board = 0; board < hardware::kSpineBoards; ++board) {
    const hardware::BoardTorques spine =
        hardware::board_torques(conversion_.to_board(sent, board),
                                conversion_.to_spine_state(m.q, m.qd, board), board_limits_);
    conversion_.torques_from_spine(spine, board, tau);
  }
  return tau;
}

void Gateway::publish_state(const JointVector& effort, double now, double dt) {
  const hardware::SafetyState s = safety_state(now);
  if (!s.joints_valid) {  // no fresh joint state, no RobotState: a gap, never stale or made-up
                          // joints
    if (estimate_valid_) estimator_.reset();  // start over from the feet when feedback returns
    estimate_valid_ = false;
    return;
  }
  const hardware::JointMeasurement& m = link_->measurement();
  dds::RobotStateData state;
  state.base_source = dds::BaseSource::Unknown;
  state.q.tail<kNumJoints>() = m.q;
  state.v.tail<kNumJoints>() = m.qd;
  state.tau = effort;
  state.sim_time =
      to_nanoseconds(std::max(now - loop_start_, 0.0));  // the loop's clock, as mato-sim's
  state.foot_force_source = dds::ForceSource::None;      // world-frame forces need the orientation
  if (s.orientation_valid) {
    estimation::ImuReading imu;
    imu.orientation = imu_sample_->orientation;
    imu.angular_velocity = imu_sample_->angular_velocity;
    imu.linear_acceleration = imu_sample_->linear_acceleration;
    const estimation::BaseEstimate& e = estimator_.update(m.q, m.qd, effort, imu, dt);
    state.base_source = dds::BaseSource::Estimated;
    state.q.head<3>() = e.position;
    state.q.segment<4>(3) = e.orientation.coeffs();
    state.v.head<3>() = e.linear_velocity;
    state.v.segment<3>(3) = e.angular_velocity;
    state.imu.orientation = e.orientation;
    state.imu.angular_velocity = imu.angular_velocity;
    state.imu.linear_acceleration = imu.linear_acceleration;
    state.foot_contact = e.contact;
    for (int leg = 0; leg < kNumLegs; ++leg)
      state.foot_force.col(leg) = e.foot_forces[static_cast<std::size_t>(leg)];
    state.foot_force_source = dds::ForceSource::Estimated;
    estimate_valid_ = true;
  } else if (estimate_valid_) {
    estimator_.reset();  // IMU lost: start over from the feet when it returns
    estimate_valid_ = false;
  }
  mato_msg_RobotState msg = dds::to_msg(state);
  msg.header.stamp_ns =
      wall_ns();  // as publish() will stamp it, so that validate sees a real header
  msg.header.seq = state_writer_.last_seq() + 1;
  if (std::optional<std::string> problem = dds::validate(msg)) {
    ++invalid_states_;
    estimator_.reset();
    estimate_valid_ = false;
    log_throttled(now, "RobotState not published: " + *problem);
    return;
  }
  state_writer_.publish(msg);
}

void Gateway::publish_status(double now, const hardware::SafetyOutput& out, bool stopped,
                             PeriodicLoop& loop) {
  const bool mode_changed = !published_mode_ || *published_mode_ != out.mode;
  if (!stopped && !mode_changed && now < next_status_) return;
  next_status_ = now + 1.0 / config_.status_rate;
  published_mode_ = out.mode;
  const hardware::SafetyCounters& sc = safety_.counters();
  const hardware::SpineCounters& spine = link_->counters();
  mato_msg_GatewayStatus msg{};
  msg.mode = to_msg(out.mode);
  msg.spi_cycles = spine.cycles;
  msg.spi_checksum_errors = spine.checksum_errors;
  msg.command_timeouts = sc.timeouts;
  const double age = safety_.command_age(now);
  msg.last_command_age_ns = std::isfinite(age) ? to_nanoseconds(std::max(age, 0.0))
                                               : std::numeric_limits<std::int64_t>::max();
  msg.imu_ok = safety_state(now).orientation_valid;
  for (std::size_t leg = 0; leg < kNumLegs; ++leg)
    msg.leg_enabled[leg] = (out.command.flags[leg] & hardware::kFlagEnable) != 0;
  msg.faults =
      out.faults;  // the safety layer's bits are GatewayStatus's (checked at compile time above)
  msg.stopped = stopped;
  msg.realtime = realtime_.fifo && realtime_.memory_locked;
  msg.commands_accepted = sc.accepted;
  msg.commands_rejected = sc.rejected_nonfinite + sc.rejected_invalid + sc.rejected_limits +
                          command_reader_.rejected_count();
  msg.commands_clamped = sc.clamped_commands;
  msg.spi_transfer_errors = spine.transfer_errors;
  msg.spi_invalid_replies = spine.invalid_replies;
  msg.spi_zero_replies = spine.zero_replies;
  msg.spi_frozen_replies = spine.frozen_replies;
  msg.spi_out_of_range_replies = spine.out_of_range_replies;
  msg.armed = safety_.armed();
  msg.arm_refusals = sc.arm_refusals;
  msg.intruders = intruders_.count();
  if (const std::optional<dds::Intruder> intruder = intruders_.latest()) {
    std::string words = intruder->describe();
    if (words.size() >= sizeof(msg.intruder)) words.resize(sizeof(msg.intruder) - 1);
    dds::assign(msg.intruder, words, "GatewayStatus.intruder");
  }
  msg.estops = sc.estops;
  msg.orientation_trips = sc.orientation_trips;
  msg.invalid_states = invalid_states_;
  const LoopStats window = loop.take_stats();  // timing since the previous status
  msg.loop_cycles = window.cycles;
  msg.loop_overruns = window.overruns;
  msg.loop_missed_deadlines = window.missed_deadlines;
  msg.loop_latency_max_ns = std::max<Nanoseconds>(window.max_latency, 0);
  msg.loop_latency_mean_ns =
      std::max<Nanoseconds>(static_cast<Nanoseconds>(window.mean_latency), 0);
  msg.loop_work_max_ns = std::max<Nanoseconds>(window.max_work, 0);
  msg.loop_work_mean_ns = std::max<Nanoseconds>(static_cast<Nanoseconds>(window.mean_work), 0);
  msg.total_overruns = loop.total_stats().overruns;
  // For people: the mode and faults in words, and the most telling counters.
  std::string text = fmt::format(
      "{}{} faults={} rejected={} clamped={} timeouts={} overruns={} latency_max_us={:.0f}",
      stopped ? "stopped " : "", hardware::to_string(out.mode),
      hardware::describe_faults(out.faults), msg.commands_rejected, msg.commands_clamped,
      sc.timeouts, window.overruns, window.max_latency / 1e3);
  if (out.mode == SafetyMode::EStopped)
    text += fmt::format(" estop_by={}", fmt::join(estops_.engaged_sources(), ","));
  // Spine replies refused despite a good checksum: named only when there were any.
  if (spine.zero_replies + spine.frozen_replies + spine.out_of_range_replies > 0)
    text += fmt::format(" spi_zero={} spi_frozen={} spi_out_of_range={}", spine.zero_replies,
                        spine.frozen_replies, spine.out_of_range_replies);
  if (msg.intruders > 0) text += fmt::format(" intruders={}", msg.intruders);
  if (text.size() >= sizeof(msg.message)) text.resize(sizeof(msg.message) - 1);
  dds::assign(msg.message, text, "GatewayStatus.message");
  status_writer_.publish(msg);
  if (mode_changed)
    spdlog::info("mode {} ({})", hardware::to_string(out.mode),
                 hardware::describe_faults(out.faults));
}

int Gateway::run(std::optional<double> duration) {
  dds::SignalStop stop(participant_);
  SystemdNotifier notifier;
  realtime_ = enter_realtime(config_.realtime);
  PeriodicLoop loop(to_nanoseconds(config_.period));
  const double start = now_s();
  loop_start_ = start;
  double previous = start;
  hardware::SafetyOutput out;
  bool serving = false;
  while (!stop.requested() && (!duration || now_s() - start < *duration)) {
    loop.wait_next();
    const double now = now_s();
    const double dt = std::clamp(now - previous, 0.25 * config_.period, 4.0 * config_.period);
    previous = now;
    take_estops(now);
    take_arm_requests();
    take_commands(now);
    poll_imu(now);
    out = safety_.update(now, safety_state(now));
    if (!link_->exchange(out.command, now) && link_->counters().transfer_errors > 0)
      log_throttled(now, "spine: " + link_->transport().last_error());
    publish_state(measured_effort(out.command), now, dt);
    publish_status(now, out, false, loop);
    if (!serving) {  // one whole cycle done: the spine answered or not, DDS is up
      notifier.ready(fmt::format("serving, mode {}", hardware::to_string(out.mode)));
      serving = true;
    }
    notifier.watchdog();
  }
  notifier.stopping();
  // Leave the legs off.
  out.command = JointCommand::disabled();
  out.mode = SafetyMode::Disabled;
  link_->exchange(out.command, now_s());
  publish_status(now_s(), out, true, loop);
  status_writer_.wait_for_acks(500'000'000);
  const LoopStats& total = loop.total_stats();
  spdlog::info(
      "stopped after {} cycles: {} overruns, wake-up latency max {:.0f} us mean {:.0f} us, work max {:.0f} us",
      total.cycles, total.overruns, total.max_latency / 1e3, total.mean_latency / 1e3,
      total.max_work / 1e3);
  return 0;
}

}  // namespace mato::gateway
