#include "mato/wholebody/knot_cost.hpp"

#include <limits>

#include "mato/core/error.hpp"
#include "mato/ocp/activation.hpp"
#include "mato/ocp/residual.hpp"
#include "mato/wholebody/centroidal_residuals.hpp"
#include "mato/wholebody/feet_residual.hpp"
#include "mato/wholebody/force_residuals.hpp"
#include "mato/wholebody/state_residuals.hpp"

namespace mato::wholebody {

namespace {

double feet_weight(const KnotCostSettings& s, int leg) {
  const bool stance = s.stance[static_cast<std::size_t>(leg)];
  const CostWeights& w = s.weights;
  switch (s.kind) {
    case KnotKind::Running: return stance ? w.feet_stance : w.feet_swing;
    case KnotKind::Impact: return stance ? w.feet_touchdown : 0.0;
    case KnotKind::Terminal: return (stance ? w.feet_stance : w.feet_swing) * w.terminal_scale;
  }
  return 0.0;
}

std::shared_ptr<const ocp::Activation> quadratic(VecX weights) {
  return std::make_shared<ocp::QuadraticActivation>(std::move(weights));
}

std::shared_ptr<const ocp::Activation> barrier(int n, double weight, VecX lower, VecX upper) {
  return std::make_shared<ocp::QuadraticBarrierActivation>(VecX::Constant(n, weight),
                                                           std::move(lower), std::move(upper));
}

}  // namespace

KnotCostData::KnotCostData(const model::Model& model)
    : shared(std::make_unique<KnotShared>(model)) {}

KnotCost::KnotCost(std::shared_ptr<const model::Model> model,
                   std::array<model::FrameIndex, kNumLegs> feet, KnotCostSettings settings)
    : model_(std::move(model)), settings_(std::move(settings)),
      terms_(model_ ? 2 * model_->nv : 0,
             model_ && settings_.kind == KnotKind::Running ? model_->nv - 6 : 0) {
  ensure(model_ != nullptr, "KnotCost: model must not be null");
  const model::Model& m = *model_;
  const int nv = m.nv;
  const int nj = nv - 6;
  const int ndx = terms_.ndx();
  const int nu = terms_.nu();
  const KnotTarget& target = settings_.target;
  ensure(target.posture.size() == m.nq, "KnotCost: posture has {} entries, expected nq = {}",
         target.posture.size(), m.nq);
  ensure(target.velocity.size() == nv, "KnotCost: target velocity has {} entries, expected nv = {}",
         target.velocity.size(), nv);
  ensure(settings_.scale > 0.0, "KnotCost: scale must be positive");
  ensure(settings_.friction > 0.0, "KnotCost: friction coefficient must be positive");

  // Weights after the knot kind's rules (impact knots track the landing feet only).
  const CostWeights& w = settings_.weights;
  const KnotKind kind = settings_.kind;
  const bool running = kind == KnotKind::Running;
  const bool terminal = kind == KnotKind::Terminal;
  double com = 0.0;
  Vec6 momentum = Vec6::Zero();
  VecX posture = VecX::Zero(nv), velocity = VecX::Zero(nv);
  if (running) {
    com = w.com;
    momentum = w.momentum;
    posture.segment<3>(3).setConstant(w.base_orientation);
    posture.tail(nj).setConstant(w.joint_posture);
    velocity.head<3>().setConstant(w.base_linear_velocity);
    velocity.segment<3>(3).setConstant(w.base_angular_velocity);
    velocity.tail(nj).setConstant(w.joint_velocity);
  } else if (terminal) {
    com = w.com * w.terminal_scale;
    momentum = w.momentum * w.terminal_scale;
    posture.segment<3>(3).setConstant(w.base_orientation * w.terminal_scale);
    posture.tail(nj).setConstant(w.joint_posture * w.terminal_scale);
    velocity.setConstant(w.terminal_velocity);  // the motions end at rest
  }
  VecX feet_w(3 * kNumLegs);
  for (int leg = 0; leg < kNumLegs; ++leg)
    feet_w.segment<3>(3 * leg).setConstant(feet_weight(settings_, leg));

  // Every term carries the knot's scale; a term with no weight is not added.
  const double sc = settings_.scale;
  if (com > 0.0) {
    terms_.add("com", std::make_shared<ComResidual>(model_, nu, target.com),
               quadratic(VecX::Constant(3, com)), sc);
  }
  if ((feet_w.array() > 0.0).any()) {
    terms_.add("feet", std::make_shared<FeetResidual>(model_, feet, nu, target.feet),
               quadratic(feet_w), sc);
  }
  if ((momentum.array() > 0.0).any()) {
    terms_.add("momentum", std::make_shared<MomentumResidual>(model_, nu, target.momentum),
               quadratic(momentum), sc);
  }
  if ((posture.array() > 0.0).any()) {
    terms_.add("posture", std::make_shared<PostureResidual>(model_, nu, target.posture),
               quadratic(posture), sc);
  }
  if ((velocity.array() > 0.0).any()) {
    terms_.add("velocity", velocity_residual(m, nu, target.velocity), quadratic(velocity), sc);
  }
  if (w.joint_limits > 0.0) {
    terms_.add("joint_limits", joint_position_residual(m, nu),
               barrier(nj, w.joint_limits, m.lower_position_limit.tail(nj),
                       m.upper_position_limit.tail(nj)),
               sc);
  }
  if (nu > 0 && w.torque > 0.0) {
    terms_.add("torque", std::make_shared<ocp::ControlResidual>(ndx, nu),
               quadratic(VecX::Constant(nu, w.torque)), sc);
  }
  if (nu > 0 && w.torque_limits > 0.0) {
    const VecX effort = m.effort_limit.tail(nj);
    terms_.add("torque_limits", std::make_shared<ocp::ControlResidual>(ndx, nu),
               barrier(nu, w.torque_limits, -effort, effort), sc);
  }
  const int stance = motion::count(settings_.stance);
  if (running && stance > 0 && w.friction > 0.0) {
    const double inf = std::numeric_limits<double>::infinity();
    terms_.add(
        "friction",
        std::make_shared<FrictionPyramidResidual>(ndx, nu, settings_.stance, settings_.normals,
                                                  settings_.friction),
        barrier(5 * stance, w.friction, VecX::Zero(5 * stance), VecX::Constant(5 * stance, inf)),
        sc);
  }
  if (running && stance > 0 && w.contact_force > 0.0) {
    terms_.add("contact_force",
               std::make_shared<ContactForceResidual>(ndx, nu, settings_.stance, target.forces),
               quadratic(VecX::Constant(3 * stance, w.contact_force)), sc);
  }
}

std::unique_ptr<KnotCostData> KnotCost::create_data() const {
  auto data = std::make_unique<KnotCostData>(*model_);
  data->terms = terms_.create_data(data->shared.get());
  return data;
}

double KnotCost::value(model::Data& data, KnotCostData& work, const ConstVecRef& x,
                       const ConstVecRef& u, const VecX& lambda) const {
  update_knot_shared(*model_, data, *work.shared, x, lambda);
  return terms_.calc(work.terms, x, u);
}

void KnotCost::derivatives(model::Data& data, KnotCostData& work, const ConstVecRef& x,
                           const ConstVecRef& u, const VecX& lambda, const MatX& lambda_x,
                           const MatX& lambda_u, ocp::ActionData& out) const {
  update_knot_shared(*model_, data, *work.shared, x, lambda, lambda_x, lambda_u);
  terms_.calc_diff(work.terms, x, u, out);
}

}  // namespace mato::wholebody
