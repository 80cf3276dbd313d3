#pragma once
// The cost of one knot of Formulation 2: the tracking cost Psi_wbd to the centroidal reference
// (CoM X_r(q), centroidal momentum A(q) v, foot positions X_j(q)), the user cost L_wbd (torque
// and state regularisation) and quadratic barriers for joint limits, torque limits and the
// friction pyramid (4c)-(4d), as the paper encodes them.
//
// KnotCost builds the knot's ocp::CostSum (cost_sum.hpp) from CostWeights: one named term per
// entry below, each a residual of its own (centroidal_residuals, feet_residual,
// state_residuals, force_residuals, ocp::ControlResidual and CoordinateResidual) with a
// weighted-squares or barrier activation. Weights follow the knot kind's rules; every term
// carries the knot's scale (dt on running knots, so weights do not depend on the time step; 1 on
// impact and terminal knots).
// Terms whose weights are all zero are left out. Derivatives are Gauss-Newton (J^T W J), taken
// through the contact forces' dependence on (x, u) for the force terms.
//
//   com            c(q) - c_ref                      running, terminal (x terminal_scale)
//   feet           foot origins - p_ref, every leg   swing / stance / touchdown weights
//   momentum       A(q) v - h_ref                    running, terminal (x terminal_scale)
//   posture        q (-) posture                     base orientation, joints
//   velocity       v - v_ref                         running; terminal: terminal_velocity
//   joint_limits   joint angles outside their limits (barrier)
//   torque         u                                 running
//   torque_limits  u outside +-effort (barrier)      running
//   friction       pyramid rows c_i . f_j < 0 (barrier), running stance feet
//   contact_force  f_j - f_ref_j, running stance feet
#include <array>
#include <memory>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/action_model.hpp"
#include "mato/ocp/cost_sum.hpp"
#include "mato/wholebody/eigen_refs.hpp"
#include "mato/wholebody/knot_shared.hpp"

namespace mato::wholebody {

struct CostWeights {
  // Psi_wbd: Q_r, Q_h = [linear; angular], Q_p (swing / stance feet; impact knots use
  // feet_touchdown on the landing feet).
  double com = 1e4;
  Vec6 momentum = (Vec6() << 10.0, 10.0, 10.0, 100.0, 100.0, 100.0).finished();
  double feet_swing = 1e3;
  double feet_stance = 1e3;
  double feet_touchdown = 1e3;
  // L_wbd: joint torques, and the state toward a posture (base orientation to the reference,
  // joints to the standing pose, velocities to zero).
  double torque = 1e-2;
  double base_orientation = 10.0;
  double joint_posture = 1.0;
  double base_linear_velocity = 0.0;
  double base_angular_velocity = 0.0;
  double joint_velocity = 1e-2;
  // The stance feet's contact forces toward CEN's (running knots). Not in the paper's
  // Psi_wbd. Without it FDDP trades CEN's smooth force profile for one-knot spikes (the
  // parkour: 134 N on the front feet in the last 10 ms before lift-off after 0.4 N the knot
  // before) that a compliant contact does not deliver. Off by default: at 0.1 the parkour's
  // first hop flies as planned and the canter's AM residual drops below the paper's, but
  // canter_stop falls in mato-sim and the A1 canter's residuals double (docs/RESULTS.md).
  double contact_force = 0.0;
  // Barriers (4c)-(4d).
  double joint_limits = 1e5;
  double torque_limits = 1e3;
  double friction = 10.0;
  // The terminal knot: tracking and posture weights times terminal_scale, plus the velocity
  // toward zero (the motions end at rest).
  double terminal_scale = 10.0;
  double terminal_velocity = 10.0;
};

// What one knot tracks.
struct KnotTarget {
  Vec3 com = Vec3::Zero();
  Vec6 momentum = Vec6::Zero();
  motion::LegVectors feet = motion::LegVectors::Zero();    // foot-frame origins
  motion::LegVectors forces = motion::LegVectors::Zero();  // contact forces on the feet, world, N
  VecX posture;   // nq: the configuration the state regularisation pulls to (its base
                  // orientation is the reference orientation)
  VecX velocity;  // nv: the velocity it pulls to (usually zero)
};

enum class KnotKind { Running, Impact, Terminal };

struct KnotCostSettings {
  KnotKind kind = KnotKind::Running;
  double scale = 1.0;           // dt for running knots
  motion::ContactSet stance{};  // legs in contact (running) or landing (impact)
  // Terrain normal under each stance foot (Eigen leaves a value-initialised Vec3 undefined).
  std::array<Vec3, kNumLegs> normals{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  double friction = 0.6;  // pyramid coefficient
  CostWeights weights;
  KnotTarget target;
};

// The workspace of one knot's cost (one per node): what its terms share and their data.
struct KnotCostData {
  explicit KnotCostData(const model::Model& model);
  std::unique_ptr<KnotShared> shared;  // on the heap: the terms' data point to it
  ocp::CostSumData terms;
};

class KnotCost {
 public:
  KnotCost(std::shared_ptr<const model::Model> model, std::array<model::FrameIndex, kNumLegs> feet,
           KnotCostSettings settings);

  const KnotCostSettings& settings() const { return settings_; }
  // The named terms (nu = nv - 6 on running knots, 0 otherwise).
  const ocp::CostSum& terms() const { return terms_; }
  std::unique_ptr<KnotCostData> create_data() const;

  // x = [q; v]; u: joint torques (empty on impact / terminal knots); lambda: contact forces of
  // the stance legs in leg order (3 each; read by the force terms of running knots).
  double value(model::Data& data, KnotCostData& work, const ConstVecRef& x, const ConstVecRef& u,
               const VecX& lambda) const;
  // Writes the gradient and the Gauss-Newton Hessian into out.Lx, Lu, Lxx, Luu, Lxu.
  // lambda_x (3 nc x 2 nv) and lambda_u (3 nc x nu): derivatives of the contact forces.
  void derivatives(model::Data& data, KnotCostData& work, const ConstVecRef& x,
                   const ConstVecRef& u, const VecX& lambda, const MatX& lambda_x,
                   const MatX& lambda_u, ocp::ActionData& out) const;

 private:
  std::shared_ptr<const model::Model> model_;
  KnotCostSettings settings_;
  ocp::CostSum terms_;
};

}  // namespace mato::wholebody
