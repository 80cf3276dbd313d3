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

}  // namespace

SimService::SimService(ServiceConfig config, const model::Robot& robot, const motion::MotionSpec& spec,
                       const dds::Participant& participant)
    : config_(std::move(config)),
      robot_(robot),
      spawn_(sim::spawn_state(robot_, spec, config_.spawn)),
      world_(robot_, spec.terrain, config_.sim),
      gate_(sim::CommandLimits::from_config(config_.sim.motors, kNumJoints), config_.command_timeout,
            initial_command()),
      state_writer_(participant, dds::topics::robot_state, state_qos(config_.clock)),
      command_reader_(participant, dds::topics::joint_command),
      estop_(participant) {
  validate(config_);
  world_.set_state(spawn_.q, spawn_.v);
  world_.set_motor_mode(sim::MotorMode::Command);
  if (!config_.log_path.empty()) log_.emplace(config_.log_path, robot_.model);
  spdlog::info("mato-sim: {} on motion '{}', {} clock, h = {} s, gravity ({}, {}, {}), "
               "friction {}, spawn {} at ({:.3f}, {:.3f}, {:.3f}){}",
               robot_.model.name, spec.name, to_string(config_.clock),
               config_.sim.time_step, config_.sim.gravity.x(), config_.sim.gravity.y(), config_.sim.gravity.z(),
               config_.sim.contact.friction, config_.spawn.mode == sim::SpawnMode::Standing ? "standing" : "in the air",
               spawn_.q[0], spawn_.q[1], spawn_.q[2], log_ ? ", logging to " + config_.log_path : "");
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

int SimService::run(const dds::SignalStop& stop, ControlSignals& controls) {
  wall_start_ = monotonic_ns();
  last_status_ = wall_start_;
  if (config_.clock == ClockMode::RealTime) {
    run_realtime(stop, controls);
  } else {
    run_lockstep(stop, controls);
  }
  stats_.wall_seconds = to_seconds(monotonic_ns() - wall_start_);
  if (log_) log_->flush();
  spdlog::info("{}", summary());
  return 0;
}

bool SimService::finished() const { return config_.duration > 0.0 && world_.time() >= config_.duration - 1e-12; }

void SimService::run_realtime(const dds::SignalStop& stop, ControlSignals& controls) {
  RealTimePacer pacer(to_nanoseconds(config_.sim.time_step));
  int since_publish = 0;
  publish();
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
    report_status();
  }
}

void SimService::run_lockstep(const dds::SignalStop& stop, ControlSignals& controls) {
  publish();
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
    if (taken == 0 && monotonic_ns() - last_publish_wall_ > to_nanoseconds(config_.lockstep_resend)) resend();
    report_status();
  }
}

void SimService::poll_controls(ControlSignals& controls) {
  for (ControlRequest request = controls.poll(); request != ControlRequest::None; request = controls.poll()) {
    if (request == ControlRequest::Reset) {
      spdlog::info("mato-sim: reset to the spawn pose (SIGUSR1)");
      reset();
    } else {
      paused_ = !paused_;
      spdlog::info("mato-sim: {} at t = {:.3f} s (SIGUSR2)", paused_ ? "paused" : "resumed", world_.time());
    }
  }
  if (estop_.poll()) {
    gate_.set_estop(estop_.engaged());
    if (estop_.engaged()) {
      spdlog::warn("mato-sim: e-stop engaged ({}): drives damping", estop_.describe());
    } else {
      spdlog::info("mato-sim: e-stop released: drives follow commands again");
    }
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
    if (std::optional<std::string> error = gate_.offer(joint_command_of(dds::from_msg(msg)), world_.time()))
      reject("JointCommand." + *error);
  } catch (const std::exception& e) {  // never let a sample take the simulator down
    reject(e.what());
  }
}

void SimService::reject(const std::string& reason) {
  ++rejects_since_log_;
  const Nanoseconds now = monotonic_ns();
  if (now - last_reject_log_ < kSecond) return;  // at most one line a second
  spdlog::warn("mato-sim: rejected {} command(s) in the last second, the last valid command holds; latest: {} "
               "({} rejected in total)",
               rejects_since_log_, reason, gate_.rejected());
  rejects_since_log_ = 0;
  last_reject_log_ = now;
}

void SimService::physics_step() {
  const sim::MotorMode mode = gate_.update(world_.time());
  if (mode != world_.motor_mode()) {
    spdlog::warn("mato-sim: drives {} at t = {:.3f} s{}", sim::to_string(mode), world_.time(),
                 mode == sim::MotorMode::Damping ? (gate_.estopped() ? " (e-stop)" : " (command timeout)") : "");
  }
  world_.set_motor_mode(mode);
  world_.set_command(gate_.command());
  world_.step();
  ++stats_.steps;
  stats_.sim_seconds += config_.sim.time_step;
  if (log_) log_->write(world_.state(), gate_.command());
}

void SimService::publish() {
  last_state_ = dds::to_msg(robot_state_of(world_.state()));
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

void SimService::reset() {
  world_.set_state(spawn_.q, spawn_.v);
  world_.reset_clock();
  gate_.reset(initial_command());
  world_.set_motor_mode(gate_.update(0.0));
  publish();
}

void SimService::report_status() {
  const Nanoseconds now = monotonic_ns();
  const double wall = to_seconds(now - last_status_);
  if (wall < config_.status_period) return;
  const double rtf = wall > 0.0 ? (stats_.sim_seconds - status_sim_time_) / wall : 0.0;
  spdlog::info("mato-sim: t = {:.3f} s, real-time factor {:.3f}, overruns {}, commands {} accepted / {} rejected, "
               "timeouts {}, drives {}{}{}",
               world_.time(), rtf, overruns_, gate_.accepted(), gate_.rejected(), gate_.timeouts(),
               sim::to_string(world_.motor_mode()), gate_.estopped() ? ", e-stop" : "", paused_ ? ", paused" : "");
  last_status_ = now;
  status_sim_time_ = stats_.sim_seconds;
}

std::string SimService::summary() const {
  const double rtf = stats_.wall_seconds > 0.0 ? stats_.sim_seconds / stats_.wall_seconds : 0.0;
  return fmt::format("mato-sim: steps={} sim_time={:.6f} wall={:.3f} rtf={:.3f} overruns={} published={} resent={} "
                     "received={} accepted={} rejected={} timeouts={}",
                     stats_.steps, stats_.sim_seconds, stats_.wall_seconds, rtf, overruns_, stats_.published,
                     stats_.resent, stats_.commands_received, gate_.accepted(), gate_.rejected(), gate_.timeouts());
}

}  // namespace mato::sim_service
