#pragma once
// The constraints of one knot of Formulation 2, as rows g(x, u) that must be = 0 (equality) or
// <= 0 (inequality), grouped by name:
//
//   friction          running stance feet: the pyramid inscribed in the Coulomb cone,
//                     |t_i . f| <= (mu / sqrt 2) n . f, and n . f >= 0 (4c-4d)
//   impulse_friction  impact knots: the same on every impulse of the touchdown
//   touchdown         impact knots: every landing foot sphere on the terrain surface (= 0)
//   clearance         swing feet at running knots and the terminal knot: the foot sphere never
//                     below the surface (>= 0); not
//                     at a leg's lift-off knot, whose state ends the stance (the foot is on the
//                     ground there, held by the stance rows)
//   stance_speed      stance feet at running knots after the first and at the terminal knot:
//                     each component of the foot's
//                     velocity J(q) v within +-stance_speed (0.05 m/s) at the knot's own state.
//                     The Euler step of the acceleration-level contact leaves O(dt |a|) there
//                     (0.16-0.54 m/s after the twisting jump's touchdown); exactly zero is out
//                     of reach of that discretisation, so it is a band, not an equality
//   foothold          the first running knot of a stance: each foot that just landed is where
//                     the contact dynamics hold it (its Baumgarte anchor, horizontally). A
//                     proximal row (below): the anchors are the previous iterate's touchdowns,
//                     so this pulls the touchdown towards them without pinning it there; the
//                     solver moves the anchors until touchdown and anchor agree
//   final_orientation the terminal knot, when the spec gives a final rpy: the base orientation
//                     is the spec's, log(R R_final^T) = 0 (rad), as CEN's last knot has it;
//                     tracking CEN's orientation as a cost let the canter's base end 29 deg off
//                     in yaw and the zero-g reorientation 7 deg short of its 90
//   joint_position    joint limits of the robot YAML
//   joint_velocity    the operating speed limit of the robot YAML
//   torque            the torque limit (effort)
//   torque_speed      the motor's torque-speed line, |tau| + (stall / no_load) |w| <= stall
//                     (where the robot YAML gives one)
//
// Rows are normalised so that one unit is a physically large violation: forces and impulses by
// the body weight (impulses also by the time step), distances by 0.1 m, foot speeds by
// 1 m/s, joint quantities by their limit. A row value of 0.01 is then 1 % of body weight, 1 mm, or
// 1 % of a limit.
//
// The augmented-Lagrangian loop of mato::ocp (mato/ocp/augmented_lagrangian.hpp) solves with
// these rows: the knot's action model adds their Powell-Hestenes-Rockafellar term
// (mato/ocp/node_constraints.hpp) to its cost, and the loop updates the multipliers between FDDP
// solves. The foothold rows are proximal: their target, the foothold's anchor, moves between
// solves (constrained_wholebody_problem.hpp). The multipliers live in a block the constraints
// share with that loop (multipliers()); it changes only between solves.
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/model/robot_config.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/ocp/action_model.hpp"
#include "mato/ocp/node_constraints.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

// The rows' kinds, groups and multiplier block are the OCP core's (mato/ocp/node_constraints.hpp).
using ocp::ConstraintGroup;
using ocp::ConstraintKind;
using ocp::ConstraintMultipliers;

enum class KnotConstraintKind { Running, Impact, Terminal };

struct KnotConstraintSettings {
  KnotConstraintKind kind = KnotConstraintKind::Running;
  // Legs carrying forces (running) or impulses (impact) at this knot, in leg order; their
  // terrain normals; landing legs (impact knots) and swing legs (running knots).
  motion::ContactSet contacts{};
  motion::ContactSet landing{};  // impact knots: landing legs; running knots: legs landed here
  motion::ContactSet
      liftoff{};  // running knots: legs in stance at the knot before, not at this one
  std::array<Vec3, kNumLegs> normals{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  double friction = 0.6;     // Coulomb coefficient; the pyramid is inscribed (mu / sqrt 2)
  double time_step = 0.01;   // s, normalises impulses
  double body_weight = 1.0;  // N, normalises forces (m |g|, or m 9.81 without gravity)
  double foot_radius = 0.0;  // m
  // Swing feet clear the terrain by this much (m, per leg): clearance rows are d >= clearance.
  std::array<double, kNumLegs> clearance{};
  double stance_speed = 0.05;  // m/s, per velocity component; <= 0: no stance_speed rows
  // Every inequality is tightened by this (normalised) margin, g + margin <= 0, so that an
  // iterate the solver accepts at a violation up to its tolerance still meets the true bound.
  double margin = 0.0;
  std::shared_ptr<const motion::Terrain> terrain;  // null: no terrain rows
  std::optional<Quat> final_orientation;           // terminal knot: the base's required orientation
  // The motor's torque-speed line per joint (robot YAML; absent: only the effort bounds tau).
  std::array<std::optional<model::TorqueSpeedLine>, kNumJoints> torque_speed{};
};

// Scratch for one evaluation.
struct KnotConstraintData {
  KnotConstraintData(const model::Model& model, int rows, int nu);
  VecX g;        // rows
  MatX Gx, Gu;   // rows x 2 nv, rows x nu
  MatX point_J;  // 3 x nv
};

class KnotConstraints {
 public:
  KnotConstraints(std::shared_ptr<const model::Model> model,
                  std::array<model::FrameIndex, kNumLegs> feet, KnotConstraintSettings settings);

  int size() const { return rows_; }
  const std::vector<ConstraintGroup>& groups() const { return groups_; }
  const KnotConstraintSettings& settings() const { return settings_; }
  const std::array<model::FrameIndex, kNumLegs>& feet() const { return feet_; }
  // The multiplier block the solver updates between solves (shared by copies of this object).
  ConstraintMultipliers& multipliers() const { return *multipliers_; }
  std::unique_ptr<KnotConstraintData> create_data(int nu) const;

  // g at (q, v, u, lambda). `data` holds the placements of q (forward kinematics done).
  // lambda: forces or impulses of the contact legs in leg order (3 each); anchors: the contact
  // dynamics' anchors of those legs (running knots with a foothold group).
  void evaluate(const model::Data& data, KnotConstraintData& work, const ConstVecRef& q,
                const ConstVecRef& v, const ConstVecRef& u, const ConstVecRef& lambda,
                std::span<const Vec3> anchors = {}) const;
  // g and its Jacobians over the state tangent (Gx) and the controls (Gu). `data` also holds
  // what frame_point_jacobian needs. lambda_x, lambda_u: derivatives of lambda. contact_J,
  // contact_dv_dq (3 per contact x nv): the contact points' Jacobian and d(J v)/dq
  // (model::DerivativeData::Jc, dvc_dq), needed by knots with stance_speed rows.
  void evaluate_diff(const model::Data& data, KnotConstraintData& work, const ConstVecRef& q,
                     const ConstVecRef& v, const ConstVecRef& u, const ConstVecRef& lambda,
                     const Eigen::Ref<const MatX>& lambda_x, const Eigen::Ref<const MatX>& lambda_u,
                     std::span<const Vec3> anchors = {}, const MatX* contact_J = nullptr,
                     const MatX* contact_dv_dq = nullptr) const;

  // The augmented-Lagrangian term of the rows in work.g (after evaluate).
  double penalty_value(const KnotConstraintData& work) const;
  // Adds its gradient and Gauss-Newton Hessian to out (after evaluate_diff).
  void add_penalty_derivatives(const KnotConstraintData& work, ocp::ActionData& out) const;
  // Largest violation of each group at work.g: |g| for equalities, max(0, g) for inequalities.
  std::vector<double> violations(const KnotConstraintData& work) const;
  // lambda <- lambda + rho g (equalities), max(0, lambda + rho g) (inequalities).
  void update_multipliers(const KnotConstraintData& work) const;

 private:
  void add_group(const std::string& name, ConstraintKind kind, int size);
  using MatRefs = Eigen::Ref<const MatX>;
  template <bool Diff>
  void compute(const model::Data& data, KnotConstraintData& work, const ConstVecRef& q,
               const ConstVecRef& v, const ConstVecRef& u, const ConstVecRef& lambda,
               const MatRefs* lambda_x, const MatRefs* lambda_u, std::span<const Vec3> anchors,
               const MatX* contact_J, const MatX* contact_dv_dq) const;

  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  KnotConstraintSettings settings_;
  std::vector<ConstraintGroup> groups_;
  std::vector<ConstraintKind> row_kind_;
  int rows_ = 0;
  std::shared_ptr<ConstraintMultipliers> multipliers_;
};

}  // namespace mato::wholebody
