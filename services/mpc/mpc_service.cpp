#include "mpc_service.hpp"

#include <cmath>

#include <spdlog/spdlog.h>

#include "mato/control/orientation.hpp"
#include "mato/model/urdf_loader.hpp"
#include "state_directory.hpp"
#include "watched_writers.hpp"

namespace mato::mpc_service {

namespace {

model::Robot load(const ServiceConfig& config) {
  model::Robot robot = model::load_robot(config.robot_yaml);
  if (config.gravity) robot.model.gravity = *config.gravity;
  return robot;
}

mato_msg_ControllerMode to_msg_mode(control::Mode mode) {
  switch (mode) {
    case control::Mode::Idle: return mato_msg_CONTROLLER_IDLE;
    case control::Mode::Standing: return mato_msg_CONTROLLER_STANDING;
    case control::Mode::Tracking: return mato_msg_CONTROLLER_TRACKING;
    case control::Mode::Damping: return mato_msg_CONTROLLER_DAMPING;
    case control::Mode::Fault: return mato_msg_CONTROLLER_FAULT;
  }
  return mato_msg_CONTROLLER_FAULT;
}

mato_msg_QpStatus to_msg_qp_status(qp::Status status, bool ran) {
  if (!ran) return mato_msg_QP_NOT_RUN;
  switch (status) {
    case qp::Status::Solved: return mato_msg_QP_SOLVED;
    case qp::Status::PrimalInfeasible: return mato_msg_QP_PRIMAL_INFEASIBLE;
    case qp::Status::DualInfeasible: return mato_msg_QP_DUAL_INFEASIBLE;
    case qp::Status::IterationLimit: return mato_msg_QP_ITERATION_LIMIT;
    case qp::Status::InvalidInput: return mato_msg_QP_INVALID_INPUT;
  }
  return mato_msg_QP_INVALID_INPUT;
}

dds::QosProfile state_profile(const ServiceConfig& config) {
  // Lock-step: every state must be answered exactly once, so it is read reliably (mato-sim
  // writes it reliably then; a best-effort reader would still match but could lose one).
  // Real time: a history of more than one sample, so that a bad sample from one writer never
  // displaces a good one from another before the DDS thread takes both (each is checked after
  // the take; the newest good one is what the loop gets).
  return config.clock == LoopClock::Lockstep ? dds::profiles::command
                                             : dds::topics::robot_state.qos.with_history_depth(16);
}

std::string executed_plans_path(const ServiceConfig& config) {
  return config.executed_plans_file.empty()
             ? (service::state_directory() / "mato-mpc.executed").string()
             : config.executed_plans_file;
}

constexpr Nanoseconds kNoteLifetime = 5'000'000'000;
constexpr Nanoseconds kLockstepPoll = 50'000'000;  // lock-step: wake this often without states

}  // namespace

MpcService::MpcService(const ServiceConfig& config, dds::Participant& participant)
    : config_(config), robot_(load(config)), participant_(participant),
      state_reader_(participant, dds::topics::robot_state, state_profile(config)),
      trajectory_reader_(participant, dds::topics::trajectory),
      estop_reader_(participant, dds::topics::estop),
      execution_reader_(participant, dds::topics::execution_request),
      gateway_status_reader_(participant, dds::topics::gateway_status),
      sim_status_reader_(participant, dds::topics::sim_status),
      command_writer_(participant, dds::topics::joint_command),
      status_writer_(participant, dds::topics::controller_status),
      intruders_(participant, watched_writers(config)),
      start_conditions_(config_.health, config_.health_timeout,
                        control::ExecutedPlans(executed_plans_path(config_))),
      supervisor_(robot_, control::make_controller(robot_, config_.control),
                  config_.control.supervisor),
      contact_kinematics_(robot_), contact_estimator_(config_.contact_estimator) {
  supervisor_.set_start_gate(&start_conditions_);
  const control::ExecutedPlans& executed = start_conditions_.executed();
  if (!executed.problem().empty())
    spdlog::error("mato-mpc: the executed-plan record is unreadable, no plan will start: {}",
                  executed.problem());
  spdlog::info(
      "mato-mpc: plans start {} with {} health; {} executed plan id(s) in {}",
      config_.control.supervisor.auto_start ? "once settled (auto_start)" : "only on request",
      to_string(config_.health), executed.size(), executed.path().string());
  if (config_.estimate_base) {
    estimation::EstimatorConfig estimator = config_.estimator;
    estimator.gravity = robot_.model.gravity;
    base_estimator_.emplace(robot_, estimator);
    spdlog::info(
        "mato-mpc: base state from the state estimator (IMU + leg odometry), not RobotState's base");
  }
  spdlog::info(
      "mato-mpc: robot '{}', controller {}, control at {} Hz ({} clock), gravity ({}, {}, {})",
      robot_.config.robot, control::to_string(config_.control.kind), config_.rate_hz,
      config_.clock == LoopClock::Lockstep ? "lock-step" : "real-time", robot_.model.gravity.x(),
      robot_.model.gravity.y(), robot_.model.gravity.z());
  if (config_.control.kind == control::ControllerKind::CentroidalMpc) {
    const auto& m = config_.control.centroidal_mpc;
    spdlog::info("mato-mpc: full-centroidal MPC, horizon {} x {} s, re-solved every {} s",
                 m.mpc.horizon, m.mpc.time_step, m.solve_period);
  } else if (config_.control.kind == control::ControllerKind::ConvexMpc) {
    const auto& m = config_.control.convex_mpc;
    spdlog::info("mato-mpc: convex MPC, horizon {} x {} s, re-solved every {} s", m.mpc.horizon,
                 m.mpc.time_step, m.solve_period);
  }
  dds_thread_ = std::thread([this] { dds_thread_main(); });
}

MpcService::~MpcService() {
  running_ = false;
  if (dds_thread_.joinable()) dds_thread_.join();
}

void MpcService::note(std::string text) {
  spdlog::warn("mato-mpc: {}", text);
  std::lock_guard lock(note_mutex_);
  note_ = std::move(text);
  note_time_ = monotonic_ns();
}

// ---------------------------------------------------------------------------------------------
// DDS thread

void MpcService::dds_thread_main() {
  dds::WaitSet waitset(participant_);
  waitset.on_data(state_reader_, [this] { take_states(); });
  waitset.on_data(trajectory_reader_, [this] { take_trajectories(); });
  waitset.on_data(estop_reader_, [this] { take_estops(); });
  waitset.on_data(execution_reader_, [this] { take_execution_requests(); });
  waitset.on_data(gateway_status_reader_, [this] { take_health(); });
  waitset.on_data(sim_status_reader_, [this] { take_health(); });
  const Nanoseconds status_period = to_nanoseconds(1.0 / config_.status_rate_hz);
  Nanoseconds next_status = monotonic_ns();
  while (running_) {
    try {
      waitset.dispatch(std::min<Nanoseconds>(status_period, 50'000'000));
      const Nanoseconds now = monotonic_ns();
      if (now >= next_status) {
        publish_status();
        plans_.collect();
        next_status = now + status_period;
      }
    } catch (const std::exception& e) {  // a bad sample or a DDS hiccup never ends the service
      spdlog::error("mato-mpc: DDS thread: {}", e.what());
    }
  }
}

void MpcService::take_states() {
  for (auto& r : state_reader_.take(16)) {
    const mato_msg_RobotState& msg = r.data.get();
    // mato-sim re-sends an unanswered lock-step state with the same seq (a new simulator
    // starts again from 1, which is not the same seq and is taken).
    if (config_.clock == LoopClock::Lockstep && msg.header.seq == last_state_seq_) continue;
    last_state_seq_ = msg.header.seq;
    if (std::optional<std::string> problem = dds::validate(msg)) {
      reject_state(*problem, msg.header.seq);
      continue;
    }
    const dds::RobotStateData data = dds::from_msg(msg);
    if (data.base_source == dds::BaseSource::Unknown) {
      reject_state("RobotState.base_source is BASE_UNKNOWN: the controller needs the base state",
                   msg.header.seq);
      continue;
    }
    control::RobotState state;
    state.q = data.q;
    state.v = data.v;
    if (std::optional<std::string> problem =
            control::check_state_bounds(state, robot_.config, config_.state_bounds)) {
      reject_state(*problem, msg.header.seq);
      continue;
    }
    if (base_estimator_) estimate_base(data, state);
    switch (config_.contact_source) {
      case ContactSource::None: state.contact_sensing = false; break;
      case ContactSource::GroundTruth:
        state.foot_contact = data.foot_contact;
        state.contact_sensing = true;
        break;
      case ContactSource::Estimated: {
        // From the measured joint torques, not the simulator's flags.
        contact_kinematics_.update(data.q.tail<kNumJoints>());
        const Quat orientation(data.q[6], data.q[3], data.q[4], data.q[5]);
        contact_estimator_.update(contact_kinematics_, orientation.normalized().toRotationMatrix(),
                                  data.tau);
        for (int leg = 0; leg < kNumLegs; ++leg)
          state.foot_contact[static_cast<std::size_t>(leg)] = contact_estimator_.contact(leg);
        state.contact_sensing = true;
        break;
      }
    }
    states_.post(state, msg.header.seq, monotonic_ns());
  }
}

void MpcService::reject_state(const std::string& problem, std::uint64_t seq) {
  states_.post_rejected(problem, seq);
  const std::uint64_t total = ++states_rejected_;
  {
    std::lock_guard lock(rejection_mutex_);
    last_rejection_ = problem;
  }
  // One line naming the field for the first rejection, then at most one a second with the count.
  const Nanoseconds now = monotonic_ns();
  ++rejections_since_log_;
  if (total > 1 && now - last_rejection_log_ < 1'000'000'000) return;
  spdlog::warn(
      "mato-mpc: RobotState seq {} rejected, never given to the controller: {} ({} rejected in the last "
      "second, {} in total; the last valid state stays in force until the state timeout)",
      seq, problem, rejections_since_log_, total);
  rejections_since_log_ = 0;
  last_rejection_log_ = now;
}

void MpcService::estimate_base(const dds::RobotStateData& data, control::RobotState& state) {
  // dt from the simulator's clock when it has one (lock-step), else one control period; a
  // clock that goes back (a sim reset) starts the estimator again.
  const Nanoseconds now = data.sim_time;
  if (last_state_time_ >= 0 && now < last_state_time_) base_estimator_->reset();
  const double dt = last_state_time_ >= 0 && now > last_state_time_
                        ? 1e-9 * static_cast<double>(now - last_state_time_)
                        : 1.0 / config_.rate_hz;
  last_state_time_ = now;
  estimation::ImuReading imu;
  imu.orientation = data.imu.orientation;
  imu.angular_velocity = data.imu.angular_velocity;
  imu.linear_acceleration = data.imu.linear_acceleration;
  const estimation::JointVector q = data.q.tail<kNumJoints>();
  const estimation::JointVector qd = data.v.tail<kNumJoints>();
  const estimation::JointVector tau = data.tau;
  const estimation::BaseEstimate& e = base_estimator_->update(q, qd, tau, imu, dt);
  state.q.head<3>() = e.position;
  state.q.segment<4>(3) = e.orientation.coeffs();  // x y z w
  state.v.head<3>() = e.linear_velocity;
  state.v.segment<3>(3) = e.angular_velocity;
}

void MpcService::take_execution_requests() {
  for (auto& r : execution_reader_.take(8)) {
    if (!r.meta.instance_alive) continue;
    const mato_msg_ExecutionRequest& msg = r.data.get();
    if (std::optional<std::string> problem = dds::validate(msg)) {
      note(fmt::format("ignored execution request: {}", *problem));
      continue;
    }
    const dds::ExecutionRequestData request = dds::from_msg(msg);
    spdlog::info("mato-mpc: {} of plan {} requested by '{}'", dds::to_string(request.command),
                 request.plan_id == 0 ? std::string("(any)") : std::to_string(request.plan_id),
                 request.source);
    ExecutionOrder order;
    order.kind = request.command == dds::ExecutionCommand::Start ? ExecutionOrder::Kind::Start
                                                                 : ExecutionOrder::Kind::Abort;
    order.plan_id = request.plan_id;
    execution_.post(order);
  }
}

void MpcService::take_health() {
  for (auto& r : gateway_status_reader_.take_valid(8)) start_conditions_.on_status(r.data.get());
  for (auto& r : sim_status_reader_.take_valid(8)) start_conditions_.on_status(r.data.get());
}

void MpcService::take_trajectories() {
  for (auto& r : trajectory_reader_.take(4)) {
    if (!r.meta.instance_alive) continue;
    const std::uint64_t id = r.data->plan_id;
    try {
      const std::vector<std::string> names = dds::joint_names_of(r.data.get());
      auto plan = std::make_unique<control::Plan>(dds::from_msg(r.data.get()), robot_.config, names,
                                                  id, config_.state_bounds);
      spdlog::info("mato-mpc: plan {} ('{}', {} knots, {:.2f} s) accepted", id, plan->motion(),
                   plan->trajectory().size(), plan->duration());
      plans_.add(std::move(plan));
    } catch (const std::exception& e) {
      note(fmt::format("rejected plan {}: {}", id, e.what()));
    }
  }
}

void MpcService::take_estops() {
  for (auto& r : estop_reader_.take(16)) {
    const std::string source(dds::text_of(r.data->source));
    estop_sources_[source] = r.meta.instance_alive && r.data->engaged;
  }
  bool engaged = false;
  for (const auto& [source, on] : estop_sources_) engaged = engaged || on;
  if (engaged != estop_.load())
    spdlog::warn("mato-mpc: e-stop {}", engaged ? "engaged" : "released");
  estop_ = engaged;
  start_conditions_.set_estop(engaged);
}

void MpcService::publish_status() {
  StatusSnapshot s;
  {
    std::lock_guard lock(status_mutex_);
    s = snapshot_;
  }
  dds::Sample<mato_msg_ControllerStatus> msg;
  msg->mode = to_msg_mode(s.status.mode);
  msg->plan_id = s.status.plan_id;
  msg->plan_time_ns = to_nanoseconds(s.status.plan_time);
  msg->com_error = s.status.com_error;
  msg->orientation_error = s.status.orientation_error;
  msg->qp_solve_time_s = s.status.solve_time;
  msg->qp_iterations = static_cast<std::uint32_t>(std::max(0, s.status.qp_iterations));
  // A joint-PD controller never runs a QP; the MPCs report their last solve.
  msg->qp_status = to_msg_qp_status(s.status.qp_status, s.status.qp_ran);
  msg->qp_failures = s.status.qp_failures;
  msg->overruns = s.loop.overruns;
  dds::assign(msg->start_refusal, std::string(s.status.start_refusal.data()),
              "ControllerStatus.start_refusal");
  msg->start_refusals = s.status.start_refusals;
  msg->states_rejected = states_rejected_.load();
  {
    std::lock_guard lock(rejection_mutex_);
    std::string rejection = last_rejection_;
    if (rejection.size() >= sizeof(msg->state_rejection))
      rejection.resize(sizeof(msg->state_rejection) - 1);
    dds::assign(msg->state_rejection, rejection, "ControllerStatus.state_rejection");
  }
  msg->intruders = intruders_.count();
  if (const std::optional<dds::Intruder> intruder = intruders_.latest()) {
    std::string words = intruder->describe();
    if (words.size() >= sizeof(msg->intruder)) words.resize(sizeof(msg->intruder) - 1);
    dds::assign(msg->intruder, words, "ControllerStatus.intruder");
  }
  std::string text =
      fmt::format("{} [qp {}; loop overruns {}, max work {:.0f} us]", s.status.message(),
                  qp::to_string(s.status.qp_status), s.loop.overruns, 1e-3 * s.loop.max_work);
  {
    std::lock_guard lock(note_mutex_);
    if (!note_.empty() && monotonic_ns() - note_time_ < kNoteLifetime) text = note_ + "; " + text;
  }
  if (msg->intruders > 0) text += fmt::format(" intruders={}", msg->intruders);
  if (text.size() > 255) text.resize(255);
  dds::assign(msg->message, text, "ControllerStatus.message");
  status_writer_.publish(msg);
}

// ---------------------------------------------------------------------------------------------
// Control loop

void MpcService::publish_command(const control::JointCommand& command, control::Mode mode,
                                 std::uint64_t plan_id) {
  dds::JointCommandData data;
  data.plan_id = plan_id;
  data.q_des = command.q_des;
  data.qd_des = command.qd_des;
  data.kp = command.kp;
  data.kd = command.kd;
  data.tau_ff = command.tau_ff;
  data.leg_mode.fill(mode == control::Mode::Idle ? LegMode::Disabled : LegMode::Enabled);
  mato_msg_JointCommand msg = dds::to_msg(data);
  command_writer_.publish(msg);
}

void MpcService::apply(const ExecutionOrder& order) {
  switch (order.kind) {
    case ExecutionOrder::Kind::Start: {
      const control::Plan* pending = supervisor_.pending();
      if (pending != nullptr && (order.plan_id == 0 || order.plan_id == pending->id()))
        supervisor_.request_start();
      break;
    }
    case ExecutionOrder::Kind::Abort: {
      const control::Plan* plan =
          supervisor_.active() ? supervisor_.active() : supervisor_.pending();
      if (plan != nullptr && (order.plan_id == 0 || order.plan_id == plan->id()))
        supervisor_.abort_plan();
      break;
    }
    case ExecutionOrder::Kind::None: break;
  }
}

void MpcService::tick(double now, const StateSample& sample, bool have_state, double state_age,
                      OperatorSignals& operators) {
  if (const control::Plan* plan = plans_.take_new()) supervisor_.set_plan(plan);
  switch (operators.poll()) {
    case OperatorRequest::Start: apply({ExecutionOrder::Kind::Start, 0}); break;
    case OperatorRequest::Abort: apply({ExecutionOrder::Kind::Abort, 0}); break;
    case OperatorRequest::None: break;
  }
  apply(execution_.try_take());
  supervisor_.set_estop(estop_.load());
  // Rejected samples never reach the controller: it runs on the last good state, whose age keeps
  // growing (lock-step: a control period per rejected tick), until the supervisor's state
  // timeout; past it, or with no good state at all yet, the newest rejection is the fault, naming
  // the field.
  const bool usable = have_state && sample.good > 0;
  const bool stream_bad =
      !sample.valid && (!usable || state_age > config_.control.supervisor.state_timeout);
  const control::JointCommand& command =
      supervisor_.update(now, usable ? &sample.state : nullptr, state_age,
                         stream_bad ? sample.problem_text() : std::string_view());
  const control::SupervisorStatus& status = supervisor_.status();
  // JointCommand.plan_id is the plan being tracked (idl/mato/msg/robot.idl), not one waiting.
  publish_command(command, status.mode, supervisor_.active() ? supervisor_.active()->id() : 0);
  plans_.set_in_use(supervisor_.active(), supervisor_.pending());
  systemd_.watchdog();
}

int MpcService::run(const dds::SignalStop& stop, OperatorSignals& operators) {
  const RealtimeSetup setup = enter_realtime(config_.realtime);
  (void)setup;  // enter_realtime logged what was granted and what was refused
  const Nanoseconds period = to_nanoseconds(1.0 / config_.rate_hz);
  PeriodicLoop loop(period);
  StateSample sample;
  bool have_state = false;
  LoopStats lockstep_stats;  // lock-step: ticks only (no deadlines)
  const auto snapshot = [&](const LoopStats& stats) {
    std::unique_lock lock(status_mutex_, std::try_to_lock);
    if (lock.owns_lock()) {
      snapshot_.status = supervisor_.status();
      snapshot_.loop = stats;
    }
  };
  systemd_.ready(config_.clock == LoopClock::Lockstep ? "controlling (lock-step)" : "controlling");
  if (config_.clock == LoopClock::Realtime) {
    while (!stop.requested()) {
      loop.wait_next();
      const Nanoseconds now = monotonic_ns();
      if (states_.try_read(sample)) have_state = sample.count > 0;
      const double age = have_state ? to_seconds(now - sample.arrival) : 0.0;
      tick(to_seconds(now), sample, have_state, age, operators);
      snapshot(loop.total_stats());
    }
  } else {
    // One tick per state; the controller's clock is the tick count, so that a run is the same
    // however fast the machine is. The state is as fresh as it can be (age 0).
    std::uint64_t ticks = 0;
    while (!stop.requested()) {
      if (!states_.wait_newer(sample, kLockstepPoll)) {
        systemd_.watchdog();
        continue;
      }
      have_state = true;
      const double age = static_cast<double>(sample.rejected_in_a_row) * to_seconds(period);
      tick(static_cast<double>(ticks) * to_seconds(period), sample, have_state, age, operators);
      ++ticks;
      lockstep_stats.cycles = ticks;
      snapshot(lockstep_stats);
    }
  }
  systemd_.stopping();
  // Leave the robot damped, not holding the last command.
  control::JointCommand damping;
  damping.kd.setConstant(config_.control.supervisor.damping_kd);
  if (have_state) damping.q_des = sample.state.q.tail<kNumJoints>();
  publish_command(damping, control::Mode::Damping, 0);
  const LoopStats& total =
      config_.clock == LoopClock::Realtime ? loop.total_stats() : lockstep_stats;
  spdlog::info(
      "mato-mpc: stopped after {} cycles, {} overruns, max work {:.0f} us, max latency {:.0f} us",
      total.cycles, total.overruns, 1e-3 * static_cast<double>(total.max_work),
      1e-3 * static_cast<double>(total.max_latency));
  return 0;
}

}  // namespace mato::mpc_service
