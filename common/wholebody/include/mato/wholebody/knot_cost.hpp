#pragma once
// The cost of one knot of Formulation 2: the tracking cost Psi_wbd to the centroidal reference
// (CoM X_r(q), centroidal momentum A(q) v, foot positions X_j(q)), the user cost L_wbd (torque
// and state regularisation) and quadratic barriers for joint limits, torque limits and the
// friction pyramid (4c)-(4d), as the paper encodes them.
//
// Every term is a weighted least-squares residual, cost = scale * sum_i w_i r_i^2 / 2, with
// scale = dt on running knots (so weights do not depend on the time step) and 1 on impact and
// terminal knots. Derivatives are Gauss-Newton (J^T W J), taken through the contact forces'
// dependence on (x, u) for the friction barrier. A barrier's residual is its violation
// r = g - clamp(g, lower, upper), zero inside the feasible set.
#include <array>
#include <vector>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/motion/legs.hpp"
#include "mato/ocp/action_model.hpp"
#include "mato/wholebody/eigen_refs.hpp"
#include "mato/wholebody/centroidal_derivatives.hpp"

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
  motion::LegVectors feet = motion::LegVectors::Zero();  // foot-frame origins
  motion::LegVectors forces = motion::LegVectors::Zero();  // contact forces on the feet, world, N
  VecX posture;        // nq: the configuration the state regularisation pulls to (its base
                       // orientation is the reference orientation)
  VecX velocity;       // nv: the velocity it pulls to (usually zero)
};

enum class KnotKind { Running, Impact, Terminal };

struct KnotCostSettings {
  KnotKind kind = KnotKind::Running;
  double scale = 1.0;                         // dt for running knots
  motion::ContactSet stance{};                // legs in contact (running) or landing (impact)
  // Terrain normal under each stance foot (Eigen leaves a value-initialised Vec3 undefined).
  std::array<Vec3, kNumLegs> normals{Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ(), Vec3::UnitZ()};
  double friction = 0.6;                      // pyramid coefficient
  CostWeights weights;
  KnotTarget target;
};

// Scratch for one evaluation (one per node and thread).
struct KnotCostData {
  KnotCostData(const model::Model& model, int nu);
  MomentumDerivativeData momentum;
  MatX dh_dq, dh_dv;  // 6 x nv
  MatX point_J, point_WJ;  // CoM and feet rows (15 x nv)
  VecX point_r;            // 15
  MatX Jrow, WJrow;        // momentum rows (6 x 2nv)
  VecX dq, wq;        // nv
  Eigen::RowVectorXd jx, ju;  // one barrier row: 2nv, nu
};

class KnotCost {
 public:
  KnotCost(std::shared_ptr<const model::Model> model, std::array<model::FrameIndex, kNumLegs> feet,
           KnotCostSettings settings);

  const KnotCostSettings& settings() const { return settings_; }

  // q, v: state; u: joint torques (empty on impact / terminal knots); lambda: contact forces
  // of the stance legs in leg order (3 each; empty if none).
  double value(model::Data& data, KnotCostData& work, const ConstVecRef& q, const ConstVecRef& v,
               const ConstVecRef& u, const ConstVecRef& lambda) const;
  // Writes the gradient and the Gauss-Newton Hessian into out.Lx, Lu, Lxx, Luu, Lxu.
  // lambda_x (3 nc x 2 nv) and lambda_u (3 nc x nu): derivatives of the contact forces.
  void derivatives(model::Data& data, KnotCostData& work, const ConstVecRef& q,
                   const ConstVecRef& v, const ConstVecRef& u, const ConstVecRef& lambda,
                   const Eigen::Ref<const MatX>& lambda_x, const Eigen::Ref<const MatX>& lambda_u,
                   ocp::ActionData& out) const;

 private:
  double feet_weight(int leg) const;

  std::shared_ptr<const model::Model> model_;
  std::array<model::FrameIndex, kNumLegs> feet_;
  KnotCostSettings settings_;
  // Weights after the knot kind's rules, times the knot's scale, per residual entry.
  VecX point_w_;   // CoM (3), feet (4 x 3)
  Vec6 momentum_w_;
  VecX state_w_;   // 2 nv, on x (-) [posture; velocity]
  double com_w_ = 0.0;  // before scaling (feet_weight() is too)
  double torque_w_ = 0.0;
  double joint_limit_w_ = 0.0, torque_limit_w_ = 0.0, friction_w_ = 0.0, force_w_ = 0.0;
};

}  // namespace mato::wholebody
