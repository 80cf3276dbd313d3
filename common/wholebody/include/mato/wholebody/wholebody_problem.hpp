#pragma once
// Formulation 2 as a shooting problem: one running node per knot interval of the MotionSpec
// (contact-constrained dynamics for the stance feet of the schedule at that knot, free dynamics
// in flight), an impulse node at every touchdown knot, a terminal node at the last knot. Every
// node tracks its knot of the CentroidalReference.
//
// State layout: xs has one state per knot, plus one before each impulse: at a touchdown knot k
// the pre-impact state is xs[state_index(k) - 1] and the post-impact one xs[state_index(k)].
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/ocp/shooting_problem.hpp"
#include "mato/wholebody/centroidal_reference.hpp"
#include "mato/wholebody/knot_cost.hpp"
#include "mato/wholebody/wholebody_actions.hpp"

namespace mato::wholebody {

// The step of the flight knots (flight_step.hpp). Momentum-conserving by default, in every
// motion: semi-implicit Euler changes the centroidal momentum by O(dt |v_j|^2) per knot, and
// the optimiser whips the legs at their speed limit to make momentum from nothing (the parkour's
// plan over the gap: h_x jumping 12.6-14.8 kg m/s in flight, 248 N of unexplained rate), which
// no simulator or robot reproduces. Euler stays for comparison.
enum class FlightStep { SemiImplicitEuler, MomentumConserving };

struct WholeBodyProblemSettings {
  CostWeights weights;
  ContactSettings contact;  // its momentum_conserving_flight is set from flight_step
  FlightStep flight_step = FlightStep::MomentumConserving;
  // Joint-velocity weight floor for motions that never touch the ground. With nothing to push
  // on, the optimiser turns the trunk by whipping the light legs (torques flipping at the limit
  // every knot), which a simulated or real robot does not reproduce; at 0.1 the zero-g
  // reorientation flies in mato-sim as planned (docs/wholebody.md, figures in docs/RESULTS.md).
  double contact_free_joint_velocity = 0.1;
  bool impact_nodes = true;  // impulse nodes at touchdowns (else the contact just switches on)
  // Contacts, friction and motor limits as constraints (knot_constraints.hpp), solved by the
  // augmented-Lagrangian loop of solve_wholebody. They replace the soft barriers of CostWeights
  // (joint_limits, torque_limits, friction), which are then not added.
  // The motor torque-speed lines come from the robot YAML (joint_limits.*.stall_torque,
  // no_load_speed).
  bool constraints = true;
  // Inequalities are met with this normalised margin (KnotConstraintSettings::margin): the
  // augmented-Lagrangian tolerance, so an accepted iterate holds the bounds themselves.
  double constraint_margin = 2e-3;
  // Swing feet clear the terrain by swing_clearance (m) in mid-swing, ramping from 0 at
  // lift-off and back to 0 at touchdown over swing_clearance_ramp knots: room for tracking
  // error (the plan's feet otherwise graze edges they pass, d >= 0 only). Off by default: at
  // 2 cm the parkour's front feet cleared the ramp's edge in mato-sim but canter_stop, which
  // flies without it, fell (docs/RESULTS.md). mato check judges d >= 0 either way. A motion's
  // own MotionOptions::swing_clearance takes its place.
  double swing_clearance = 0.0;
  int swing_clearance_ramp = 5;
  // N/s: a stance foot's normal force before its lift-off stays below this rate times the time
  // left to the lift-off (the liftoff_ramp rows, liftoff_ramp_constraint.hpp). 0: no rows.
  double liftoff_force_rate = 0.0;
  // N/s: a stance foot's force changes by at most this rate times dt per knot within a stance,
  // per world axis, and comes down to zero at its lift-off at the same rate (the force_step
  // rows, force_step_constraint.hpp, and liftoff_ramp rows at this rate). A motion's own
  // MotionOptions::force_rate takes its place. 0: no rows. Off by default: docs/RESULTS.md,
  // "A force-rate bound in the whole-body plan".
  double force_rate = 0.0;
};

// `weights` with the tracking weights the motion sets (MotionOptions::wholebody_tracking) in
// place of its own: com -> com, linear / angular momentum -> the three entries of each half of
// momentum, feet_swing / feet_stance -> the same names (feet_touchdown follows feet_stance: a
// landing foot is about to stand), base_orientation -> base_orientation. Throws mato::Error
// naming the term when a weight is negative or not finite.
CostWeights with_motion_tracking(CostWeights weights, const motion::WholeBodyTracking& tracking);

enum class NodeKind { Contact, Flight, Impulse };

struct NodeInfo {
  NodeKind kind = NodeKind::Contact;
  int knot = 0;                   // the knot the node starts from
  motion::ContactSet contacts{};  // stance legs (running) or legs held by the impulse
};

class WholeBodyProblem {
 public:
  // x0: the initial state [q; v] (initial_state() in warm_start.hpp builds it from the spec).
  // The reference is checked against the spec (check_reference). The model gets the spec's
  // gravity.
  WholeBodyProblem(const model::Robot& robot, const motion::MotionSpec& spec,
                   const CentroidalReference& reference, const VecX& x0,
                   WholeBodyProblemSettings settings = {});

  const ocp::ShootingProblem& problem() const { return *problem_; }
  const model::Model& model() const { return *model_; }
  const std::shared_ptr<const model::Model>& model_ptr() const { return model_; }
  const std::shared_ptr<const MultibodyState>& state() const { return state_; }
  const std::array<model::FrameIndex, kNumLegs>& foot_frames() const { return feet_; }
  const motion::MotionSpec& spec() const { return spec_; }
  const CentroidalReference& reference() const { return reference_; }
  // The settings as given, except weights = with_motion_tracking(given, the spec's tracking)
  // and the spec's own force_rate and swing_clearance (MotionOptions) where it sets them.
  const WholeBodyProblemSettings& settings() const { return settings_; }
  // The robot's standing configuration (base at the origin, level): the posture target.
  const VecX& standing_configuration() const { return standing_; }

  const std::vector<NodeInfo>& nodes() const { return nodes_; }  // one per running node
  int knot_count() const { return static_cast<int>(state_of_knot_.size()); }
  // Index in xs of the state at knot k (the post-impact state at a touchdown).
  int state_index(int knot) const { return state_of_knot_.at(static_cast<std::size_t>(knot)); }
  // The running (contact or flight) node leaving knot k; nullopt for the last knot.
  std::optional<int> step_node(int knot) const;
  // The impulse node arriving at knot k, if k is a touchdown.
  std::optional<int> impulse_node(int knot) const;

  // N/s of the force_step rows (settings().force_rate); 0: none.
  double force_rate() const { return settings_.force_rate; }
  double body_weight() const { return body_weight_; }

  // Holds every stance foot, through the contact dynamics' Baumgarte position term, at the point
  // where that foot touched down in xs (feet standing at knot 0: where they are in x0). Returns
  // the largest distance (m) an anchor moved. Call between solves only.
  double hold_feet_at_touchdown(const std::vector<VecX>& xs);
  // The largest distance (m) between a stance anchor and where that foot touched down in xs.
  double anchor_offset(const std::vector<VecX>& xs) const;
  // With force_step rows: sets each contact node's neighbour forces to the stance forces of
  // (xs, us) at the knots before and after, and returns the largest change (N). Call between
  // solves only, after hold_feet_at_touchdown (the forces depend on the anchors).
  double hold_neighbour_forces(const std::vector<VecX>& xs, const std::vector<VecX>& us);
  // The largest difference (N) between a neighbour force and that stance force in (xs, us);
  // 0 without force_step rows.
  double neighbour_force_offset(const std::vector<VecX>& xs, const std::vector<VecX>& us) const;
  // Every contact node's anchors, then its previous and next neighbour forces (3 per contact),
  // and putting them back (e.g. those a kept iterate was solved with).
  std::vector<std::vector<Vec3>> anchors() const;
  void restore_anchors(const std::vector<std::vector<Vec3>>& anchors);

 private:
  motion::MotionSpec spec_;
  CentroidalReference reference_;
  WholeBodyProblemSettings settings_;
  std::shared_ptr<const model::Model> model_;
  std::shared_ptr<const MultibodyState> state_;
  std::array<model::FrameIndex, kNumLegs> feet_{};
  VecX standing_;
  std::vector<NodeInfo> nodes_;
  std::vector<int> state_of_knot_;
  // The contact nodes (their anchors move between solves) and, per contact of each, the knot at
  // which that foot touched down (0: standing from the start).
  std::vector<std::shared_ptr<ContactActionModel>> contact_models_;
  std::vector<std::vector<int>> touchdown_knots_;
  std::vector<int> contact_knots_;    // the knot of each contact node
  std::vector<int> contact_of_knot_;  // per knot: its contact node's index, -1 in flight
  bool force_steps_ = false;          // force_step rows (a rate and constraints): neighbour anchors
  double body_weight_ = 0.0;          // N (m |g|, or m 9.81 without gravity): the rows' force unit
  // The stance forces of each contact node at (xs, us), in its contacts' order, and the
  // neighbour forces they give each contact node (zero where a leg has none), with the largest
  // difference from the ones it holds.
  std::vector<std::vector<Vec3>> stance_forces(const std::vector<VecX>& xs,
                                               const std::vector<VecX>& us) const;
  double neighbour_forces(const std::vector<VecX>& xs, const std::vector<VecX>& us,
                          std::vector<std::vector<Vec3>>& previous,
                          std::vector<std::vector<Vec3>>& next) const;
  // The anchors that would hold the feet at their touchdowns in xs, and their largest offset.
  std::vector<std::vector<Vec3>> touchdown_anchors(const std::vector<VecX>& xs,
                                                   double& offset) const;
  std::unique_ptr<ocp::ShootingProblem> problem_;
};

}  // namespace mato::wholebody
