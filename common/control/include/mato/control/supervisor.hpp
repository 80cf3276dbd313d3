#pragma once
// The safety layer around a Controller, and the one object a control loop calls each tick.
//
// Modes (the ControllerMode of idl/mato/msg/status.idl):
//   Idle      no state yet: limp legs with joint damping
//   Standing  before a plan, or with a plan waiting: joint PD on a pose, reached by a ramp
//             from wherever the joints are (the robot's standing pose, or the first pose of a
//             plan waiting to start). A plan that starts moving is refused here, or with
//             flying_start taken at once from a robot already in its first state. After a plan: the
//             controller's own stand (Controller::stand: the MPC balancing the robot on its
//             footholds), for as long as no new plan arrives; controllers without one get the joint
//             PD stand instead
//   Tracking  the controller follows the plan; hold_after_end past its end (default 0: at
//             once) the plan is over and the robot stands
//   Fault     bad input: the last safe command is repeated for at most hold_time
//   Damping   a fault outlasted hold_time, or the e-stop is engaged: joint damping only
// Bad input is a state with NaN/Inf or an unnormalised quaternion, a state older than
// state_timeout, or a controller that cannot command (QP failed, non-finite output). The
// command is always finite. When good input returns: within hold_time, the previous mode
// resumes; later, an interrupted plan is aborted and the robot ramps to its stand.
// update() never allocates; status().message says what happened, in one line.
#include <array>
#include <cstdint>
#include <memory>
#include <string_view>

#include "mato/control/controller.hpp"
#include "mato/control/start_gate.hpp"
#include "mato/model/data.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::control {

enum class Mode { Idle, Standing, Tracking, Fault, Damping };
const char* to_string(Mode mode);

struct SupervisorSettings {
  double state_timeout = 0.02;  // s without a new state before the stream counts as stale
  double hold_time = 0.05;      // s the last safe command may be repeated
  double ramp_time = 1.5;       // s for the joint targets to reach a stand pose
  double settle_time = 0.5;     // s at a plan's first pose before it may start
  bool auto_start = true;       // start a plan once settled; otherwise on request_start()
  // A plan whose first knot moves faster than moving_start_speed (a clip from a running gait,
  // e.g. the canter at 1 m/s) cannot start from a stand. Without flying_start it is refused;
  // with it (simulation only: a spawn in the plan's first state) it starts at once when the
  // robot is within flying_start_distance and flying_start_speed of that state.
  double moving_start_speed = 0.1;  // m/s, base speed
  bool flying_start = false;
  double flying_start_distance = 0.05;  // m, base position
  double flying_start_speed = 0.2;      // m/s, difference of base speeds
  double hold_after_end = 0.0;  // s the plan's last knot is tracked (at rest) before the stand
  // Safe starts: a plan starts only with the robot upright (angle between the base's up axis and
  // the world's at most start_max_tilt) and its base within start_max_distance of the plan's
  // first position, and only when the StartGate (if any) admits it.
  double start_max_tilt = 0.35;      // rad (20 deg)
  double start_max_distance = 0.15;  // m
  JointGains stand_gains{{80.0, 80.0, 80.0}, {2.0, 2.0, 2.0}};
  double damping_kd = 1.0;  // N m s/rad
  double quaternion_tolerance = 1e-3;
};

struct SupervisorStatus {
  Mode mode = Mode::Idle;
  std::uint64_t plan_id = 0;       // plan tracked or waiting, 0 for none
  double plan_time = 0.0;          // s into the plan
  double com_error = 0.0;          // m, |CoM - plan CoM| (base clock)
  double orientation_error = 0.0;  // rad, base vs plan orientation
  double solve_time = 0.0;         // s, last MPC solve
  bool solved = false;             // an MPC was solved in the last update()
  int qp_iterations = 0;
  qp::Status qp_status = qp::Status::Solved;  // of the last MPC solve (meaningful once qp_ran)
  bool qp_ran = false;                        // a controller has solved a QP since start
  std::uint64_t faults = 0;                   // fault episodes since start
  std::uint64_t qp_failures = 0;  // MPC solves (ticks) whose QP did not end Solved, since start
  std::array<char, 256> text{};   // NUL-terminated
  std::string_view message() const;
  std::array<char, 128>
      start_refusal{};               // why the last start was refused (NUL-terminated; "" for none)
  std::uint64_t start_refusals = 0;  // refusal episodes since start
};

class Supervisor {
 public:
  Supervisor(const model::Robot& robot, std::unique_ptr<Controller> controller,
             SupervisorSettings settings);

  // A plan to run next (non-owning: it must stay alive while pending() or active() is it).
  // Replaces a pending plan; while tracking, the new one waits for the current to finish.
  void set_plan(const Plan* plan);
  void request_start() { start_requested_ = true; }
  void abort_plan();
  void set_estop(bool engaged);
  // Asked before every start (non-owning; nullptr: only the supervisor's own checks).
  void set_start_gate(StartGate* gate) { gate_ = gate; }

  // One control tick at monotonic time `now` (s). `state` is the newest state, nullptr before
  // the first; `state_age` is how long ago it arrived (s). `input_problem`, when not empty,
  // says the newest sample was rejected before it became a state (e.g. the DDS validation's
  // message): a fault with that reason (copied).
  const JointCommand& update(double now, const RobotState* state, double state_age,
                             std::string_view input_problem = {});

  const JointCommand& command() const { return command_; }
  const SupervisorStatus& status() const { return status_; }
  const Plan* active() const { return active_; }
  const Plan* pending() const { return pending_; }
  const Controller& controller() const { return *controller_; }

 private:
  void step(double now, const RobotState* state, double state_age, std::string_view input_problem);
  const char* check_state(const RobotState& state, double state_age) const;
  void enter_standing(double now, const JointVector& from, const JointVector& to);
  void stand_command(double now);
  double ramp_progress(double now) const;      // 0..1 along the current stand ramp
  JointVector stand_target(double now) const;  // the stand's joint targets at `now`
  void damping_command();
  void track(double now, const RobotState& state);
  void stand_on_controller(double now, const RobotState& state);
  void start_tracking(double now, const RobotState& state);
  // The safe-start checks for the pending plan; false (and the refusal in the status) if any
  // fails. A requested start that is refused is consumed: the operator asks again.
  bool may_start(const RobotState& state);
  template <typename... Args> bool refuse_start(fmt::format_string<Args...> format, Args&&... args);
  // A pending plan that starts moving: refused (dropped), or started by a flying start. True
  // if it started tracking this tick.
  bool moving_start(double now, const RobotState& state);
  void controller_tick(double now, double t, const RobotState& state);
  void fault(double now, const char* why, bool from_controller);
  void resume_after_fault(double now, const RobotState& state);
  JointVector standing_joints() const;
  static JointVector first_joints(const Plan& plan);
  template <typename... Args> void say(fmt::format_string<Args...> format, Args&&... args);

  const model::Robot& robot_;
  std::unique_ptr<Controller> controller_;
  SupervisorSettings settings_;
  model::Data data_;
  const Plan* active_ = nullptr;
  const Plan* pending_ = nullptr;
  bool start_requested_ = false;
  bool estop_ = false;
  StartGate* gate_ = nullptr;
  bool refusing_ = false;  // the last start attempt was refused (one count per episode)

  Mode mode_ = Mode::Idle;
  Mode mode_before_fault_ = Mode::Idle;
  bool in_fault_ = false;  // a fault episode is open (since fault_since_)
  bool fault_from_controller_ = false;
  bool faulted_this_tick_ = false;
  bool aborted_ = false;  // this tick's recovery aborted a plan
  double fault_since_ = 0.0;
  static constexpr const char* kEstop = "e-stop";
  std::array<char, 160> input_problem_{};  // NUL-terminated copy of update()'s input_problem
  const char* fault_reason_ = "";
  double track_start_ = 0.0;
  double plan_start_time_ = 0.0;   // the active (or last) plan's start_time()
  bool controller_stand_ = false;  // Standing on the controller's own stand (after a plan)

  // Standing: ramp from ramp_from_ to ramp_to_ starting at ramp_start_.
  JointVector ramp_from_ = JointVector::Zero();
  JointVector ramp_to_ = JointVector::Zero();
  double ramp_start_ = 0.0;
  double settled_since_ = -1.0;

  JointVector last_good_joints_ = JointVector::Zero();
  bool have_state_ = false;
  JointCommand command_;
  JointCommand last_safe_;
  bool have_safe_ = false;
  ControlOutput output_;
  ReferencePoint ref_;
  SupervisorStatus status_;
};

}  // namespace mato::control
