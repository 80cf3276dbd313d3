#include "mato/wholebody/centroidal_derivatives.hpp"

#include "mato/model/centroidal.hpp"
#include "mato/model/kinematics.hpp"

namespace mato::wholebody {

namespace {

using model::ForceT;
using model::InertiaT;
using model::MotionT;

// A single-dof joint's unit twist in its own (child body) frame.
MotionT<double> joint_axis(const model::Model& m, int i) {
  if (m.joint_types[static_cast<std::size_t>(i)] == model::JointType::Prismatic) {
    return {m.joint_axes[i], Eigen::Vector3d::Zero()};
  }
  return {Eigen::Vector3d::Zero(), m.joint_axes[i]};
}

}  // namespace

MomentumDerivativeData::MomentumDerivativeData(const model::Model& m)
    : twist(static_cast<std::size_t>(m.nbodies), model::Motion::Zero()),
      momentum(static_cast<std::size_t>(m.nbodies), model::Force::Zero()),
      inertia(static_cast<std::size_t>(m.nbodies), model::Inertia::Zero()) {}

void centroidal_momentum_derivatives(const model::Model& m, model::Data& data,
                                     MomentumDerivativeData& work, const ConstVecRef& q,
                                     const ConstVecRef& v, MatRef dh_dq, MatRef dh_dv) {
  model::forward_kinematics(m, data, q, v);   // data.v: body twists
  model::centroidal_momentum(m, data, q, v);  // data.Ag, data.hg, data.com
  dh_dv = data.Ag;

  const int nb = m.nbodies;
  auto& twist = work.twist;
  auto& momentum = work.momentum;
  auto& inertia = work.inertia;
  for (int i = 0; i < nb; ++i) {
    twist[i] = data.oMi[i].act(data.v[i]);
    inertia[i] = data.oMi[i].act(m.inertias[i]);
    momentum[i] = inertia[i] * twist[i];
  }
  // Subtree sums, leaves first (massless links add nothing).
  for (int i = nb - 1; i > 0; --i) {
    const int p = m.parents[i];
    momentum[p] += momentum[i];
    if (inertia[i].mass <= 0.0) continue;
    if (inertia[p].mass > 0.0) {
      inertia[p] += inertia[i];
    } else {
      const Eigen::Matrix3d own = inertia[p].rotational;
      inertia[p] = inertia[i];
      inertia[p].rotational += own;
    }
  }

  const double mass = data.mass;
  const Eigen::Vector3d& c = data.com;
  const Eigen::Vector3d k = data.hg.head<3>();
  auto centroidal_column = [&](int col, const ForceT<double>& dH) {
    // l = H_ang - c x k; dc = (column of A's linear rows) / m.
    const Eigen::Vector3d dc = data.Ag.block<3, 1>(0, col) / mass;
    dh_dq.block<3, 1>(0, col) = dH.linear;
    dh_dq.block<3, 1>(3, col) = dH.angular - dc.cross(k) - c.cross(dH.linear);
  };

  dh_dq.leftCols<3>().setZero();  // translating the robot changes no momentum
  const Eigen::Vector3d p = data.oMi[0].translation;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d e = Eigen::Vector3d::Unit(a);
    const MotionT<double> d{p.cross(e), e};
    const ForceT<double> dH = d.cross(momentum[0]) - inertia[0] * d.cross(twist[0]);
    centroidal_column(3 + a, dH);
  }
  for (int j = 1; j < nb; ++j) {
    const MotionT<double> s = data.oMi[j].act(joint_axis(m, j));
    const ForceT<double> dH = s.cross(momentum[j]) - inertia[j] * s.cross(twist[m.parents[j]]);
    centroidal_column(m.idx_v[j], dH);
  }
}

}  // namespace mato::wholebody
