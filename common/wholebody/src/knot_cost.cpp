#include "mato/wholebody/knot_cost.hpp"

#include <algorithm>

#include "contact_geometry.hpp"
#include "mato/core/error.hpp"
#include "mato/model/centroidal.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/jacobian.hpp"
#include "so3.hpp"

namespace mato::wholebody {

namespace {

using detail::foot_position;
using detail::tangents;

// The five pyramid rows of a stance foot: n.f >= 0 and mu n.f -+ t_i.f >= 0.
std::array<Vec3, 5> pyramid_rows(const Vec3& n, double mu) {
  Vec3 t1, t2;
  tangents(n, t1, t2);
  return {n, mu * n - t1, mu * n + t1, mu * n - t2, mu * n + t2};
}

double violation(double value, double lower, double upper) {
  return value - std::clamp(value, lower, upper);
}

}  // namespace

KnotCostData::KnotCostData(const model::Model& model, int nu)
    : momentum(model),
      dh_dq(MatX::Zero(6, model.nv)),
      dh_dv(MatX::Zero(6, model.nv)),
      point_J(MatX::Zero(3 + 3 * kNumLegs, model.nv)),
      point_WJ(MatX::Zero(3 + 3 * kNumLegs, model.nv)),
      point_r(VecX::Zero(3 + 3 * kNumLegs)),
      Jrow(MatX::Zero(6, 2 * model.nv)),
      WJrow(MatX::Zero(6, 2 * model.nv)),
      dq(VecX::Zero(model.nv)),
      wq(VecX::Zero(model.nv)),
      jx(Eigen::RowVectorXd::Zero(2 * model.nv)),
      ju(Eigen::RowVectorXd::Zero(nu)) {}

KnotCost::KnotCost(std::shared_ptr<const model::Model> model,
                   std::array<model::FrameIndex, kNumLegs> feet, KnotCostSettings settings)
    : model_(std::move(model)), feet_(feet), settings_(std::move(settings)) {
  ensure(model_ != nullptr, "KnotCost: model must not be null");
  const int nq = model_->nq;
  const int nv = model_->nv;
  const KnotTarget& target = settings_.target;
  ensure(target.posture.size() == nq, "KnotCost: posture has {} entries, expected nq = {}",
         target.posture.size(), nq);
  ensure(target.velocity.size() == nv, "KnotCost: target velocity has {} entries, expected nv = {}",
         target.velocity.size(), nv);
  ensure(settings_.scale > 0.0, "KnotCost: scale must be positive");
  ensure(settings_.friction > 0.0, "KnotCost: friction coefficient must be positive");

  const CostWeights& w = settings_.weights;
  state_w_ = VecX::Zero(2 * nv);
  switch (settings_.kind) {
    case KnotKind::Running:
      com_w_ = w.com;
      momentum_w_ = w.momentum;
      torque_w_ = w.torque;
      state_w_.segment<3>(3).setConstant(w.base_orientation);
      state_w_.segment(6, nv - 6).setConstant(w.joint_posture);
      state_w_.segment<3>(nv).setConstant(w.base_linear_velocity);
      state_w_.segment<3>(nv + 3).setConstant(w.base_angular_velocity);
      state_w_.tail(nv - 6).setConstant(w.joint_velocity);
      break;
    case KnotKind::Impact:
      com_w_ = 0.0;
      momentum_w_.setZero();
      torque_w_ = 0.0;
      break;
    case KnotKind::Terminal:
      com_w_ = w.com * w.terminal_scale;
      momentum_w_ = w.momentum * w.terminal_scale;
      torque_w_ = 0.0;
      state_w_.segment<3>(3).setConstant(w.base_orientation * w.terminal_scale);
      state_w_.segment(6, nv - 6).setConstant(w.joint_posture * w.terminal_scale);
      state_w_.tail(nv).setConstant(w.terminal_velocity);
      break;
  }
  // CoM and feet are point residuals stacked into one block (15 rows).
  point_w_ = VecX::Zero(3 + 3 * kNumLegs);
  point_w_.head<3>().setConstant(com_w_);
  for (int leg = 0; leg < kNumLegs; ++leg) point_w_.segment<3>(3 + 3 * leg).setConstant(feet_weight(leg));
  // Every weight carries the knot's scale, so derivatives need no final rescaling.
  const double sc = settings_.scale;
  point_w_ *= sc;
  momentum_w_ *= sc;
  state_w_ *= sc;
  torque_w_ *= sc;
  joint_limit_w_ = sc * w.joint_limits;
  torque_limit_w_ = sc * w.torque_limits;
  friction_w_ = sc * w.friction;
  force_w_ = settings_.kind == KnotKind::Running ? sc * w.contact_force : 0.0;
}

double KnotCost::feet_weight(int leg) const {
  const bool stance = settings_.stance[static_cast<std::size_t>(leg)];
  const CostWeights& w = settings_.weights;
  switch (settings_.kind) {
    case KnotKind::Running: return stance ? w.feet_stance : w.feet_swing;
    case KnotKind::Impact: return stance ? w.feet_touchdown : 0.0;
    case KnotKind::Terminal: return (stance ? w.feet_stance : w.feet_swing) * w.terminal_scale;
  }
  return 0.0;
}

double KnotCost::value(model::Data& data, KnotCostData& work, const ConstVecRef& q,
                       const ConstVecRef& v, const ConstVecRef& u, const ConstVecRef& lambda) const {
  const model::Model& m = *model_;
  const KnotTarget& target = settings_.target;
  const int nv = m.nv;
  double sum = 0.0;

  model::centroidal_momentum(m, data, q, v);  // also the CoM and the placements
  sum += point_w_[0] * (data.com - target.com).squaredNorm();
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const double w = point_w_[3 + 3 * leg];
    if (w > 0.0) sum += w * (foot_position(m, data, feet_[leg]) - target.feet.col(leg)).squaredNorm();
  }
  sum += (momentum_w_.array() * (data.hg - target.momentum).array().square()).sum();
  // State regularisation on x (-) [posture; velocity].
  model::difference(m, target.posture, q, work.dq);
  sum += (state_w_.head(nv).array() * work.dq.array().square()).sum();
  sum += (state_w_.tail(nv).array() * (v - target.velocity).array().square()).sum();
  for (int i = 6; i < nv; ++i) {
    const double r = violation(q[i + 1], m.lower_position_limit[i + 1], m.upper_position_limit[i + 1]);
    sum += joint_limit_w_ * r * r;
  }
  if (u.size() > 0) {
    sum += torque_w_ * u.squaredNorm();
    for (int j = 0; j < u.size(); ++j) {
      const double limit = m.effort_limit[6 + j];
      const double r = violation(u[j], -limit, limit);
      sum += torque_limit_w_ * r * r;
    }
  }
  if (settings_.kind == KnotKind::Running && lambda.size() > 0) {
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!settings_.stance[static_cast<std::size_t>(leg)]) continue;
      const Vec3 f = lambda.segment<3>(3 * c++);
      for (const Vec3& row : pyramid_rows(settings_.normals[leg], settings_.friction)) {
        const double r = std::min(0.0, row.dot(f));
        sum += friction_w_ * r * r;
      }
      sum += force_w_ * (f - target.forces.col(leg)).squaredNorm();
    }
  }
  return 0.5 * sum;
}

void KnotCost::derivatives(model::Data& data, KnotCostData& work, const ConstVecRef& q,
                           const ConstVecRef& v, const ConstVecRef& u, const ConstVecRef& lambda,
                           const Eigen::Ref<const MatX>& lambda_x,
                           const Eigen::Ref<const MatX>& lambda_u, ocp::ActionData& out) const {
  const model::Model& m = *model_;
  const KnotTarget& target = settings_.target;
  const int nv = m.nv;
  const int nu = static_cast<int>(u.size());
  auto Lq = out.Lx.head(nv);
  auto Lqq = out.Lxx.topLeftCorner(nv, nv);

  // CoM, momentum and feet share one kinematics pass.
  centroidal_momentum_derivatives(m, data, work.momentum, q, v, work.dh_dq, work.dh_dv);

  // Point residuals (CoM, feet): J^T W J in one product.
  work.point_r.head<3>() = data.com - target.com;
  work.point_J.topRows<3>() = work.dh_dv.topRows<3>() / data.mass;  // k = m dc/dt
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Index row = 3 + 3 * leg;
    work.point_r.segment<3>(row) = foot_position(m, data, feet_[leg]) - target.feet.col(leg);
    model::frame_point_jacobian(m, data, feet_[leg], work.point_J.middleRows(row, 3));
  }
  work.point_WJ = point_w_.asDiagonal() * work.point_J;
  Lq.noalias() = work.point_WJ.transpose() * work.point_r;
  Lqq.noalias() = work.point_J.transpose() * work.point_WJ;
  out.Lx.tail(nv).setZero();
  out.Lxx.rightCols(nv).setZero();
  out.Lxx.bottomLeftCorner(nv, nv).setZero();

  // Momentum: [dh/dq, A] over the whole state.
  if (momentum_w_.squaredNorm() > 0.0) {
    const Vec6 wr = momentum_w_.cwiseProduct(data.hg - target.momentum);
    work.Jrow.leftCols(nv) = work.dh_dq;
    work.Jrow.rightCols(nv) = work.dh_dv;
    out.Lx.noalias() += work.Jrow.transpose() * wr;
    work.WJrow = momentum_w_.asDiagonal() * work.Jrow;
    out.Lxx.noalias() += work.Jrow.transpose() * work.WJrow;
  }

  // State regularisation: d(q (-) q_ref)/dq is the identity but for the base rotation block.
  model::difference(m, target.posture, q, work.dq);
  VecX& wq = work.wq;
  wq = state_w_.head(nv).cwiseProduct(work.dq);
  Lq += wq;
  Lqq.diagonal() += state_w_.head(nv);
  {
    const Mat3 jinv = so3::left_jacobian_inverse(work.dq.segment<3>(3));
    const auto w3 = state_w_.segment<3>(3);
    Lq.segment<3>(3) += jinv.transpose() * wq.segment<3>(3) - wq.segment<3>(3);
    Lqq.block<3, 3>(3, 3) += jinv.transpose() * w3.asDiagonal() * jinv;
    Lqq.block<3, 3>(3, 3).diagonal() -= w3;
  }
  out.Lx.tail(nv) += state_w_.tail(nv).cwiseProduct(v - target.velocity);
  out.Lxx.bottomRightCorner(nv, nv).diagonal() += state_w_.tail(nv);

  for (int i = 6; i < nv; ++i) {
    const double r = violation(q[i + 1], m.lower_position_limit[i + 1], m.upper_position_limit[i + 1]);
    if (r == 0.0) continue;
    Lq[i] += joint_limit_w_ * r;
    Lqq(i, i) += joint_limit_w_;
  }
  out.Lu.setZero();
  out.Luu.setZero();
  out.Lxu.setZero();
  if (nu > 0) {
    out.Lu += torque_w_ * u;
    out.Luu.diagonal().array() += torque_w_;
    for (int j = 0; j < nu; ++j) {
      const double limit = m.effort_limit[6 + j];
      const double r = violation(u[j], -limit, limit);
      if (r == 0.0) continue;
      out.Lu[j] += torque_limit_w_ * r;
      out.Luu(j, j) += torque_limit_w_;
    }
  }
  if (settings_.kind == KnotKind::Running && lambda.size() > 0) {
    int c = 0;
    for (int leg = 0; leg < kNumLegs; ++leg) {
      if (!settings_.stance[static_cast<std::size_t>(leg)]) continue;
      const Eigen::Index row0 = 3 * c++;
      const Vec3 f = lambda.segment<3>(row0);
      for (const Vec3& row : pyramid_rows(settings_.normals[leg], settings_.friction)) {
        const double r = row.dot(f);
        if (r >= 0.0) continue;
        Eigen::RowVectorXd& jx = work.jx;
        jx.noalias() = row.transpose() * lambda_x.middleRows(row0, 3);
        out.Lx.noalias() += friction_w_ * r * jx.transpose();
        out.Lxx.noalias() += friction_w_ * (jx.transpose() * jx);
        if (nu > 0) {
          Eigen::RowVectorXd& ju = work.ju;
          ju.noalias() = row.transpose() * lambda_u.middleRows(row0, 3);
          out.Lu.noalias() += friction_w_ * r * ju.transpose();
          out.Luu.noalias() += friction_w_ * (ju.transpose() * ju);
          out.Lxu.noalias() += friction_w_ * (jx.transpose() * ju);
        }
      }
      if (force_w_ > 0.0) {
        const Vec3 r = f - target.forces.col(leg);
        const auto fx = lambda_x.middleRows(row0, 3);
        out.Lx.noalias() += force_w_ * (fx.transpose() * r);
        out.Lxx.noalias() += force_w_ * (fx.transpose() * fx);
        if (nu > 0) {
          const auto fu = lambda_u.middleRows(row0, 3);
          out.Lu.noalias() += force_w_ * (fu.transpose() * r);
          out.Luu.noalias() += force_w_ * (fu.transpose() * fu);
          out.Lxu.noalias() += force_w_ * (fx.transpose() * fu);
        }
      }
    }
  }
}

}  // namespace mato::wholebody
