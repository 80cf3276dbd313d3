#pragma once
// The full-centroidal convex MPC of Sec. IV-B: at every re-solve, the plan is sampled at the
// N horizon steps, the dynamics (9) are linearized there, discretized exactly (10), condensed
// (11) and the dense QP is solved for u = [f_0 .. f_3, a] over the horizon.
//
// Cost: Psi_qp = sum_i |x[i] - x_ref[i]|^2_Q + |u[i] - u_ref[i]|^2_R, with Q on (h, q_b, q_j,
// qd_j) and R on (f, a). The paper regularizes |u|^2_R; this regularizes towards the plan's
// forces and joint accelerations u_ref instead, so that on the plan the plan is the optimum.
// Constraints, per step and per leg in stance on the plan (at the leg's clock): friction
// pyramid |f . t_k| <= mu f . n (k = 1, 2) and f_min <= f . n <= max(f_max, f_ref . n) (the
// plan's own push where it is above the cap: the planner keeps it within the motor limits) in
// the terrain's frame at the planned foot (flat ground: n = z); legs in swing have f = 0.
// |a_i| <= a_max.
#include <array>
#include <optional>
#include <vector>

#include "mato/control/centroidal_dynamics.hpp"
#include "mato/control/condensing.hpp"
#include "mato/control/reference_clock.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/qp/qp.hpp"

namespace mato::control {

struct CentroidalMpcSettings {
  int horizon = 5;          // steps (the paper: 50 ms at 100 Hz)
  double time_step = 0.01;  // s per step
  // Diagonal of Q (per state block) and R (per input block). Chosen; the paper gives none.
  Vec3 linear_momentum_weight = Vec3::Constant(10.0);                            // 1 / (kg m/s)^2
  Vec3 angular_momentum_weight = Vec3::Constant(100.0);                          // 1 / (kg m^2/s)^2
  Vec3 position_weight = Vec3::Constant(2.0e4);                                  // 1 / m^2
  Vec3 orientation_weight = Vec3::Constant(2.0e3);                               // 1 / rad^2
  std::array<double, kJointsPerLeg> joint_position_weight{400.0, 400.0, 400.0};  // 1 / rad^2
  std::array<double, kJointsPerLeg> joint_velocity_weight{2.0, 2.0, 2.0};        // 1 / (rad/s)^2
  double force_weight = 1.0e-3;               // 1 / N^2, on f - f_ref
  double joint_acceleration_weight = 1.0e-5;  // 1 / (rad/s^2)^2, on a - a_ref
  double friction = 0.6;                      // pyramid coefficient (the plans' default)
  double min_normal_force = 0.0;              // N
  double max_normal_force = 150.0;         // N, per foot (raised to the plan's force where larger)
  double max_joint_acceleration = 500.0;   // rad/s^2
  std::optional<motion::Terrain> terrain;  // contact normals; none = flat, n = z
  qp::Settings qp;

  CentroidalState state_weights() const;
  CentroidalInput input_weights() const;
};

class CentroidalMpc {
 public:
  CentroidalMpc(const model::Model& model, std::array<model::FrameIndex, kNumLegs> foot_frames,
                CentroidalMpcSettings settings);

  const CentroidalMpcSettings& settings() const { return settings_; }
  int horizon() const { return settings_.horizon; }
  int num_variables() const { return layout::kInputSize * settings_.horizon; }
  int num_constraints() const { return kRowsPerStep * settings_.horizon; }

  // Builds the QP (sample, linearize, condense, constrain) and solves it, warm-started from
  // the previous solve. Never allocates. The result is in solution() / first_input().
  qp::Status solve(const Plan& plan, const ReferenceClock& clock, const ConfigVector& q,
                   const VelocityVector& v);
  // The same with one reference held over the whole horizon (the stand after a plan, stand.hpp).
  qp::Status solve(const ReferencePoint& stand, const ConfigVector& q, const VelocityVector& v);

  // The stages of solve(), for tests and benchmarks.
  void build(const Plan& plan, const ReferenceClock& clock, const ConfigVector& q,
             const VelocityVector& v);
  void build(const ReferencePoint& stand, const ConfigVector& q, const VelocityVector& v);
  qp::Status solve_built();

  const qp::Problem& problem() const { return problem_; }
  const qp::Result& result() const { return result_; }
  const VecX& solution() const { return result_.x; }  // u[0..N-1], 24 each
  CentroidalInput first_input() const { return result_.x.head<layout::kInputSize>(); }
  const CentroidalState& initial_state() const { return x0_; }
  std::span<const StepLinearization> steps() const { return steps_; }
  std::span<const CentroidalState> state_reference() const { return x_ref_; }
  std::span<const CentroidalInput> input_reference() const { return u_ref_; }
  // Stance flag of each leg at each step, as constrained.
  const std::vector<ContactSet>& contacts() const { return contacts_; }
  // The reference at step i = 0..N (i = 0: now).
  const ReferencePoint& reference(int i) const { return reference_[static_cast<std::size_t>(i)]; }

  // x[1..N] predicted by (10) from initial_state() under the inputs u (24 N).
  void predict(const VecX& u, std::vector<CentroidalState>& states) const;

  static constexpr int kRowsPerLeg = 5;  // four pyramid faces, normal force
  static constexpr int kRowsPerStep = kRowsPerLeg * kNumLegs;

 private:
  void build_from_reference(const ConfigVector& q, const VelocityVector& v);  // reference_ filled
  void set_constraints();

  const model::Model& model_;
  model::Data data_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  CentroidalMpcSettings settings_;
  CentroidalState state_weights_;
  CentroidalInput input_weights_;

  std::vector<ReferencePoint> reference_;  // N + 1
  ReferencePoint scratch_;
  std::vector<StepLinearization> steps_;
  std::vector<CentroidalState> x_ref_;
  std::vector<CentroidalInput> u_ref_;
  std::vector<ContactSet> contacts_;
  CentroidalState x0_ = CentroidalState::Zero();
  CentroidalCondenser condenser_;

  qp::Problem problem_;
  qp::Workspace workspace_;
  qp::Result result_;
  bool warm_ = false;
};

}  // namespace mato::control
