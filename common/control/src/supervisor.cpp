#include "mato/control/supervisor.hpp"

#include <algorithm>
#include <cmath>

#include "mato/control/orientation.hpp"
#include "mato/core/error.hpp"
#include "mato/model/center_of_mass.hpp"

namespace mato::control {

const char* to_string(Mode mode) {
  switch (mode) {
    case Mode::Idle: return "idle";
    case Mode::Standing: return "standing";
    case Mode::Tracking: return "tracking";
    case Mode::Fault: return "fault";
    case Mode::Damping: return "damping";
  }
  return "unknown";
}

std::string_view SupervisorStatus::message() const { return std::string_view(text.data()); }

Supervisor::Supervisor(const model::Robot& robot, std::unique_ptr<Controller> controller,
                       SupervisorSettings settings)
    : robot_(robot), controller_(std::move(controller)), settings_(settings), data_(robot.model) {
  ensure(controller_ != nullptr, "supervisor: no controller");
  ensure(settings_.state_timeout > 0 && settings_.hold_time >= 0 && settings_.ramp_time > 0 &&
             settings_.settle_time >= 0 && settings_.hold_after_end >= 0 &&
             settings_.damping_kd >= 0,
         "supervisor: timeouts must be > 0 (hold, settle, hold_after_end and damping >= 0)");
  for (int j = 0; j < kNumJoints; ++j)
    ramp_to_[j] = robot.config.standing_joints[static_cast<std::size_t>(j)];
  damping_command();
  say("idle: waiting for the first robot state");
}

template <typename... Args>
void Supervisor::say(fmt::format_string<Args...> format, Args&&... args) {
  const auto result = fmt::format_to_n(status_.text.data(), status_.text.size() - 1, format,
                                       std::forward<Args>(args)...);
  *result.out = '\0';
}

JointVector Supervisor::standing_joints() const {
  return Eigen::Map<const JointVector>(robot_.config.standing_joints.data());
}

JointVector Supervisor::first_joints(const Plan& plan) {
  return plan.trajectory().knots.front().q.tail<kNumJoints>();
}

void Supervisor::set_plan(const Plan* plan) {
  pending_ = plan;
  start_requested_ = false;
}

void Supervisor::abort_plan() {
  pending_ = nullptr;
  controller_stand_ = false;  // an abort while standing: the joint PD stand where the joints are
  if (mode_ == Mode::Tracking) {
    active_ = nullptr;
    mode_ = Mode::Standing;
    enter_standing(-1.0, last_good_joints_, ramp_to_);
  }
}

void Supervisor::set_estop(bool engaged) { estop_ = engaged; }

const char* Supervisor::check_state(const RobotState& state, double state_age) const {
  if (!state.q.allFinite() || !state.v.allFinite()) return "robot state holds NaN or Inf";
  if (std::abs(state.q.segment<4>(3).norm() - 1.0) > settings_.quaternion_tolerance)
    return "robot state quaternion is not normalised";
  if (!(state_age <= settings_.state_timeout)) return "robot state stream is stale";
  return nullptr;
}

void Supervisor::enter_standing(double now, const JointVector& from, const JointVector& to) {
  // now < 0: restart the ramp at the next stand_command (the caller has no clock).
  ramp_from_ = from;
  ramp_to_ = to;
  ramp_start_ = now;
  settled_since_ = -1.0;
}

double Supervisor::ramp_progress(double now) const {
  return ramp_start_ < 0 ? 0.0 : std::clamp((now - ramp_start_) / settings_.ramp_time, 0.0, 1.0);
}

JointVector Supervisor::stand_target(double now) const {
  // Smooth start and stop (cubic), so the targets never jump in velocity.
  const double s = ramp_progress(now);
  return ramp_from_ + (s * s * (3.0 - 2.0 * s)) * (ramp_to_ - ramp_from_);
}

void Supervisor::stand_command(double now) {
  if (ramp_start_ < 0) ramp_start_ = now;
  const double s = ramp_progress(now);
  const double rate = 6.0 * s * (1.0 - s) / settings_.ramp_time;
  command_.q_des = stand_target(now);
  command_.qd_des = rate * (ramp_to_ - ramp_from_);
  for (int j = 0; j < kNumJoints; ++j) {
    command_.kp[j] = settings_.stand_gains.kp_of(j);
    command_.kd[j] = settings_.stand_gains.kd_of(j);
  }
  command_.tau_ff.setZero();
  if (s >= 1.0 && settled_since_ < 0) settled_since_ = now;
}

void Supervisor::damping_command() {
  command_.q_des = last_good_joints_;
  command_.qd_des.setZero();
  command_.kp.setZero();
  command_.kd.setConstant(settings_.damping_kd);
  command_.tau_ff.setZero();
}

void Supervisor::fault(double now, const char* why, bool from_controller) {
  if (!in_fault_) {
    in_fault_ = true;
    mode_before_fault_ = mode_;
    fault_since_ = now;
    ++status_.faults;
  }
  fault_reason_ = why;
  fault_from_controller_ = from_controller;
  faulted_this_tick_ = true;
  if (have_safe_ && now - fault_since_ <= settings_.hold_time) {
    mode_ = Mode::Fault;
    command_ = last_safe_;
    say("fault: {}; repeating the last safe command ({:.0f} ms)", why, 1e3 * (now - fault_since_));
  } else {
    mode_ = Mode::Damping;
    damping_command();
    say("damping: {} for {:.0f} ms", why, 1e3 * (now - fault_since_));
  }
}

void Supervisor::resume_after_fault(double now, const RobotState& state) {
  const double duration = now - fault_since_;
  if (duration <= settings_.hold_time && mode_ == Mode::Fault) {
    mode_ = mode_before_fault_;  // the controller tries again this tick
    return;
  }
  // Too long: whatever was running is over; stand up from where the joints are.
  aborted_ = active_ != nullptr;
  active_ = nullptr;
  controller_stand_ = false;
  mode_ = Mode::Standing;
  enter_standing(now, state.q.tail<kNumJoints>(),
                 pending_ ? first_joints(*pending_) : standing_joints());
}

void Supervisor::track(double now, const RobotState& state) {
  const double t = active_->start_time() + (now - track_start_);  // plans need not start at 0
  if (t > active_->end_time() + settings_.hold_after_end) {
    const std::uint64_t id = active_->id();
    active_ = nullptr;
    mode_ = Mode::Standing;
    if (pending_ == nullptr && controller_->stand(state)) {
      // No timer: the controller balances the robot until something else is asked of it.
      controller_stand_ = true;
      say("plan {} finished; standing on {}", id, controller_->name());
      stand_on_controller(now, state);
      return;
    }
    enter_standing(now, command_.q_des, pending_ ? first_joints(*pending_) : standing_joints());
    say("plan {} finished; standing", id);
    stand_command(now);
    return;
  }
  controller_tick(now, t, state);
  if (mode_ != Mode::Tracking) return;  // faulted
  status_.plan_time = t;
  active_->sample(output_.clock.base, ref_);
  status_.com_error = (model::center_of_mass(robot_.model, data_, state.q) - ref_.knot.com).norm();
  status_.orientation_error = rotation_angle_between(
      Quat(state.q[6], state.q[3], state.q[4], state.q[5]), ref_.knot.orientation());
}

void Supervisor::stand_on_controller(double now, const RobotState& state) {
  controller_tick(now, plan_start_time_ + (now - track_start_), state);
}

void Supervisor::controller_tick(double now, double t, const RobotState& state) {
  controller_->compute(t, state, output_);
  status_.solved = output_.solved;
  status_.solve_time = output_.solve_time;
  status_.qp_iterations = output_.qp_iterations;
  status_.qp_status = output_.qp_status;
  if (output_.solved) {
    status_.qp_ran = true;
    if (output_.qp_status != qp::Status::Solved) ++status_.qp_failures;
  }
  if (!output_.ok || !output_.command.all_finite()) {
    fault(now, output_.ok ? "the controller's command is not finite" : output_.problem, true);
    return;
  }
  command_ = output_.command;
}

const JointCommand& Supervisor::update(double now, const RobotState* state, double state_age,
                                       std::string_view input_problem) {
  status_.solved = false;
  step(now, state, state_age, input_problem);
  if (mode_ == Mode::Standing || mode_ == Mode::Tracking) {
    last_safe_ = command_;
    have_safe_ = true;
  }
  status_.mode = mode_;
  status_.plan_id = active_ ? active_->id() : (pending_ ? pending_->id() : 0);
  if (mode_ != Mode::Tracking) status_.plan_time = 0.0;
  return command_;
}

void Supervisor::step(double now, const RobotState* state, double state_age,
                      std::string_view input_problem) {
  if (!input_problem.empty() && !estop_) {
    const std::size_t n = std::min(input_problem.size(), input_problem_.size() - 1);
    std::copy_n(input_problem.data(), n, input_problem_.data());
    input_problem_[n] = '\0';
    fault(now, input_problem_.data(), false);
    return;
  }
  if (state == nullptr) {
    mode_ = Mode::Idle;
    damping_command();
    return;
  }
  const char* bad = check_state(*state, state_age);
  if (estop_) {
    if (mode_ != Mode::Damping || fault_reason_ != kEstop) {
      say("damping: e-stop engaged{}", active_ ? ", plan aborted" : "");
    }
    active_ = nullptr;
    controller_stand_ = false;
    mode_ = Mode::Damping;
    in_fault_ = true;
    fault_from_controller_ = false;
    fault_since_ = now - settings_.hold_time - 1.0;  // a release is a fresh stand
    fault_reason_ = kEstop;
    if (!bad) last_good_joints_ = state->q.tail<kNumJoints>();
    damping_command();
    return;
  }
  if (bad) {
    fault(now, bad, false);
    return;
  }
  last_good_joints_ = state->q.tail<kNumJoints>();
  if (!have_state_ || mode_ == Mode::Idle) {
    have_state_ = true;
    mode_ = Mode::Standing;
    enter_standing(now, last_good_joints_, ramp_to_);
    say("standing up");
  }
  faulted_this_tick_ = false;
  aborted_ = false;
  if (in_fault_) resume_after_fault(now, *state);

  if (mode_ == Mode::Standing && controller_stand_ && pending_ == nullptr) {
    stand_on_controller(now, *state);
  } else if (mode_ == Mode::Standing) {
    if (controller_stand_) {
      // A new plan: from the controller's stand to the joint PD ramp, from where the joints are.
      controller_stand_ = false;
      enter_standing(now, last_good_joints_, last_good_joints_);
    }
    if (pending_ != nullptr && moving_start(now, *state)) {
      // Tracking from this tick (a flying start).
    } else {
      if (pending_ != nullptr) {
        const JointVector start = first_joints(*pending_);
        if (ramp_to_ != start) {
          // From where the stand's targets are now (not the last command: on the first state
          // that is still the idle damping command).
          enter_standing(now, stand_target(now), start);
          say("plan {} waiting: moving to its first pose", pending_->id());
        }
      }
      stand_command(now);
      const bool settled = settled_since_ >= 0 && now - settled_since_ >= settings_.settle_time;
      if (pending_ != nullptr && settled && (settings_.auto_start || start_requested_) &&
          may_start(*state)) {
        start_tracking(now, *state);
      }
    }
  } else if (mode_ == Mode::Tracking) {
    track(now, *state);
  }
  if (in_fault_ && !faulted_this_tick_) {
    in_fault_ = false;
    say("recovered after {:.0f} ms ({}){}; {}", 1e3 * (now - fault_since_), fault_reason_,
        aborted_ ? ", plan aborted" : "", to_string(mode_));
  }
}

void Supervisor::start_tracking(double now, const RobotState& state) {
  active_ = pending_;
  pending_ = nullptr;
  start_requested_ = false;
  controller_->start(*active_);
  track_start_ = now;
  plan_start_time_ = active_->start_time();
  mode_ = Mode::Tracking;
  say("tracking plan {} ('{}') with {}", active_->id(), active_->motion(), controller_->name());
  track(now, state);
}

template <typename... Args>
bool Supervisor::refuse_start(fmt::format_string<Args...> format, Args&&... args) {
  std::array<char, 128>& why = status_.start_refusal;
  const auto end =
      fmt::format_to_n(why.data(), why.size() - 1, format, std::forward<Args>(args)...);
  *end.out = '\0';
  if (!refusing_) ++status_.start_refusals;
  refusing_ = true;
  start_requested_ = false;  // a refused request is not kept for later: the operator asks again
  say("plan {} start refused: {}", pending_->id(), why.data());
  return false;
}

bool Supervisor::may_start(const RobotState& state) {
  const Plan& plan = *pending_;
  const Quat orientation(state.q[6], state.q[3], state.q[4], state.q[5]);
  const double up = std::clamp(orientation.normalized().toRotationMatrix()(2, 2), -1.0, 1.0);
  const double tilt = std::acos(up);
  if (tilt > settings_.start_max_tilt)
    return refuse_start("robot not upright (tilt {:.2f} rad > {:.2f})", tilt,
                        settings_.start_max_tilt);
  const double distance = (state.q.head<3>() - plan.trajectory().knots.front().q.head<3>()).norm();
  if (distance > settings_.start_max_distance)
    return refuse_start("robot {:.3f} m from the plan's first pose (> {:.3f})", distance,
                        settings_.start_max_distance);
  if (gate_ != nullptr) {
    std::array<char, 128> reason{};
    if (!gate_->admit(plan, reason.data(), reason.size())) return refuse_start("{}", reason.data());
  }
  refusing_ = false;
  status_.start_refusal[0] = '\0';
  return true;
}

bool Supervisor::moving_start(double now, const RobotState& state) {
  const motion::TrajectoryKnot& first = pending_->trajectory().knots.front();
  const double plan_speed = first.v.head<3>().norm();
  if (plan_speed <= settings_.moving_start_speed) return false;
  const double distance = (state.q.head<3>() - first.q.head<3>()).norm();
  const double speed_error = std::abs(state.v.head<3>().norm() - plan_speed);
  if (settings_.flying_start && distance <= settings_.flying_start_distance &&
      speed_error <= settings_.flying_start_speed) {
    if (!may_start(state)) return false;  // refused (said why): keep standing, the plan waits
    say("plan {}: flying start at {:.2f} m/s", pending_->id(), plan_speed);
    start_tracking(now, state);
    return true;
  }
  if (settings_.flying_start) {
    say("plan {} refused: a flying start needs the robot in its first state (base {:.3f} m away, "
        "speed off by {:.2f} m/s)",
        pending_->id(), distance, speed_error);
  } else {
    say("plan {} refused: it starts moving at {:.2f} m/s, which a standing robot cannot follow "
        "(flying_start, in simulation, spawns into it)",
        pending_->id(), plan_speed);
  }
  pending_ = nullptr;
  return false;
}

}  // namespace mato::control
