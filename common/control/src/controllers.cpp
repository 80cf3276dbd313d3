#include "mato/control/controllers.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "mato/core/clock.hpp"
#include "mato/core/error.hpp"
#include "mato/model/rnea.hpp"

namespace mato::control {

void plan_joint_targets(const ReferencePoint& reference, JointCommand& command) {
  command.q_des = reference.knot.q.tail<kNumJoints>();
  command.qd_des = reference.knot.v.tail<kNumJoints>();
}

void clamp_torques(const model::Model& model, JointVector& tau) {
  const auto limit = model.effort_limit.tail<kNumJoints>();
  tau = tau.cwiseMax(-limit).cwiseMin(limit);
}

namespace {

void set_gains(const JointGains& gains, int leg, JointCommand& command) {
  for (int k = 0; k < kJointsPerLeg; ++k) {
    command.kp[joint_index(leg, k)] = gains.kp[static_cast<std::size_t>(k)];
    command.kd[joint_index(leg, k)] = gains.kd[static_cast<std::size_t>(k)];
  }
}

// A tick starts fine, with nothing solved yet.
void begin_tick(ControlOutput& out) {
  out.ok = true;
  out.problem = "";
  out.solved = false;
}

bool due(const MpcSolves& s, double t, double period) {
  return !s.have_solution || t - s.solve_t >= period - 1e-9 || t < s.solve_t;
}

// An MPC's failure texts (ControlOutput::problem is static text).
struct MpcProblems {
  const char* no_solution;  // the re-solve failed
  const char* not_solved;   // no good solution yet
};

// The re-solve both MPC controllers share: when forced or due, runs solve() (the QP's status),
// times it and, if it solved, asks keep() to take the solution (false: not finite, dropped).
// Reports the last solve in out; false while there is no good solution to act on.
template <typename Mpc, typename Solve, typename Keep>
bool resolve(MpcSolves& s, const Mpc& mpc, double t, double period, bool force,
             const MpcProblems& problems, ControlOutput& out, Solve&& solve, Keep&& keep) {
  if (force || due(s, t, period)) {
    const Nanoseconds start = monotonic_ns();
    s.last_status = solve();
    s.last_solve_time = to_seconds(monotonic_ns() - start);
    s.last_iterations = mpc.result().iterations;
    out.solved = true;
    if (s.last_status == qp::Status::Solved && keep()) {
      s.have_solution = true;
      s.solve_t = t;
    } else {
      out.ok = false;
      out.problem = problems.no_solution;
    }
  }
  out.qp_status = s.last_status;
  out.qp_iterations = s.last_iterations;
  out.solve_time = s.last_solve_time;
  if (!s.have_solution) {
    out.ok = false;
    out.problem = problems.not_solved;
    return false;
  }
  return true;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

CentroidalMpcController::CentroidalMpcController(const model::Robot& robot,
                                                 CentroidalMpcControllerSettings settings,
                                                 TouchdownSettings touchdown)
    : robot_(robot), settings_(std::move(settings)),
      mpc_(robot.model, robot.foot_frames, settings_.mpc), id_(robot.model, robot.foot_frames),
      touchdown_(touchdown), stand_maker_(robot.model, robot.foot_frames),
      inputs_(VecX::Zero(mpc_.num_variables())),
      predicted_(static_cast<std::size_t>(mpc_.horizon()), CentroidalState::Zero()) {
  ensure(settings_.solve_period > 0, "centroidal MPC: solve_period must be > 0");
}

void CentroidalMpcController::start(const Plan& plan) {
  plan_ = &plan;
  touchdown_.reset();
  solves_.have_solution = false;
  standing_ = false;
}

bool CentroidalMpcController::stand(const RobotState& state) {
  ensure(plan_ != nullptr, "centroidal MPC: stand() before start()");
  stand_maker_.make(*plan_, state.q, stand_);
  standing_ = true;
  resolve_now_ = true;
  return true;
}

void CentroidalMpcController::compute(double t, const RobotState& state, ControlOutput& out) {
  ensure(plan_ != nullptr, "centroidal MPC: compute() before start()");
  begin_tick(out);
  ContactSet stance{};
  if (standing_) {
    out.clock = ReferenceClock::uniform(t);
    stance = stand_.knot.contacts;
  } else {
    out.clock = touchdown_.update(*plan_, t, state.v.tail<kNumJoints>(), state.foot_contact,
                                  state.contact_sensing);
    for (int leg = 0; leg < kNumLegs; ++leg) {
      stance[static_cast<std::size_t>(leg)] =
          plan_->in_stance(leg, out.clock.legs[static_cast<std::size_t>(leg)]);
    }
  }
  const ReferenceClock& clock = out.clock;

  const bool force = std::exchange(resolve_now_, false);
  const bool solved = resolve(
      solves_, mpc_, t, settings_.solve_period, force,
      {"the MPC's QP has no solution", "the MPC has not solved yet"}, out,
      [&] {
        return standing_ ? mpc_.solve(stand_, state.q, state.v)
                         : mpc_.solve(*plan_, clock, state.q, state.v);
      },
      [&] {
        if (!mpc_.solution().allFinite()) return false;
        inputs_ = mpc_.solution();
        solved_state_ = mpc_.initial_state();
        mpc_.predict(inputs_, predicted_);
        return true;
      });
  if (!solved) return;
  const double solve_t = solves_.solve_t;

  // The input of the horizon step we are in, held (zero-order) as the model assumes.
  const double dt = settings_.mpc.time_step;
  const int step =
      std::clamp(static_cast<int>(std::floor((t - solve_t) / dt + 1e-9)), 0, mpc_.horizon() - 1);
  const auto u = inputs_.segment<layout::kInputSize>(layout::kInputSize * step);
  LegVectors forces;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    forces.col(leg) = stance[static_cast<std::size_t>(leg)]
                          ? Vec3(u.segment<3>(layout::kForces + 3 * leg))
                          : Vec3::Zero();
  }
  JointCommand& cmd = out.command;
  cmd.tau_ff =
      id_.compute(state.q, state.v, forces, u.segment<kNumJoints>(layout::kJointAcceleration));
  clamp_torques(robot_.model, cmd.tau_ff);
  if (settings_.joint_targets == JointTargets::Plan) {
    if (standing_) {
      plan_joint_targets(stand_, cmd);
    } else {
      sample_reference(*plan_, clock, 0.0, ref_, scratch_);
      plan_joint_targets(ref_, cmd);
    }
  } else {
    // The predicted joints within step `step` (held acceleration: exact under (10)).
    const CentroidalState& x =
        step == 0 ? solved_state_ : predicted_[static_cast<std::size_t>(step - 1)];
    const double tau = std::max(0.0, t - solve_t - step * dt);
    const auto a = u.segment<kNumJoints>(layout::kJointAcceleration);
    cmd.q_des = x.segment<kNumJoints>(layout::kJointPosition) +
                tau * x.segment<kNumJoints>(layout::kJointVelocity) + (0.5 * tau * tau) * a;
    cmd.qd_des = x.segment<kNumJoints>(layout::kJointVelocity) + tau * a;
  }
  for (int leg = 0; leg < kNumLegs; ++leg) {
    set_gains(
        stance[static_cast<std::size_t>(leg)] ? settings_.stance_gains : settings_.swing_gains, leg,
        cmd);
  }
}

// ---------------------------------------------------------------------------------------------

ConvexMpcController::ConvexMpcController(const model::Robot& robot,
                                         ConvexMpcControllerSettings settings,
                                         TouchdownSettings touchdown)
    : robot_(robot), settings_(std::move(settings)),
      mpc_(robot.model, robot.foot_frames, settings_.mpc), kin_(robot.model, robot.foot_frames),
      kin_ref_(robot.model, robot.foot_frames), data_(robot.model), touchdown_(touchdown) {
  ensure(settings_.solve_period > 0, "convex MPC: solve_period must be > 0");
}

void ConvexMpcController::start(const Plan& plan) {
  plan_ = &plan;
  touchdown_.reset();
  solves_.have_solution = false;
}

void ConvexMpcController::compute(double t, const RobotState& state, ControlOutput& out) {
  ensure(plan_ != nullptr, "convex MPC: compute() before start()");
  begin_tick(out);
  const ReferenceClock& clock = touchdown_.update(*plan_, t, state.v.tail<kNumJoints>(),
                                                  state.foot_contact, state.contact_sensing);
  out.clock = clock;
  const bool solved = resolve(
      solves_, mpc_, t, settings_.solve_period, false,
      {"the convex MPC's QP has no solution", "the convex MPC has not solved yet"}, out,
      [&] { return mpc_.solve(*plan_, clock, state.q, state.v); },
      [&] {
        if (!mpc_.result().x.allFinite()) return false;
        forces_ = mpc_.first_forces();
        return true;
      });
  if (!solved) return;

  sample_reference(*plan_, clock, 0.0, ref_, scratch_);
  kin_.update(state.q);
  kin_ref_.update(ref_.knot.q);
  const JointVector qd = state.v.tail<kNumJoints>();
  const JointVector qd_ref = ref_.knot.v.tail<kNumJoints>();
  const auto gravity = model::gravity_terms(robot_.model, data_, state.q).tail<kNumJoints>();
  JointCommand& cmd = out.command;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const int j = kJointsPerLeg * leg;
    if (plan_->in_stance(leg, clock.legs[static_cast<std::size_t>(leg)])) {
      // The foot pushes with -f so that the ground pushes the robot with f; the leg's own
      // weight is compensated (static inverse dynamics of the leg).
      cmd.tau_ff.segment<kJointsPerLeg>(j) =
          gravity.segment<kJointsPerLeg>(j) - kin_.leg_jacobian(leg).transpose() * forces_.col(leg);
    } else {
      Vec3 p_des, v_des, p, v;
      foot_in_base(kin_ref_, leg, qd_ref, p_des, v_des);
      foot_in_base(kin_, leg, qd, p, v);
      cmd.tau_ff.segment<kJointsPerLeg>(j) =
          swing_torque(kin_, leg, p_des, v_des, p, v, settings_.swing);
    }
    set_gains(settings_.joint_gains, leg, cmd);
  }
  clamp_torques(robot_.model, cmd.tau_ff);
  plan_joint_targets(ref_, cmd);
}

// ---------------------------------------------------------------------------------------------

JointPdController::JointPdController(const model::Robot& robot, JointPdSettings settings,
                                     TouchdownSettings touchdown)
    : robot_(robot), settings_(settings), touchdown_(touchdown) {}

void JointPdController::start(const Plan& plan) {
  plan_ = &plan;
  touchdown_.reset();
}

void JointPdController::compute(double t, const RobotState& state, ControlOutput& out) {
  ensure(plan_ != nullptr, "joint PD: compute() before start()");
  begin_tick(out);
  out.clock = touchdown_.update(*plan_, t, state.v.tail<kNumJoints>(), state.foot_contact,
                                state.contact_sensing);
  sample_reference(*plan_, out.clock, 0.0, ref_, scratch_);
  JointCommand& cmd = out.command;
  plan_joint_targets(ref_, cmd);
  for (int leg = 0; leg < kNumLegs; ++leg) set_gains(settings_.gains, leg, cmd);
  if (settings_.feedforward) {
    cmd.tau_ff = ref_.knot.tau;
    clamp_torques(robot_.model, cmd.tau_ff);
  } else {
    cmd.tau_ff.setZero();
  }
}

}  // namespace mato::control
