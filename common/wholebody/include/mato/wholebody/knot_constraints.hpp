#pragma once
// The constraints of one knot of Formulation 2, as rows g(x, u) that must be = 0 (equality) or
// <= 0 (inequality), grouped by name:
//
//   friction          running stance feet: the pyramid inscribed in the Coulomb cone,
//                     |t_i . f| <= (mu / sqrt 2) n . f, and n . f >= 0 (4c-4d)
//   liftoff_ramp      running stance feet that lift off later: n . f <= rate x (time to the
//                     lift-off), so a force comes down at a bounded rate before the foot
//                     leaves the ground (liftoff_ramp_constraint.hpp)
//   force_step        running stance feet whose stance goes on from the knot before or to the
//                     knot after: each world component of f_k within `force_step` (N) of that
//                     neighbour's force, the previous iterate's (force_step_constraint.hpp)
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
// Each group is a constraint term of its own, a residual (mato/ocp/residual.hpp) with its rows,
// its Jacobian over the tangent columns it declares, and a name, in its own file:
// friction_constraint.hpp (friction, impulse_friction), liftoff_ramp_constraint.hpp,
// force_step_constraint.hpp,
// clearance_constraint.hpp,
// touchdown_constraint.hpp, foothold_constraint.hpp, stance_speed_constraint.hpp,
// final_orientation_constraint.hpp, torque_speed_constraint.hpp; joint_position,
// joint_velocity and torque are box bounds, one class of the OCP core (ocp::BoundConstraint)
// made by joint_bounds.hpp. Each is tested alone against finite differences
// (tests/unit/wholebody/test_constraint_terms.cpp). KnotConstraints registers the knot's terms by
// name, in the order above, in an ocp::ConstraintSet (mato/ocp/constraint_set.hpp), which stacks
// their rows, tightens the inequalities by the margin and does the augmented-Lagrangian arithmetic.
// The terms read the knot's KnotShared (knot_shared.hpp): the kinematics the knot's cost computed
// for the same state, so a knot evaluates its kinematics once for cost and constraints.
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
// solves (constrained_wholebody_problem.hpp); so do the force_step rows' neighbour forces. The
// multipliers live in a block the constraints share with that loop (multipliers()); it changes
// only between solves.
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mato/model/model.hpp"
#include "mato/model/robot_config.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/terrain.hpp"
#include "mato/ocp/action_model.hpp"
#include "mato/ocp/constraint_set.hpp"
#include "mato/ocp/node_constraints.hpp"
#include "mato/wholebody/eigen_refs.hpp"
#include "mato/wholebody/knot_shared.hpp"

namespace mato::wholebody {

// The rows' kinds, groups and multiplier block are the OCP core's (mato/ocp/node_constraints.hpp).
using ocp::ConstraintGroup;
using ocp::ConstraintKind;
using ocp::ConstraintMultipliers;

enum class KnotConstraintKind { Running, Impact, Terminal };

inline constexpr double kNoCap = std::numeric_limits<double>::infinity();

struct KnotConstraintSettings {
  KnotConstraintKind kind = KnotConstraintKind::Running;
  // Legs carrying forces (running) or impulses (impact) at this knot, in leg order; their
  // terrain normals; landing legs (impact knots) and swing legs (running knots).
  motion::ContactSet contacts{};
  motion::ContactSet landing{};  // impact knots: landing legs; running knots: legs landed here
  motion::ContactSet
      liftoff{};  // running knots: legs in stance at the knot before, not at this one
  std::array<Vec3, kNumLegs> normals{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  double friction = 0.6;  // Coulomb coefficient; the pyramid is inscribed (mu / sqrt 2)
  // Running knots: each stance leg's normal-force cap before its lift-off, N (+inf: none).
  std::array<double, kNumLegs> liftoff_force_cap{kNoCap, kNoCap, kNoCap, kNoCap};
  // Running knots: the largest change of a stance force between neighbouring knots of one stance,
  // N per world axis (+inf: none), and the legs whose stance continues from the knot before /
  // to the knot after (the force_step rows).
  double force_step = kNoCap;
  motion::ContactSet force_step_previous{};
  motion::ContactSet force_step_next{};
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

class KnotConstraints {
 public:
  KnotConstraints(std::shared_ptr<const model::Model> model,
                  std::array<model::FrameIndex, kNumLegs> feet, KnotConstraintSettings settings);

  int size() const { return set_.size(); }
  const std::vector<ConstraintGroup>& groups() const { return set_.groups(); }
  const KnotConstraintSettings& settings() const { return settings_; }
  const std::array<model::FrameIndex, kNumLegs>& feet() const { return feet_; }
  // The named terms (nu = nv - 6 on running knots, 0 otherwise).
  const ocp::ConstraintSet& terms() const { return set_; }
  // The multiplier block the solver updates between solves (shared by copies of this object).
  ConstraintMultipliers& multipliers() const { return set_.multipliers(); }
  // A workspace whose terms read `shared`.
  std::unique_ptr<ocp::ConstraintSetData> create_data(KnotShared* shared) const;

  // g at x = [q; v], u, after the knot's shared data was filled at that point (KnotShared:
  // kinematics, forces or impulses, anchors).
  void evaluate(ocp::ConstraintSetData& work, const ConstVecRef& x, const ConstVecRef& u) const;
  // g and its Jacobians Gx (tangent) and Gu, after a derivative update of the shared data (also
  // the forces' derivatives and, for stance_speed rows, contact_dv_dq).
  void evaluate_diff(ocp::ConstraintSetData& work, const ConstVecRef& x,
                     const ConstVecRef& u) const;

  // The augmented-Lagrangian term of the rows in work.g (after evaluate).
  double penalty_value(const ocp::ConstraintSetData& work) const;
  // Adds its gradient and Gauss-Newton Hessian to out (after evaluate_diff).
  void add_penalty_derivatives(const ocp::ConstraintSetData& work, ocp::ActionData& out) const;
  // Largest violation of each group at work.g: |g| for equalities, max(0, g) for inequalities.
  std::vector<double> violations(const ocp::ConstraintSetData& work) const;
  // lambda <- lambda + rho g (equalities), max(0, lambda + rho g) (inequalities).
  void update_multipliers(const ocp::ConstraintSetData& work) const;

 private:
  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  KnotConstraintSettings settings_;
  ocp::ConstraintSet set_;
};

}  // namespace mato::wholebody
