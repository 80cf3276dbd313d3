#pragma once
#include <cmath>

#include "mato/model/contact_dynamics.hpp"
#include "mato/model/impl/cholesky.hxx"
#include "mato/model/impl/crba.hxx"
#include "mato/model/impl/jacobian.hxx"
#include "mato/model/impl/rnea.hxx"

namespace mato::model {

namespace detail {

template <typename S>
void check_contacts(const ModelTpl<S>& model, const DataTpl<S>& data,
                    std::span<const FrameIndex> contacts, const char* algorithm) {
  ensure(static_cast<int>(contacts.size()) <= data.max_contacts,
         "{}: {} contacts, but Data was built for at most {} (DataTpl(model, max_contacts))",
         algorithm, contacts.size(), data.max_contacts);
  for (const FrameIndex f : contacts) {
    ensure(f >= 0 && f < static_cast<FrameIndex>(model.frames.size()),
           "{}: contact frame index {} out of range (model '{}' has {} frames)", algorithm, f,
           model.name, model.frames.size());
  }
}

// Stacked point Jacobians of the contacts into data.Jc, and Y = L^-T Jc^T (needs data.oMi and
// the factorisation), and the Schur complement Jc M^-1 Jc^T = Y^T D^-1 Y (lower triangle).
template <typename S>
void contact_schur_complement(const ModelTpl<S>& model, DataTpl<S>& data,
                              std::span<const FrameIndex> contacts) {
  const int n = 3 * static_cast<int>(contacts.size());
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const FrameTpl<S>& frame = model.frames[contacts[k]];
    const Vec3T<S> p = data.oMi[frame.body].act(frame.placement.translation);
    point_jacobian_rows(model, data, frame.body, p, 3,
                        data.Jc.middleRows(3 * static_cast<Eigen::Index>(k), 3));
  }
  for (int c = 0; c < n; ++c) {
    data.Y.col(c) = data.Jc.row(c).transpose();
    cholesky_solve_lt(model, data, data.Y.col(c));
  }
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b <= a; ++b) {
      S sum = S(0);
      for (int k = 0; k < model.nv; ++k) sum += data.Y(k, a) * data.Dinv[k] * data.Y(k, b);
      data.schur(a, b) = sum;
    }
  }
}

// In-place dense Cholesky of the leading n x n lower triangle of data.schur (+ regularisation
// on the diagonal), then solves for data.lambda_c from data.gamma.
template <typename S>
void solve_schur(const ModelTpl<S>& model, DataTpl<S>& data, int n, double regularization,
                 const char* algorithm) {
  using std::sqrt;
  MatXT<S>& A = data.schur;
  S scale = S(0);
  for (int j = 0; j < n; ++j) {
    A(j, j) += S(regularization);
    if (A(j, j) > scale) scale = A(j, j);
  }
  for (int j = 0; j < n; ++j) {
    S d = A(j, j);
    for (int k = 0; k < j; ++k) d -= A(j, k) * A(j, k);
    if (!(d > S(1e-12) * scale)) {
      fail(
          "{} (model '{}'): the contact Jacobian is rank deficient (pivot {} at contact {}, "
          "axis {}), e.g. a straight leg or duplicated contacts; pass a positive regularization",
          algorithm, model.name, value_of(d), j / 3, j % 3);
    }
    A(j, j) = sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      S s = A(i, j);
      for (int k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s / A(j, j);
    }
  }
  auto x = data.lambda_c.head(n);
  x = data.gamma.head(n);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < i; ++k) x[i] -= A(i, k) * x[k];
    x[i] /= A(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {
    for (int k = i + 1; k < n; ++k) x[i] -= A(k, i) * x[k];
    x[i] /= A(i, i);
  }
}

}  // namespace detail

template <typename S>
const VecXT<S>& contact_dynamics(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v,
                                 const ConstVecRef<S>& tau, std::span<const FrameIndex> contacts,
                                 const ContactOptions& options,
                                 std::span<const Vec3T<Scalar<S>>> anchors) {
  check_sizes(model, "tau", tau.size(), model.nv);
  detail::check_contacts(model, data, contacts, "contact_dynamics");
  const bool use_anchors = options.baumgarte_position != 0.0;
  ensure(!use_anchors || anchors.size() == contacts.size(),
         "contact_dynamics: baumgarte_position needs one anchor per contact ({} anchors, {} "
         "contacts)",
         anchors.size(), contacts.size());
  const int nc = static_cast<int>(contacts.size());
  const int n = 3 * nc;
  data.num_contacts = nc;

  crba(model, data, q);
  nonlinear_effects(model, data, q, v);  // also the bias accelerations data.v, data.a_gf
  cholesky_decompose(model, data);
  detail::contact_schur_complement(model, data, contacts);

  // gamma = -dJ/dt v - kd J v - kp (p - anchor). data.a_gf holds the accelerations at
  // dv/dt = 0 with gravity folded in; the frame's classical acceleration is that plus g.
  for (int k = 0; k < nc; ++k) {
    const FrameTpl<S>& frame = model.frames[contacts[k]];
    const MotionT<S> vel = frame.placement.act_inv(data.v[frame.body]);
    const MotionT<S> acc = frame.placement.act_inv(data.a_gf[frame.body]);
    const Mat3T<S>& rb = data.oMi[frame.body].rotation;
    const Mat3T<S> rotation = rb * frame.placement.rotation;
    Vec3T<S> rhs = -(rotation * (acc.linear + vel.angular.cross(vel.linear)) + model.gravity);
    if (options.baumgarte_velocity != 0.0)
      rhs -= S(options.baumgarte_velocity) * (rotation * vel.linear);
    if (use_anchors) {
      const Vec3T<S> p = data.oMi[frame.body].act(frame.placement.translation);
      rhs -= S(options.baumgarte_position) * (p - anchors[k]);
    }
    data.gamma.template segment<3>(3 * k) = rhs;
  }

  // z = L^-T (tau - h); gamma -= Jc M^-1 (tau - h) = Y^T D^-1 z.
  auto& z = data.scratch_nv;
  z = tau - data.nle;
  cholesky_solve_lt(model, data, z);
  for (int c = 0; c < n; ++c) {
    S sum = S(0);
    for (int k = 0; k < model.nv; ++k) sum += data.Y(k, c) * data.Dinv[k] * z[k];
    data.gamma[c] -= sum;
  }
  detail::solve_schur(model, data, n, options.regularization, "contact_dynamics");

  // ddq = L^-1 D^-1 (z + Y lambda).
  data.ddq = z;
  for (int c = 0; c < n; ++c) data.ddq += data.Y.col(c) * data.lambda_c[c];
  data.ddq.array() *= data.Dinv.array();
  cholesky_solve_l(model, data, data.ddq);
  return data.ddq;
}

template <typename S>
const VecXT<S>& impulse_dynamics(const ModelTpl<S>& model, DataTpl<S>& data,
                                 const ConstVecRef<S>& q, const ConstVecRef<S>& v_minus,
                                 std::span<const FrameIndex> contacts, double restitution,
                                 double regularization) {
  check_sizes(model, "v_minus", v_minus.size(), model.nv);
  detail::check_contacts(model, data, contacts, "impulse_dynamics");
  const int nc = static_cast<int>(contacts.size());
  const int n = 3 * nc;
  data.num_contacts = nc;

  crba(model, data, q);
  cholesky_decompose(model, data);
  detail::contact_schur_complement(model, data, contacts);
  // Jc Minv Jc^T Lambda = -(1 + e) Jc v_minus.
  data.gamma.head(n).noalias() = data.Jc.topRows(n) * v_minus;
  data.gamma.head(n) *= S(-(1.0 + restitution));
  detail::solve_schur(model, data, n, regularization, "impulse_dynamics");

  // v_plus = v_minus + M^-1 Jc^T Lambda = v_minus + L^-1 D^-1 Y Lambda.
  auto& dv = data.scratch_nv;
  dv.setZero();
  for (int c = 0; c < n; ++c) dv += data.Y.col(c) * data.lambda_c[c];
  dv.array() *= data.Dinv.array();
  cholesky_solve_l(model, data, dv);
  data.dq_after = v_minus + dv;
  return data.dq_after;
}

}  // namespace mato::model
