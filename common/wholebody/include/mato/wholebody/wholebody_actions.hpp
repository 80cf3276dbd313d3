#pragma once
// Action models of the hybrid dynamics (4a)-(4b) of Formulation 2, on x = [q; v]:
//
//  * ContactActionModel: a running knot of length dt with a fixed set of stance feet (none =
//    flight). u = joint torques (nu = nj), tau = [0; u]. The acceleration and contact forces
//    solve M a + h = tau + J^T lambda with J a + dJ/dt v = -kd J v - kp (p - anchor) (Baumgarte
//    stabilisation), or M a + h = tau in flight. Its Integrator (integrator.hpp) takes the
//    step from a: semi-implicit Euler, or in flight (by default) the momentum-conserving step
//    of flight_step.hpp, whose base follows dh/dt = [m g; 0] exactly.
//  * ImpulseActionModel: a touchdown (nu = 0): M (v+ - v-) = J^T Lambda, J v+ = 0 for the feet in
//    contact at that instant (the landing ones and those already down); x' = [q; v+].
//  * TerminalActionModel: the cost of the last knot.
// Derivatives of the dynamics come from mato::model (derivatives.hpp), in the same tangent
// convention as MultibodyState. Each model owns a KnotCost (knot_cost.hpp, its named cost terms)
// and, optionally, the knot's KnotConstraints (knot_constraints.hpp), whose augmented-Lagrangian
// term joins the cost.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "mato/model/contact_dynamics.hpp"
#include "mato/model/data.hpp"
#include "mato/model/derivatives.hpp"
#include "mato/wholebody/integrator.hpp"
#include "mato/wholebody/knot_constraints.hpp"
#include "mato/wholebody/knot_cost.hpp"
#include "mato/wholebody/multibody_state.hpp"

namespace mato::wholebody {

// Baumgarte gains of the contact constraint. The defaults suit the paper's dt = 0.01 s: with
// kd dt = 1 a foot-velocity error is removed in one semi-implicit Euler step, with kp dt^2 = 0.25
// a position error shrinks by a quarter per step. The problem builder refuses gains whose
// discrete correction would overshoot (kd dt > 1.5 or kp dt^2 > 0.5).
struct ContactSettings {
  double baumgarte_velocity = 100.0;   // kd, 1/s
  double baumgarte_position = 2500.0;  // kp, 1/s^2
  double regularization = 1e-10;       // on J M^-1 J^T (rank-deficient legs stay solvable)
  double restitution = 0.0;            // impacts are plastic
  // Flight knots: the momentum-conserving step (flight_step.hpp) instead of semi-implicit Euler,
  // whose O(dt^2 |v| |a|) momentum error an optimiser can exploit (bang-bang joint torques).
  // Read when a ContactActionModel is given no integrator of its own.
  bool momentum_conserving_flight = true;
};

// Workspace of the whole-body action models (one per node).
struct WholeBodyData : ocp::ActionData {
  WholeBodyData(const model::Model& model, int nu, const KnotCost& knot_cost);
  model::Data pin;
  model::DerivativeData deriv;
  std::unique_ptr<KnotCostData> cost_work;
  std::unique_ptr<ocp::ConstraintSetData> constraint_work;  // when the model has constraints
  std::unique_ptr<IntegratorData> step;  // the running node's integrator workspace
  VecX tau;                              // nv, generalised force [0; u]
  VecX a;                                // running: acceleration; impulse: v+
  VecX lambda;                           // 3 per contact: forces (running) or impulses
  MatX lambda_x;                         // 3 nc x 2 nv
  MatX lambda_u;                         // 3 nc x nu
};

// Legs in contact, as frame indices in leg order, with their anchors.
struct StanceFeet {
  std::vector<int> legs;
  std::vector<model::FrameIndex> frames;
  std::vector<Vec3> anchors;  // Baumgarte position targets (world): where each foot touched down
  // The previous iterate's force of each contact at the running knots before and after (the
  // force_step rows read them; empty, or zero for a contact without that neighbour).
  std::vector<Vec3> previous_forces;
  std::vector<Vec3> next_forces;
};

class ContactActionModel final : public ocp::ActionModel {
 public:
  // `integrator` null: the momentum-conserving step for a flight node when
  // settings.momentum_conserving_flight, semi-implicit Euler otherwise. A flight-only
  // integrator on a node with contacts is an error (mato::Error).
  ContactActionModel(std::shared_ptr<const MultibodyState> state, double dt, StanceFeet contacts,
                     ContactSettings settings, KnotCost cost,
                     std::optional<KnotConstraints> constraints = std::nullopt,
                     std::shared_ptr<const Integrator> integrator = nullptr);

  std::unique_ptr<ocp::ActionData> create_data() const override;
  void calc(ocp::ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  std::string name() const override;

  double dt() const { return dt_; }
  const StanceFeet& contacts() const { return contacts_; }
  const KnotCost& cost() const { return cost_; }
  const std::optional<KnotConstraints>& constraints() const { return constraints_; }
  const Integrator& integrator() const { return *integrator_; }
  int num_contacts() const { return static_cast<int>(contacts_.frames.size()); }
  // Moves the Baumgarte anchors (one per contact). Only between solves: models are read
  // concurrently during one.
  void set_anchors(std::vector<Vec3> anchors);
  // The contact forces (3 per contact, world, N) at (x, u) alone, computed in `pin`.
  VecX contact_forces(model::Data& pin, const ConstVecRef& x, const ConstVecRef& u) const;
  // Moves the neighbour forces of the force_step rows (one each per contact), between solves.
  void set_neighbour_forces(std::vector<Vec3> previous, std::vector<Vec3> next);

 private:
  model::ContactOptions options() const;

  std::shared_ptr<const MultibodyState> mstate_;
  double dt_;
  StanceFeet contacts_;
  ContactSettings settings_;
  KnotCost cost_;
  std::optional<KnotConstraints> constraints_;
  std::shared_ptr<const Integrator> integrator_;
};

class ImpulseActionModel final : public ocp::ActionModel {
 public:
  ImpulseActionModel(std::shared_ptr<const MultibodyState> state, StanceFeet contacts,
                     ContactSettings settings, KnotCost cost,
                     std::optional<KnotConstraints> constraints = std::nullopt);

  std::unique_ptr<ocp::ActionData> create_data() const override;
  void calc(ocp::ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  std::string name() const override;

  const StanceFeet& contacts() const { return contacts_; }
  const std::optional<KnotConstraints>& constraints() const { return constraints_; }
  int num_contacts() const { return static_cast<int>(contacts_.frames.size()); }

 private:
  std::shared_ptr<const MultibodyState> mstate_;
  StanceFeet contacts_;
  ContactSettings settings_;
  KnotCost cost_;
  std::optional<KnotConstraints> constraints_;
};

class TerminalActionModel final : public ocp::ActionModel {
 public:
  TerminalActionModel(std::shared_ptr<const MultibodyState> state, KnotCost cost,
                      std::optional<KnotConstraints> constraints = std::nullopt);

  std::unique_ptr<ocp::ActionData> create_data() const override;
  void calc(ocp::ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  void calc_diff(ocp::ActionData& data, const ConstVecRef& x, const ConstVecRef& u) const override;
  std::string name() const override { return "terminal"; }
  const std::optional<KnotConstraints>& constraints() const { return constraints_; }

 private:
  std::shared_ptr<const MultibodyState> mstate_;
  KnotCost cost_;
  std::optional<KnotConstraints> constraints_;
};

// The constraints of a whole-body node (contact, impulse or terminal model), if it has any.
const KnotConstraints* knot_constraints(const ocp::ActionModel& model);

}  // namespace mato::wholebody
