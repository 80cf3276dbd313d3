#include "sim_service.hpp"

#include <spdlog/spdlog.h>

#include "convert.hpp"
#include "mato/dds/topics.hpp"
#include "mato/dds/validate.hpp"
#include "pacer.hpp"

namespace mato::sim_service {

namespace {

constexpr Nanoseconds kSecond = 1'000'000'000;

// Lock-step states go reliable, so a lock-step controller that reads them reliably never
// misses one (a best-effort reader still matches).
dds::QosProfile state_qos(ClockMode clock) {
  return clock == ClockMode::LockStep ? dds::profiles::command : dds::topics::robot_state.qos;
}

mato_msg_SimDrives to_msg(sim::MotorMode mode) {
  switch (mode) {
    case sim::MotorMode::Command: return mato_msg_SIM_DRIVES_COMMAND;
    case sim::MotorMode::Damping: return mato_msg_SIM_DRIVES_DAMPING;
    case sim::MotorMode::Off: return mato_msg_SIM_DRIVES_OFF;
  }
  return mato_msg_SIM_DRIVES_OFF;
}

const char* spawn_name(const sim::SpawnOptions& spawn) {
  return spawn.mode == sim::SpawnMode::Standing ? "standing" : "in the air";
}

}  // namespace

SimService::SimService(ServiceConfig config, const model::Robot& robot,
                       const motion::MotionSpec& spec, const dds::Participant& participant,
                       const std::optional<sim::Perturbation>& perturbation)
    : config_(std::move(config)), robot_(robot), spec_(spec),
      spawn_(sim::spawn_state(robot_, spec_, config_.spawn)),
      world_(robot_, spec_.terrain, config_.sim),
      gate_(sim::CommandLimits::from_config(config_.sim.motors, kNumJoints),
            config_.command_timeout, initial_command()),
      state_writer_(participant, dds::topics::robot_state, state_qos(config_.clock)),
      // Real time: only the newest command counts, so a bad sample is dropped before it enters
      // the keep-last reader and can never displace a good one (docs/sim.md). Lock-step: every
      // sample is a tick of the controller, valid or not, so each is taken and judged.
      command_reader_(participant, dds::topics::joint_command,
                      config_.clock == ClockMode::LockStep ? dds::Validation::OnTake
                                                           : dds::Validation::OnArrival),
      control_reader_(participant, dds::topics::sim_control),
      status_writer_(participant, dds::topics::sim_status),
      estop_(participant, config_.estop_file,
             "mato-sim"),  // throws if the latch cannot be persisted
      arm_requests_(participant, "mato-sim") {
  validate(config_);
  gate_.set_estop(estop_.engaged());  // a latch from before this start: damping from the first step
  if (perturbation) {
    const double sample_period = config_.clock == ClockMode::LockStep
                                     ? config_.steps_per_command * config_.sim.time_step
                                     : config_.publish_every * config_.sim.time_step;
    disturbances_.emplace(*perturbation, robot_.config, config_.sim.time_step, sample_period);
    spdlog::info(
        "mato-sim: disturbances: push {:.3f} N s at t = {:.3f} s, latency {} step(s), sensor noise {}",
        perturbation->push_impulse.norm(), perturbation->push_time, disturbances_->latency_steps(),
        disturbances_->has_sensor_noise() ? fmt::format("x {}", perturbation->sensor_noise)
                                          : "off");
  }
  world_.set_state(spawn_.q, spawn_.v);
  world_.set_motor_mode(gate_.update(0.0));
  spdlog::info(
      "mato-sim: disarmed: no controller command is applied until an operator arms (mato arm); "
      "e-stop latch in {}",
      config_.estop_file);
  if (!config_.log_path.empty()) log_.emplace(config_.log_path, robot_.model);
  spdlog::info(
      "mato-sim: {} on motion '{}', {} clock, h = {} s, gravity ({}, {}, {}), "
      "friction {}, spawn {} at ({:.3f}, {:.3f}, {:.3f}){}",
      robot_.model.name, spec_.name, to_string(config_.clock), config_.sim.time_step,
      config_.sim.gravity.x(), config_.sim.gravity.y(), config_.sim.gravity.z(),
      config_.sim.contact.friction, spawn_name(config_.spawn), spawn_.q[0], spawn_.q[1],
      spawn_.q[2], log_ ? ", logging to " + config_.log_path : "");
}

sim::JointCommand SimService::initial_command() const {
  if (!config_.hold_until_first_command) return sim::JointCommand::zero(kNumJoints);
  VecX kp(kNumJoints), kd(kNumJoints);
  for (int j = 0; j < kNumJoints; ++j) {
    kp[j] = robot_.config.kp[static_cast<std::size_t>(j % kJointsPerLeg)];
    kd[j] = robot_.config.kd[static_cast<std::size_t>(j % kJointsPerLeg)];
  }
  return sim::JointCommand::hold(spawn_.q.tail(kNumJoints), kp, kd);
}

int SimService::run(const dds::SignalStop& stop, ControlSignals& controls,
                    SystemdNotifier& notifier) {
  wall_start_ = monotonic_ns();
  last_status_ = wall_start_;
  if (config_.clock == ClockMode::RealTime) {
    run_realtime(stop, controls, notifier);
  } else {
    run_lockstep(stop, controls, notifier);
  }
  notifier.stopping();
  stats_.wall_seconds = to_seconds(monotonic_ns() - wall_start_);
  if (log_) log_->flush();
  status_due_ = true;
  publish_status();
  status_writer_.wait_for_acks(200'000'000);
  spdlog::info("{}", summary());
  return 0;
}

bool SimService::finished() const {
  return config_.duration > 0.0 && world_.time() >= config_.duration - 1e-12;
}

void SimService::run_realtime(const dds::SignalStop& stop, ControlSignals& controls,
                              SystemdNotifier& notifier) {
  RealTimePacer pacer(to_nanoseconds(config_.sim.time_step));
  int since_publish = 0;
  publish();
  publish_status();
  notifier.ready("simulating in real time");
  pacer.start();
  while (!stop.requested() && !finished()) {
    poll_controls(controls);
    take_commands();
    if (!paused_) physics_step();
    if (++since_publish >= config_.publish_every) {
      publish();
      since_publish = 0;
    }
    pacer.wait();
    overruns_ = pacer.overruns();
    notifier.watchdog();
    report_status(notifier);
  }
}

void SimService::run_lockstep(const dds::SignalStop& stop, ControlSignals& controls,
                              SystemdNotifier& notifier) {
  publish();
  publish_status();
  notifier.ready("simulating in lock-step");
  while (!stop.requested() && !finished()) {
    poll_controls(controls);
    command_reader_.wait_for_data(10'000'000);
    std::size_t taken = 0;
    for (;;) {
      std::vector<dds::Received<mato_msg_JointCommand>> samples = command_reader_.take(16);
      if (samples.empty()) break;
      for (const auto& sample : samples) {
        // Every received command is one tick of the controller, valid or not (a rejected one
        // leaves the last valid command in force for the tick). E-stops and controls that
        // arrived before it apply to its tick.
        ++taken;
        poll_controls(controls);
        offer(sample.data.get());
        if (paused_) continue;
        for (int k = 0; k < config_.steps_per_command && !finished(); ++k) physics_step();
        publish();
      }
    }
    if (taken == 0 && monotonic_ns() - last_publish_wall_ > to_nanoseconds(config_.lockstep_resend))
      resend();
    notifier.watchdog();
    report_status(notifier);
  }
}

void SimService::poll_controls(ControlSignals& controls) {
  for (ControlRequest signal = controls.poll(); signal != ControlRequest::None;
       signal = controls.poll())
    handle(request_of(signal));
  for (const auto& sample : control_reader_.take(8)) {
    const mato_msg_SimControl& msg = sample.data.get();
    if (std::optional<std::string> error = dds::validate(msg)) {
      refuse(msg, *error);  // answered, so the operator learns why nothing happened
    } else if (std::optional<std::string> range = out_of_range(msg)) {
      refuse(msg, *range);
    } else {
      handle(request_of(msg, config_.spawn.drop_height));
    }
  }
  poll_estop();
  poll_arm();
}

void SimService::poll_arm() {
  // Every request is answered by a SimStatus (mato arm waits for it), changed or not.
  if (arm_requests_.poll([this] { return gate_.arm(); }, [this] { gate_.disarm(); }, estop_) > 0)
    status_due_ = true;
}

void SimService::refuse(const mato_msg_SimControl& msg, const std::string& problem) {
  ++stats_.controls;
  last_control_seq_ = msg.header.seq;
  // An out-of-range request is reported as the previous one: SimStatus carries only valid enums.
  if (msg.request >= mato_msg_SIM_RESET && msg.request <= mato_msg_SIM_SET_GRAVITY)
    last_control_request_ = msg.request;
  last_control_ok_ = false;
  last_control_problem_ = problem;
  spdlog::warn("mato-sim: sim_control request refused: {}", problem);
  status_due_ = true;
  publish_status();
}

void SimService::handle(const OperatorRequest& request) {
  const std::string problem = carry_out(request);
  ++stats_.controls;
  last_control_seq_ = request.seq.value_or(0);
  last_control_request_ = to_msg(request.action, paused_);
  last_control_ok_ = problem.empty();
  last_control_problem_ = problem;
  if (!problem.empty())
    spdlog::warn("mato-sim: {} ({}) refused: {}", to_string(request.action), request.origin,
                 problem);
  status_due_ = true;
  publish_status();  // answer every request at once
}

std::string SimService::carry_out(const OperatorRequest& request) {
  switch (request.action) {
    case OperatorAction::Reset: {
      const sim::SpawnOptions spawn = request.spawn.value_or(config_.spawn);
      try {
        reset(spawn);
      } catch (const std::exception& e) {  // e.g. a foothold out of reach: keep running as before
        return std::string("cannot spawn ") + spawn_name(spawn) + ": " + e.what();
      }
      spdlog::info("mato-sim: reset ({}), spawn {} at ({:.3f}, {:.3f}, {:.3f})", request.origin,
                   spawn_name(spawn), spawn_.q[0], spawn_.q[1], spawn_.q[2]);
      return {};
    }
    case OperatorAction::Pause:
    case OperatorAction::Resume:
    case OperatorAction::TogglePause: {
      const bool was = paused_;
      paused_ = request.action == OperatorAction::TogglePause
                    ? !paused_
                    : request.action == OperatorAction::Pause;
      if (paused_ != was)
        spdlog::info("mato-sim: {} at t = {:.3f} s ({})", paused_ ? "paused" : "resumed",
                     world_.time(), request.origin);
      return {};
    }
    case OperatorAction::Step: {
      if (config_.clock == ClockMode::RealTime && !paused_)
        return "stepping needs the real-time simulator paused";
      if (request.steps > kMaxStepsPerRequest)
        return fmt::format("{} steps asked, at most {} per request", request.steps,
                           kMaxStepsPerRequest);
      for (std::uint32_t k = 0; k < request.steps && !finished(); ++k) physics_step();
      publish();
      return {};
    }
    case OperatorAction::SetGravity:
      world_.set_gravity(request.gravity);
      spdlog::info("mato-sim: gravity ({}, {}, {}) from t = {:.3f} s ({})", request.gravity.x(),
                   request.gravity.y(), request.gravity.z(), world_.time(), request.origin);
      return {};
  }
  return "unknown request";
}

void SimService::poll_estop() {
  const service::EStopEvents events = estop_.poll();
  if (!estop_.persist_error().empty() &&
      monotonic_ns() - last_persist_log_ >= kSecond) {  // retried every poll
    spdlog::error("mato-sim: e-stop latch not persisted: {}", estop_.persist_error());
    last_persist_log_ = monotonic_ns();
  }
  if (events.changed) {
    gate_.set_estop(estop_.engaged());
    if (estop_.engaged())
      spdlog::warn("mato-sim: e-stop engaged ({}): drives damping, latched", estop_.describe());
    status_due_ = true;
  }
  if (events.clear_requested && gate_.estopped()) {
    if (gate_.clear_estop()) {
      spdlog::info(
          "mato-sim: e-stop cleared: damping until an operator arms and a valid command follows");
    } else {
      spdlog::warn("mato-sim: e-stop clear refused, still engaged: {}", estop_.describe());
    }
    status_due_ = true;
  }
}

void SimService::take_commands() {
  for (;;) {
    std::vector<dds::Received<mato_msg_JointCommand>> samples = command_reader_.take(16);
    if (samples.empty()) return;
    for (const auto& sample : samples) offer(sample.data.get());
  }
}

void SimService::offer(const mato_msg_JointCommand& msg) {
  ++stats_.commands_received;
  try {
    if (std::optional<std::string> error = dds::validate(msg)) {
      gate_.note_rejected();
      reject(*error);
      return;
    }
    if (std::optional<std::string> error =
            gate_.offer(joint_command_of(dds::from_msg(msg)), world_.time()))
      reject("JointCommand." + *error);
  } catch (const std::exception& e) {  // never let a sample take the simulator down
    reject(e.what());
  }
}

void SimService::reject(const std::string& reason) {
  ++rejects_since_log_;
  const Nanoseconds now = monotonic_ns();
  if (now - last_reject_log_ < kSecond) return;  // at most one line a second
  spdlog::warn(
      "mato-sim: rejected {} command(s) in the last second, the last valid command holds; latest: {} "
      "({} rejected in total)",
      rejects_since_log_, reason, commands_rejected());
  rejects_since_log_ = 0;
  last_reject_log_ = now;
}

void SimService::physics_step() {
  const sim::MotorMode mode = gate_.update(world_.time());
  if (mode != world_.motor_mode()) {
    const char* why = gate_.estopped()                 ? " (e-stop)"
                      : gate_.disarmed_after_driving() ? " (disarmed)"
                      : gate_.awaiting_command()       ? " (e-stop cleared, no command since)"
                                                       : " (command timeout)";
    spdlog::warn("mato-sim: drives {} at t = {:.3f} s{}", sim::to_string(mode), world_.time(),
                 mode == sim::MotorMode::Damping ? why : "");
    status_due_ = true;
  }
  world_.set_motor_mode(mode);
  world_.set_command(disturbances_ ? disturbances_->before_step(world_, gate_.command())
                                   : gate_.command());
  world_.step();
  ++stats_.steps;
  stats_.sim_seconds += config_.sim.time_step;
  if (log_) log_->write(world_.state(), gate_.command());
}

void SimService::publish() {
  last_state_ = dds::to_msg(
      robot_state_of(disturbances_ ? disturbances_->measured(world_.state()) : world_.state()));
  state_writer_.publish(last_state_);
  last_publish_wall_ = monotonic_ns();
  ++stats_.published;
}

void SimService::resend() {
  // The same sample again (same header.seq): a controller answers each seq once.
  state_writer_.write(last_state_);
  last_publish_wall_ = monotonic_ns();
  ++stats_.resent;
}

void SimService::reset(const sim::SpawnOptions& spawn) {
  sim::SpawnState next = sim::spawn_state(robot_, spec_, spawn);  // throws before anything changes
  spawn_ = std::move(next);
  world_.set_state(spawn_.q, spawn_.v);
  world_.reset_clock();
  gate_.reset(initial_command());
  if (disturbances_) disturbances_->reset();
  world_.set_motor_mode(gate_.update(0.0));
  ++stats_.resets;
  publish();
}

void SimService::report_status(SystemdNotifier& notifier) {
  const Nanoseconds now = monotonic_ns();
  const double wall = to_seconds(now - last_status_);
  if (wall < config_.status_period) {
    if (status_due_) publish_status();
    return;
  }
  real_time_factor_ = wall > 0.0 ? (stats_.sim_seconds - status_sim_time_) / wall : 0.0;
  const std::string line = fmt::format(
      "t = {:.3f} s, real-time factor {:.3f}, overruns {}, commands {} accepted / {} rejected, timeouts {}, "
      "drives {}{}{}{}",
      world_.time(), real_time_factor_, overruns_, gate_.accepted(), commands_rejected(),
      gate_.timeouts(), sim::to_string(world_.motor_mode()), gate_.armed() ? "" : ", not armed",
      gate_.estopped() ? ", e-stop" : "", paused_ ? ", paused" : "");
  spdlog::info("mato-sim: {}", line);
  notifier.status(line);
  last_status_ = now;
  status_sim_time_ = stats_.sim_seconds;
  status_due_ = true;
  publish_status();
}

void SimService::publish_status() {
  if (!status_due_) return;
  status_due_ = false;
  mato_msg_SimStatus msg{};
  msg.clock = config_.clock == ClockMode::RealTime ? mato_msg_SIM_CLOCK_REALTIME
                                                   : mato_msg_SIM_CLOCK_LOCKSTEP;
  msg.paused = paused_;
  msg.drives = to_msg(world_.motor_mode());  // of the last step (a change is published after it)
  msg.estopped = gate_.estopped();
  msg.armed = gate_.armed();
  msg.arm_refusals = gate_.arm_refusals();
  msg.command_timed_out = gate_.timed_out();
  msg.sim_time_ns = to_nanoseconds(world_.time());
  msg.steps = world_.state().step;
  msg.resets = stats_.resets;
  msg.real_time_factor = real_time_factor_;
  msg.overruns = overruns_;
  msg.commands_received = stats_.commands_received + command_reader_.rejected_count();
  msg.commands_accepted = gate_.accepted();
  msg.commands_rejected = commands_rejected();
  msg.command_timeouts = gate_.timeouts();
  for (int i = 0; i < 3; ++i) msg.gravity[i] = world_.gravity()[i];
  msg.last_control_seq = last_control_seq_;
  msg.last_control_request = last_control_request_;
  msg.last_control_ok = last_control_ok_;
  msg.controls_handled = stats_.controls;
  std::string text =
      last_control_ok_
          ? fmt::format("{}, {}, drives {}{}", paused_ ? "paused" : "running",
                        gate_.armed() ? "armed" : "not armed", sim::to_string(world_.motor_mode()),
                        gate_.estopped() ? ", e-stop: " + estop_.describe() : "")
          : "last request refused: " + last_control_problem_;
  if (text.size() >= sizeof(msg.message)) text.resize(sizeof(msg.message) - 1);
  dds::assign(msg.message, text, "SimStatus.message");
  status_writer_.publish(msg);
}

std::string SimService::summary() const {
  const double rtf = stats_.wall_seconds > 0.0 ? stats_.sim_seconds / stats_.wall_seconds : 0.0;
  return fmt::format(
      "mato-sim: steps={} sim_time={:.6f} wall={:.3f} rtf={:.3f} overruns={} published={} resent={} "
      "received={} accepted={} rejected={} timeouts={} estops={} resets={} controls={}",
      stats_.steps, stats_.sim_seconds, stats_.wall_seconds, rtf, overruns_, stats_.published,
      stats_.resent, stats_.commands_received + command_reader_.rejected_count(), gate_.accepted(),
      commands_rejected(), gate_.timeouts(), gate_.estops(), stats_.resets, stats_.controls);
}

}  // namespace mato::sim_service
