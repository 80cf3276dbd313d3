// Analytic RNEA derivatives in the world frame (Carpentier & Mansard 2018), written from the
// equations below; spatial vectors are at the world origin, [linear; angular].
//
// Every body i moves rigidly with the dofs k that support it. Displacing dof k turns every
// world quantity attached to the subtree of k by the twist S_k (motions: S_k x, forces:
// S_k x*), except for the parts that do not move with it. Writing the exceptions as column
// terms of k:
//   d v_i / dq_k   = S_k x v_i - w_k
//   d a_i / dq_k   = S_k x a_i - alpha_k - w_k x v_i + beta_k
//   d a_i / dv_k   = S_k x v_i - gamma_k,            d v_i / dv_k = S_k
// with, for a joint of parent body l:  w = S x v_l, alpha = S x a_l, beta = w x v_l, gamma = 2 w;
// for the base translations all four vanish; for the base rotations (S = [p x e; e]):
// w = S x v_0, alpha = S x a_0, beta = w x v_0, gamma = w - [dp/dt x e; 0].
// With B_i w = I_i (w x v_i) + w x* (I_i v_i) + v_i x* (I_i w), the body forces
// f_i = I_i a_i + v_i x* I_i v_i - f_ext,i then change by
//   d f_i / dq_k = S_k x* f_i + I_i (beta_k - alpha_k) - B_i w_k + Phi_i S_k,ang
//   d f_i / dv_k = B_i S_k - I_i gamma_k
// (Phi_i: world point forces lambda at p do not turn with the body: -[lambda]x, -[p]x[lambda]x).
// Summed over a subtree these use the composites Ic, Bc, Phic, F. tau_j = S_j^T F_j; when dof
// k is an ancestor of j, S_j turns too and its term cancels S_k x* F_j, leaving
//   dtau_j/dq_k = (Ic_j S_j).(beta_k - alpha_k) - (Bc_j^T S_j).w_k + (Phic_j^T S_j).S_k,ang,
// and when k is a descendant, dtau_j/dq_k = S_j^T G_k with G_k = dF_k/dq_k. The base rows are
// S_b^T F_0 with S_b = [I [p]x; 0 I], whose own derivative adds [0; -e x F_0,lin] for the
// base translations.
//
// Call order (rnea_derivatives): forward_sweep, add_point_forces, backward_sweep, mass_matrix,
// rnea_partials. The dynamics derivatives first sweep at a = 0, solve for ddq and the contact
// forces, then add them with add_acceleration and add_point_forces_to_composites (the RNEA is
// affine in both) before rnea_partials.
#include <cmath>

#include "derivatives_sweep.hpp"
#include "mato/model/configuration.hpp"
#include "mato/model/derivatives.hpp"
#include "mato/model/impl/joint.hxx"

namespace mato::model {
namespace {

using Vec6 = mato::Vec6;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// The sweeps keep spatial vectors as [linear; angular] columns; their products are
// spatial.hpp's.
Vec6 motion_cross(const Vec6& x, const Vec6& y) {
  return Motion::from(x).cross(Motion::from(y)).vector();
}
Vec6 force_cross(const Vec6& x, const Vec6& f) {
  return Motion::from(x).cross(Force::from(f)).vector();
}

// Velocity of the point p under the twist m.
Vec3 point_velocity(const Vec6& m, const Vec3& p) { return m.head<3>() + m.tail<3>().cross(p); }

// B = -I [v x] + [. x* (I v)] + [v x*] I, the 6 x 6 map w -> I (w x v) + w x* I v + v x* I w.
Mat6 coriolis_matrix(const Mat6& inertia, const Vec6& v) {
  const Mat3 w_hat = skew(Vec3(v.tail<3>()));
  const Mat3 v_hat = skew(Vec3(v.head<3>()));
  const Vec6 h = inertia * v;
  // [v x] = [w^ v^; 0 w^],  [v x*] = [w^ 0; v^ w^],  (. x* h) = [0 -h_l^; -h_l^ -h_a^].
  Mat6 out;
  out.leftCols<3>().noalias() = -inertia.leftCols<3>() * w_hat;
  out.rightCols<3>().noalias() = -(inertia.leftCols<3>() * v_hat + inertia.rightCols<3>() * w_hat);
  const Mat3 hl_hat = skew(Vec3(h.head<3>()));
  out.block<3, 3>(0, 3) -= hl_hat;
  out.block<3, 3>(3, 0) -= hl_hat;
  out.block<3, 3>(3, 3) -= skew(Vec3(h.tail<3>()));
  out.topRows<3>().noalias() += w_hat * inertia.topRows<3>();
  out.bottomRows<3>().noalias() += v_hat * inertia.topRows<3>() + w_hat * inertia.bottomRows<3>();
  return out;
}

// S_b^T x = [x_lin; x_ang - p x x_lin]: generalised force on the base (moment about p).
Vec6 base_project(const Vec3& p, const Vec6& x) {
  Vec6 out;
  out << x.head<3>(), x.tail<3>() - p.cross(x.head<3>());
  return out;
}

// The world point force lambda at p as a spatial force, and its rotation term Phi.
void subtract_point_force(const Vec3& p, const Vec3& lambda, Vec6& force, Mat6x3& phi) {
  force.head<3>() -= lambda;
  force.tail<3>() -= p.cross(lambda);
  const Mat3 l_hat = skew(lambda);
  phi.topRows<3>() -= l_hat;
  phi.bottomRows<3>().noalias() -= skew(p) * l_hat;
}

Vec3 frame_position(const Model& model, const DerivativeData& d, const PointForce& pf) {
  ensure(pf.frame >= 0 && pf.frame < static_cast<FrameIndex>(model.frames.size()),
         "rnea_derivatives: external force at frame index {} (model has {} frames)", pf.frame,
         model.frames.size());
  const Frame& frame = model.frames[at(pf.frame)];
  const auto& body = d.bodies[at(frame.body)];
  return body.rotation * frame.placement.translation + body.position;
}

}  // namespace

namespace detail {

void forward_sweep(const Model& model, DerivativeData& d, const ConstVec& q, const ConstVec& v,
                   const ConstVec& a, const Vec3& gravity, bool dynamics) {
  check_sizes(model, "q", q.size(), model.nq);
  check_sizes(model, "v", v.size(), model.nv);
  check_sizes(model, "a", a.size(), model.nv);
  auto& base = d.bodies[0];
  base.rotation = base_quaternion(model, q).toRotationMatrix();
  base.position = q.head<3>();
  const Vec3 p = base.position;
  const Vec3 pd = v.head<3>(), omega = v.segment<3>(3);
  const Vec3 pdd = a.head<3>(), omegad = a.segment<3>(3);
  base.v << pd + p.cross(omega), omega;
  base.a << pdd + pd.cross(omega) + p.cross(omegad) - gravity, omegad;
  d.S.leftCols<6>().setZero();
  d.alpha.leftCols<6>().setZero();
  d.w.leftCols<6>().setZero();
  d.beta.leftCols<6>().setZero();
  d.gamma.leftCols<6>().setZero();
  for (int m = 0; m < 3; ++m) {
    // Translations move every world quantity rigidly: all their column terms vanish.
    const Vec3 e = Vec3::Unit(m);
    d.S(m, m) = 1.0;
    d.S.col(3 + m) << p.cross(e), e;
    const Vec6 s = d.S.col(3 + m);
    const Vec6 w = motion_cross(s, base.v);
    d.w.col(3 + m) = w;
    d.alpha.col(3 + m) = motion_cross(s, base.a);
    d.beta.col(3 + m) = motion_cross(w, base.v);
    d.gamma.col(3 + m) = w;
    d.gamma.col(3 + m).head<3>() -= pd.cross(e);
  }
  for (int i = 0; i < model.nbodies; ++i) {
    auto& body = d.bodies[at(i)];
    if (i > 0) {
      const auto& parent = d.bodies[at(model.parents[at(i)])];
      const int k = model.idx_v[at(i)];
      SE3 placement;  // in the parent body
      joint_transform(model, i, q[model.idx_q[at(i)]], placement);
      body.rotation.noalias() = parent.rotation * placement.rotation;
      body.position = parent.position + parent.rotation * placement.translation;
      const Vec3 axis = body.rotation * model.joint_axes[at(i)];
      Vec6 s;
      if (model.joint_types[at(i)] == JointType::Prismatic) {
        s << axis, Vec3::Zero();
      } else {
        s << body.position.cross(axis), axis;
      }
      d.S.col(k) = s;
      body.v = parent.v + s * v[k];
      body.a = parent.a + s * a[k] + motion_cross(body.v, s) * v[k];
      const Vec6 w = motion_cross(s, parent.v);
      d.w.col(k) = w;
      d.alpha.col(k) = motion_cross(s, parent.a);
      d.beta.col(k) = motion_cross(w, parent.v);
      d.gamma.col(k) = 2.0 * w;
    }
    if (!dynamics) continue;
    const Inertia& local = model.inertias[at(i)];
    const Inertia world{local.mass, body.rotation * local.lever + body.position,
                        body.rotation * local.rotational * body.rotation.transpose()};
    body.inertia = world.matrix();
    body.Ic = body.inertia;
    body.force.noalias() = body.inertia * body.a;
    body.force += force_cross(body.v, body.inertia * body.v);
    body.Bc = coriolis_matrix(body.inertia, body.v);
    body.Phic.setZero();
  }
}

void add_point_forces(const Model& model, DerivativeData& d, std::span<const PointForce> forces) {
  for (const PointForce& pf : forces) {
    const Vec3 p = frame_position(model, d, pf);
    auto& body = d.bodies[at(model.frames[at(pf.frame)].body)];
    subtract_point_force(p, pf.force, body.force, body.Phic);
  }
}

void backward_sweep(const Model& model, DerivativeData& d) {
  for (int i = model.nbodies - 1; i > 0; --i) {
    const auto& body = d.bodies[at(i)];
    auto& parent = d.bodies[at(model.parents[at(i)])];
    parent.Ic += body.Ic;
    parent.Bc += body.Bc;
    parent.force += body.force;
    parent.Phic += body.Phic;
  }
}

void add_acceleration(const Model& model, DerivativeData& d, const ConstVec& dv) {
  check_sizes(model, "ddq", dv.size(), model.nv);
  auto& base = d.bodies[0];
  base.delta << dv.head<3>() + base.position.cross(dv.segment<3>(3)), dv.segment<3>(3);
  for (int m = 3; m < 6; ++m) d.alpha.col(m) += motion_cross(d.S.col(m), base.delta);
  for (int i = 1; i < model.nbodies; ++i) {
    auto& body = d.bodies[at(i)];
    const auto& parent = d.bodies[at(model.parents[at(i)])];
    const int k = model.idx_v[at(i)];
    d.alpha.col(k) += motion_cross(d.S.col(k), parent.delta);
    body.delta = parent.delta + d.S.col(k) * dv[k];
  }
  for (int i = 0; i < model.nbodies; ++i) {
    auto& body = d.bodies[at(i)];
    body.a += body.delta;
    body.delta = body.inertia * body.delta;  // now the body's extra force
  }
  for (int i = model.nbodies - 1; i > 0; --i) {
    d.bodies[at(model.parents[at(i)])].delta += d.bodies[at(i)].delta;
  }
  for (auto& body : d.bodies) body.force += body.delta;
}

void add_point_forces_to_composites(const Model& model, DerivativeData& d,
                                    std::span<const PointForce> forces) {
  for (const PointForce& pf : forces) {
    const Vec3 p = frame_position(model, d, pf);
    for (int i = model.frames[at(pf.frame)].body; i >= 0; i = model.parents[at(i)]) {
      auto& body = d.bodies[at(i)];
      subtract_point_force(p, pf.force, body.force, body.Phic);
    }
  }
}

void mass_matrix(const Model& model, DerivativeData& d) {
  const Vec3& p0 = d.bodies[0].position;
  for (int i = 1; i < model.nbodies; ++i) {
    const int j = model.idx_v[at(i)];
    d.u.col(j).noalias() = d.bodies[at(i)].Ic * d.S.col(j);
  }
  // Base block and base-joint coupling: S_b^T Ic S_k for k on the body of the column.
  for (int k = 0; k < model.nv; ++k) {
    const int bk = d.dof_body[at(k)];
    const Vec6 mc = k < 6 ? Vec6(d.bodies[0].Ic * d.S.col(k)) : Vec6(d.u.col(k));
    d.M.col(k).head<6>() = base_project(p0, mc);
    if (k >= 6) d.M.row(k).head<6>() = d.M.col(k).head<6>().transpose();
    if (k < 6) continue;
    // Joint rows of the body and its descendants: u_j . S_k, mirrored.
    for (int i = bk; i <= model.subtree_last[at(bk)]; ++i) {
      const int j = model.idx_v[at(i)];
      d.M(j, k) = d.u.col(j).dot(d.S.col(k));
      d.M(k, j) = d.M(j, k);
    }
    d.M(k, k) += model.armature[k];
  }
}

void generalized_forces(const Model& model, const DerivativeData& d, VecX& tau) {
  tau.head<6>() = base_project(d.bodies[0].position, d.bodies[0].force);
  for (int i = 1; i < model.nbodies; ++i) {
    const int j = model.idx_v[at(i)];
    tau[j] = d.S.col(j).dot(d.bodies[at(i)].force);
  }
}

void rnea_partials(const Model& model, DerivativeData& d) {
  for (int i = 1; i < model.nbodies; ++i) {
    const auto& body = d.bodies[at(i)];
    const int j = model.idx_v[at(i)];
    d.u.col(j).noalias() = body.Ic * d.S.col(j);
    d.b.col(j).noalias() = body.Bc.transpose() * d.S.col(j);
    d.phi.col(j).noalias() = body.Phic.transpose() * d.S.col(j);
  }
  const Vec3& p0 = d.bodies[0].position;
  const Vec6& f0 = d.bodies[0].force;
  for (int k = 0; k < model.nv; ++k) {
    const int bk = d.dof_body[at(k)];
    const auto& body = d.bodies[at(bk)];
    const Vec6 s = d.S.col(k);
    const Vec6 x = d.beta.col(k) - d.alpha.col(k);
    const Vec6 wk = d.w.col(k);
    const Vec6 gk = d.gamma.col(k);
    // G = dF_bk/dq_k and H = dF_bk/dv_k: the derivatives of the dof's subtree force.
    Vec6 g = force_cross(s, body.force);
    g.noalias() += body.Ic * x;
    g.noalias() -= body.Bc * wk;
    g.noalias() += body.Phic * s.tail<3>();
    Vec6 h;
    h.noalias() = body.Bc * s;
    h.noalias() -= body.Ic * gk;
    // Base rows.
    d.dtau_dq.col(k).head<6>() = base_project(p0, g);
    if (k < 3) d.dtau_dq.col(k).segment<3>(3) -= Vec3::Unit(k).cross(f0.head<3>());
    d.dtau_dv.col(k).head<6>() = base_project(p0, h);
    // Joint rows of strict ancestors of the dof's body: S_j . G, S_j . H.
    if (bk > 0) {
      for (int i = model.parents[at(bk)]; i > 0; i = model.parents[at(i)]) {
        const int j = model.idx_v[at(i)];
        d.dtau_dq(j, k) = d.S.col(j).dot(g);
        d.dtau_dv(j, k) = d.S.col(j).dot(h);
      }
    }
    // Joint rows of the dof's body and its descendants.
    for (int i = bk > 0 ? bk : 1; i <= model.subtree_last[at(bk)]; ++i) {
      const int j = model.idx_v[at(i)];
      d.dtau_dq(j, k) = d.u.col(j).dot(x) - d.b.col(j).dot(wk) + d.phi.col(j).dot(s.tail<3>());
      d.dtau_dv(j, k) = d.b.col(j).dot(s) - d.u.col(j).dot(gk);
    }
  }
}

PointState point_state(const Model& model, const DerivativeData& d, FrameIndex frame_index,
                       const Vec3& gravity) {
  const Frame& frame = model.frames[at(frame_index)];
  const auto& body = d.bodies[at(frame.body)];
  PointState out;
  out.position = body.rotation * frame.placement.translation + body.position;
  out.velocity = point_velocity(body.v, out.position);
  out.acceleration =
      point_velocity(body.a, out.position) + Vec3(body.v.tail<3>()).cross(out.velocity) + gravity;
  return out;
}

}  // namespace detail

DerivativeData::DerivativeData(const Model& model, int max_contacts_in)
    : max_contacts(max_contacts_in) {
  ensure(max_contacts_in >= 0, "DerivativeData: max_contacts must be >= 0, got {}",
         max_contacts_in);
  const int nv = model.nv;
  const int nc = 3 * max_contacts;
  dtau_dq = MatX::Zero(nv, nv);
  dtau_dv = MatX::Zero(nv, nv);
  M = MatX::Zero(nv, nv);
  ddq = VecX::Zero(nv);
  ddq_dq = MatX::Zero(nv, nv);
  ddq_dv = MatX::Zero(nv, nv);
  ddq_dtau = MatX::Zero(nv, nv);
  lambda = VecX::Zero(nc);
  lambda_dq = MatX::Zero(nc, nv);
  lambda_dv = MatX::Zero(nc, nv);
  lambda_dtau = MatX::Zero(nc, nv);
  v_plus = VecX::Zero(nv);
  v_plus_dq = MatX::Zero(nv, nv);
  v_plus_dv = MatX::Zero(nv, nv);
  bodies.resize(at(model.nbodies));
  S = Mat6X::Zero(6, nv);
  alpha = Mat6X::Zero(6, nv);
  w = Mat6X::Zero(6, nv);
  beta = Mat6X::Zero(6, nv);
  gamma = Mat6X::Zero(6, nv);
  u = Mat6X::Zero(6, nv);
  b = Mat6X::Zero(6, nv);
  phi = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, nv);
  Jc = MatX::Zero(nc, nv);
  dvc_dq = MatX::Zero(nc, nv);
  dac_dq = MatX::Zero(nc, nv);
  dac_dv = MatX::Zero(nc, nv);
  Cq = MatX::Zero(nc, nv);
  Cv = MatX::Zero(nc, nv);
  L = MatX::Zero(nv, nv);
  U = MatX::Zero(nv, nv);
  D = VecX::Zero(nv);
  dof_ancestors.resize(at(nv));
  dof_subtree_end.assign(at(nv), nv);
  for (int k = 0; k < nv; ++k) {
    for (int i = model.dof_parents[at(k)]; i >= 0; i = model.dof_parents[at(i)])
      dof_ancestors[at(k)].push_back(i);
  }
  Minv = MatX::Zero(nv, nv);
  Y = MatX::Zero(nv, nc);
  Lambda = MatX::Zero(nc, nc);
  Q = MatX::Zero(nv, nc);
  P = MatX::Zero(nv, nv);
  point_forces.reserve(at(max_contacts));
  scratch_v = VecX::Zero(nv);
  scratch_a = VecX::Zero(nv);
  rhs = VecX::Zero(nc);
  dof_body.assign(at(nv), 0);
  dof_branch.assign(at(nv), -1);
  for (int i = 1; i < model.nbodies; ++i) {
    dof_body[at(model.idx_v[at(i)])] = i;
    if (model.parents[at(i)] != 0) continue;
    // Bodies are depth-first with one dof each, so a subtree is a contiguous dof range.
    const int last = model.subtree_last[at(i)];
    const Branch branch{model.idx_v[at(i)], model.idx_v[at(last)] + 1};
    ensure(branch.end - branch.first == last - i + 1,
           "DerivativeData: model '{}' has a subtree whose dofs are not contiguous", model.name);
    for (int k = branch.first; k < branch.end; ++k)
      dof_branch[at(k)] = static_cast<int>(branches.size());
    branches.push_back(branch);
  }
  contact_branch.reserve(at(max_contacts));
  for (int i = 1; i < model.nbodies; ++i) {
    dof_subtree_end[at(model.idx_v[at(i)])] = model.idx_v[at(model.subtree_last[at(i)])] + 1;
  }
}

void rnea_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                      const ConstVec& v, const ConstVec& a,
                      std::span<const PointForce> external_forces) {
  rnea_derivatives(model, deriv, q, v, a, external_forces, model.gravity);
}

void rnea_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                      const ConstVec& v, const ConstVec& a,
                      std::span<const PointForce> external_forces, const Vec3& gravity) {
  detail::forward_sweep(model, deriv, q, v, a, gravity, true);
  detail::add_point_forces(model, deriv, external_forces);
  detail::backward_sweep(model, deriv);
  detail::mass_matrix(model, deriv);
  detail::rnea_partials(model, deriv);
}

void kinematics_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                            const ConstVec& v, const ConstVec& a) {
  detail::forward_sweep(model, deriv, q, v, a, model.gravity, false);
}

void frame_point_derivatives(const Model& model, const DerivativeData& d, FrameIndex frame_index,
                             Eigen::Ref<MatX> J, Eigen::Ref<MatX> dv_dq, Eigen::Ref<MatX> da_dq,
                             Eigen::Ref<MatX> da_dv) {
  ensure(frame_index >= 0 && frame_index < static_cast<FrameIndex>(model.frames.size()),
         "frame_point_derivatives: frame index {} out of range (model '{}' has {} frames)",
         frame_index, model.name, model.frames.size());
  for (const auto* m : {&J, &dv_dq, &da_dq, &da_dv}) {
    ensure(m->rows() == 3 && m->cols() == model.nv,
           "frame_point_derivatives: output is {}x{}, expected 3x{}", m->rows(), m->cols(),
           model.nv);
  }
  const Frame& frame = model.frames[at(frame_index)];
  const auto& body = d.bodies[at(frame.body)];
  const Vec3 p = body.rotation * frame.placement.translation + body.position;
  const Vec3 omega = body.v.tail<3>();
  const Vec3 vp = point_velocity(body.v, p);
  // Classical acceleration with the fictitious gravity of the sweep still in (a_c - g).
  const Vec3 ac_minus_g = point_velocity(body.a, p) + omega.cross(vp);
  J.setZero();
  dv_dq.setZero();
  da_dq.setZero();
  da_dv.setZero();
  const auto column = [&](int k) {
    const Vec6 s = d.S.col(k);
    const Vec6 wk = d.w.col(k);
    const Vec3 s_ang = s.tail<3>();
    const Vec3 s_p = point_velocity(s, p);
    const Vec3 w_p = point_velocity(wk, p);
    J.col(k) = s_p;
    dv_dq.col(k) = s_ang.cross(vp) - w_p;
    const Vec6 da_body = d.alpha.col(k) + motion_cross(wk, body.v) - d.beta.col(k);
    da_dq.col(k) = s_ang.cross(ac_minus_g) - point_velocity(da_body, p) -
                   Vec3(wk.tail<3>()).cross(vp) - omega.cross(w_p);
    da_dv.col(k) = point_velocity(motion_cross(s, body.v) - d.gamma.col(k), p) + s_ang.cross(vp) +
                   omega.cross(s_p);
  };
  // Base translations move the point one-to-one and change no velocity or acceleration.
  J.leftCols<3>().setIdentity();
  for (int k = 3; k < 6; ++k) column(k);
  for (int i = frame.body; i > 0; i = model.parents[at(i)]) column(model.idx_v[at(i)]);
}

}  // namespace mato::model
