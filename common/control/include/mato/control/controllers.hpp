#pragma once
// The three Controller implementations and their settings (controller.hpp).
#include <memory>
#include <vector>

#include "mato/control/centroidal_mpc.hpp"
#include "mato/control/controller.hpp"
#include "mato/control/convex_mpc.hpp"
#include "mato/control/inverse_dynamics.hpp"
#include "mato/control/leg_kinematics.hpp"
#include "mato/control/stand.hpp"
#include "mato/control/touchdown.hpp"
#include "mato/model/urdf_loader.hpp"

namespace mato::control {

// Joint targets of the command: the plan's joint positions and rates at each leg's clock.
void plan_joint_targets(const ReferencePoint& reference, JointCommand& command);
// Clamps each feed-forward torque to the model's effort limit.
void clamp_torques(const model::Model& model, JointVector& tau);

// Where the joint PD of the command points.
//   Plan        the plan's q_j, qd_j (at each leg's clock)
//   Prediction  the MPC's own predicted q_j, qd_j at this instant (its last solution rolled out
//               through (10) from the state it was solved at): the PD then stabilizes the joint
//               motion the MPC chose instead of pulling it back to the plan
enum class JointTargets { Plan, Prediction };

// What both MPC controllers keep of their re-solves: when the last good solution was made,
// and the figures of the last solve, which every ControlOutput reports.
struct MpcSolves {
  bool have_solution = false;
  double solve_t = 0.0;  // plan time of the last good solution
  qp::Status last_status = qp::Status::Solved;
  int last_iterations = 0;
  double last_solve_time = 0.0;
};

struct CentroidalMpcControllerSettings {
  CentroidalMpcSettings mpc;
  double solve_period = 0.01;                       // s between re-solves (the paper: 100 Hz)
  JointTargets joint_targets = JointTargets::Plan;  // the paper's Fig. 2 reading; see docs
  // Joint PD around the ID feed-forward. Chosen: soft in stance, where the MPC's forces carry
  // the body; the robot's stand gains in swing.
  JointGains stance_gains{{20.0, 20.0, 20.0}, {1.0, 1.0, 1.0}};
  JointGains swing_gains{{80.0, 80.0, 80.0}, {2.0, 2.0, 2.0}};
};

class CentroidalMpcController final : public Controller {
 public:
  CentroidalMpcController(const model::Robot& robot, CentroidalMpcControllerSettings settings,
                          TouchdownSettings touchdown);
  const char* name() const override { return "centroidal_mpc"; }
  void start(const Plan& plan) override;
  void compute(double t, const RobotState& state, ControlOutput& out) override;
  bool stand(const RobotState& state) override;

  const CentroidalMpc& mpc() const { return mpc_; }
  const InverseDynamics& inverse_dynamics() const { return id_; }
  const TouchdownHandler& touchdown() const { return touchdown_; }
  bool standing() const { return standing_; }
  const ReferencePoint& stand_reference() const { return stand_; }

 private:
  const model::Robot& robot_;
  CentroidalMpcControllerSettings settings_;
  CentroidalMpc mpc_;
  InverseDynamics id_;
  TouchdownHandler touchdown_;
  StandReferenceMaker stand_maker_;
  const Plan* plan_ = nullptr;
  bool standing_ = false;     // the plan is over: the MPC tracks stand_
  bool resolve_now_ = false;  // the reference changed: solve at the next tick
  ReferencePoint stand_;
  VecX inputs_;                                             // the last good solution, u[0..N-1]
  std::vector<CentroidalState> predicted_;                  // x[1..N] of that solution
  CentroidalState solved_state_ = CentroidalState::Zero();  // x[0] it was solved from
  MpcSolves solves_;
  ReferencePoint ref_, scratch_;
};

// Stance legs: tau = g_leg(q) - J_leg' f (the MPC's force, with the leg's own weight
// compensated); swing legs: the Cartesian PD alone.
struct ConvexMpcControllerSettings {
  ConvexMpcSettings mpc;
  double solve_period = 0.026;  // s (the original: about every 26 ms)
  CartesianGains swing;
  JointGains joint_gains{{0.0, 0.0, 0.0}, {0.5, 0.5, 0.5}};  // sent with every command
};

class ConvexMpcController final : public Controller {
 public:
  ConvexMpcController(const model::Robot& robot, ConvexMpcControllerSettings settings,
                      TouchdownSettings touchdown);
  const char* name() const override { return "convex_mpc"; }
  void start(const Plan& plan) override;
  void compute(double t, const RobotState& state, ControlOutput& out) override;

  const ConvexMpc& mpc() const { return mpc_; }

 private:
  const model::Robot& robot_;
  ConvexMpcControllerSettings settings_;
  ConvexMpc mpc_;
  LegKinematics kin_, kin_ref_;
  model::Data data_;  // leg gravity torques
  TouchdownHandler touchdown_;
  const Plan* plan_ = nullptr;
  LegVectors forces_ = LegVectors::Zero();
  MpcSolves solves_;
  ReferencePoint ref_, scratch_;
};

struct JointPdSettings {
  JointGains gains{{80.0, 80.0, 80.0}, {2.0, 2.0, 2.0}};
  bool feedforward = false;  // add the plan's joint torques (off: a pure PD tracker)
};

class JointPdController final : public Controller {
 public:
  JointPdController(const model::Robot& robot, JointPdSettings settings,
                    TouchdownSettings touchdown);
  const char* name() const override { return "joint_pd"; }
  void start(const Plan& plan) override;
  void compute(double t, const RobotState& state, ControlOutput& out) override;

 private:
  const model::Robot& robot_;
  JointPdSettings settings_;
  TouchdownHandler touchdown_;
  const Plan* plan_ = nullptr;
  ReferencePoint ref_, scratch_;
};

}  // namespace mato::control
