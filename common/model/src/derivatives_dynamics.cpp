// Forward, contact-constrained and impulse dynamics with their derivatives, from one sweep and
// one factorisation (see derivatives.hpp):
//   K = [M J^T; J 0],  K^-1 = [P Q; Q^T -Lambda],  Lambda = (J M^-1 J^T + reg)^-1,
//   Y = M^-1 J^T, Q = Y Lambda, P = M^-1 - Q Y^T.
// Contact dynamics: M ddq + b - J^T lambda = tau, C = a_c(q, v, ddq) + kd v_c + kp (p - anchor) =
// 0:
//   lambda = Lambda (-C(ddq = 0) - J M^-1 (tau - b)),  ddq = M^-1 (tau - b) + Y lambda,
//   ddq_x = -P R_x - Q C_x,  lambda_x = Q^T R_x - Lambda C_x  (x = q, v),
//   ddq_tau = P,  lambda_tau = -Q^T,
// with R_x = d rnea(q, v, ddq, lambda)/dx and C_x the derivative of C at fixed ddq.
// Impulse dynamics: M (v+ - v-) - J^T Lambda_i = 0, J (v+ + e v-) = 0:
//   Lambda_i = -(1 + e) Lambda J v-,  v+ = v- + Y Lambda_i,
//   v+_q = -P R_q - Q C_q  (R = rnea(q, 0, v+ - v-, Lambda_i) without gravity, C = J (v+ + e v-)),
//   Lambda_i,q = Q^T R_q - Lambda C_q,  v+_v = I - (1 + e) Q J,  Lambda_i,v = -(1 + e) Lambda J.
#include <cmath>

#include "derivatives_sweep.hpp"
#include "mato/model/derivatives.hpp"

namespace mato::model {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

void check_contacts(const Model& model, const DerivativeData& d,
                    std::span<const FrameIndex> contacts, const char* algorithm) {
  ensure(static_cast<int>(contacts.size()) <= d.max_contacts,
         "{}: {} contacts, but DerivativeData was built for at most {}", algorithm, contacts.size(),
         d.max_contacts);
  for (const FrameIndex f : contacts) {
    ensure(f >= 0 && f < static_cast<FrameIndex>(model.frames.size()),
           "{}: contact frame index {} out of range (model '{}' has {} frames)", algorithm, f,
           model.name, model.frames.size());
  }
}

// Rows of J for the contacts (point Jacobians from the sweep's motion axes) and the branch
// each contact is on.
void contact_jacobian(const Model& model, DerivativeData& d, std::span<const FrameIndex> contacts) {
  d.contact_branch.clear();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Frame& frame = model.frames[at(contacts[c])];
    const auto& body = d.bodies[at(frame.body)];
    const Vec3 p = body.rotation * frame.placement.translation + body.position;
    auto J = d.Jc.middleRows(3 * static_cast<Eigen::Index>(c), 3);
    J.setZero();
    J.leftCols<3>().setIdentity();
    const auto column = [&](int k) {
      J.col(k) = d.S.col(k).head<3>() + Vec3(d.S.col(k).tail<3>()).cross(p);
    };
    for (int k = 3; k < 6; ++k) column(k);
    for (int i = frame.body; i > 0; i = model.parents[at(i)]) column(model.idx_v[at(i)]);
    d.contact_branch.push_back(frame.body == 0 ? -1
                                               : d.dof_branch[at(model.idx_v[at(frame.body)])]);
  }
}

// Every contact point derivative (after the final sweep) into Jc, dvc_dq, dac_dq, dac_dv.
void contact_point_derivatives(const Model& model, DerivativeData& d,
                               std::span<const FrameIndex> contacts) {
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Eigen::Index r = 3 * static_cast<Eigen::Index>(c);
    frame_point_derivatives(model, d, contacts[c], d.Jc.middleRows(r, 3), d.dvc_dq.middleRows(r, 3),
                            d.dac_dq.middleRows(r, 3), d.dac_dv.middleRows(r, 3));
  }
}

// M = L^T D L, Featherstone's tree-sparse factorisation (L unit lower triangular, nonzero only
// between a dof and its ancestors). Then U = L^-1 has the same sparsity, and
// M^-1(a, b) = sum over the common ancestors c of a and b of U(a, c) U(b, c) / D(c).
void invert_mass_matrix(const Model& model, DerivativeData& d) {
  const std::vector<int>& parent = model.dof_parents;
  const int nv = model.nv;
  MatX& H = d.L;
  for (int k = 0; k < nv; ++k) {
    H(k, k) = d.M(k, k);
    for (const int i : d.dof_ancestors[at(k)]) H(k, i) = d.M(k, i);
  }
  for (int k = nv - 1; k >= 0; --k) {
    ensure(H(k, k) > 0.0, "model '{}': mass matrix is not positive definite (pivot {} at dof {})",
           model.name, H(k, k), k);
    for (int i = parent[at(k)]; i >= 0; i = parent[at(i)]) {
      const double ratio = H(k, i) / H(k, k);
      for (int j = i; j >= 0; j = parent[at(j)]) H(i, j) -= ratio * H(k, j);
      H(k, i) = ratio;
    }
    d.D[k] = 1.0 / H(k, k);  // D^-1
  }
  // U = L^-1 row by row (ancestors come first): U(k, :) = e_k - sum_j L(k, j) U(j, :).
  for (int k = 0; k < nv; ++k) {
    const auto& ancestors = d.dof_ancestors[at(k)];
    for (const int i : ancestors) d.U(k, i) = 0.0;
    d.U(k, k) = 1.0;
    for (const int j : ancestors) {
      const double l = H(k, j);
      d.U(k, j) -= l;
      for (const int i : d.dof_ancestors[at(j)]) d.U(k, i) -= l * d.U(j, i);
    }
  }
  for (int a = 0; a < nv; ++a) {
    for (int b = 0; b <= a; ++b) {
      // Common ancestors-or-self of a and b: those of b whose subtree contains a.
      double sum = 0.0;
      if (a < d.dof_subtree_end[at(b)]) sum += d.U(a, b) * d.D[b];
      for (const int c : d.dof_ancestors[at(b)]) {
        if (a < d.dof_subtree_end[at(c)]) sum += d.U(a, c) * d.U(b, c) * d.D[c];
      }
      d.Minv(a, b) = sum;
      d.Minv(b, a) = sum;
    }
  }
}

// A <- A^-1 for the symmetric positive definite leading n x n block of A (dense Cholesky).
// Returns false when a pivot falls below 1e-12 of the largest diagonal entry, the test of
// contact_dynamics for rank-deficient contacts.
bool invert_spd(Eigen::Block<MatX> A, int n) {
  const double scale = A.diagonal().maxCoeff();
  // A = G G^T (G lower, in place).
  for (int j = 0; j < n; ++j) {
    double pivot = A(j, j);
    for (int k = 0; k < j; ++k) pivot -= A(j, k) * A(j, k);
    if (!(pivot > 1e-12 * scale)) return false;
    A(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < n; ++i) {
      double s = A(i, j);
      for (int k = 0; k < j; ++k) s -= A(i, k) * A(j, k);
      A(i, j) = s / A(j, j);
    }
  }
  // G <- G^-1 (lower), then A^-1 = G^-T G^-1.
  for (int j = 0; j < n; ++j) {
    A(j, j) = 1.0 / A(j, j);
    for (int i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (int k = j; k < i; ++k) s -= A(i, k) * A(k, j);
      A(i, j) = s / A(i, i);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j; i < n; ++i) {
      double s = 0.0;
      for (int k = i; k < n; ++k) s += A(k, i) * A(k, j);
      A(j, i) = s;  // upper triangle first: the lower one still holds G^-1
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = j + 1; i < n; ++i) A(i, j) = A(j, i);
  }
  return true;
}

// Y, Lambda, Q, P for the first n rows of deriv.Jc (needs deriv.Minv). Contact c's rows of
// J are nonzero only in the base columns and those of its branch.
void kkt_blocks(const Model& model, DerivativeData& d, int n, double regularization,
                const char* algorithm) {
  if (n == 0) {
    d.P = d.Minv;
    return;
  }
  const int nc = n / 3;
  auto Y = d.Y.leftCols(n);
  auto schur = d.Lambda.topLeftCorner(n, n);
  for (int c = 0; c < nc; ++c) {
    auto y = Y.middleCols(3 * c, 3);
    y.noalias() = d.Minv.leftCols<6>().lazyProduct(d.Jc.block(3 * c, 0, 3, 6).transpose());
    const int b = d.contact_branch[at(c)];
    if (b < 0) continue;
    const auto& br = d.branches[at(b)];
    const int len = br.end - br.first;
    y.noalias() += d.Minv.middleCols(br.first, len)
                       .lazyProduct(d.Jc.block(3 * c, br.first, 3, len).transpose());
  }
  for (int c = 0; c < nc; ++c) {
    auto rows = schur.middleRows(3 * c, 3);
    rows.noalias() = d.Jc.block(3 * c, 0, 3, 6).lazyProduct(Y.topRows<6>());
    const int b = d.contact_branch[at(c)];
    if (b < 0) continue;
    const auto& br = d.branches[at(b)];
    const int len = br.end - br.first;
    rows.noalias() += d.Jc.block(3 * c, br.first, 3, len).lazyProduct(Y.middleRows(br.first, len));
  }
  schur.diagonal().array() += regularization;
  ensure(invert_spd(d.Lambda.topLeftCorner(n, n), n),
         "{} (model '{}'): the contact Jacobian is rank deficient (J M^-1 J^T is singular), e.g. "
         "a straight leg or duplicated contacts; pass a positive regularization",
         algorithm, model.name);
  auto Q = d.Q.leftCols(n);
  Q.noalias() = Y * schur;
  d.P = d.Minv;
  d.P.noalias() -= Q * Y.transpose();
}

// [ddq_x; lambda_x] = [-P -Q; Q^T -Lambda] [R_x; C_x] (after kkt_blocks), block by block into
// the outputs: no assembled KKT matrix, no copies of the right-hand side.
void kkt_apply(DerivativeData& d, int n, const MatX& Rx, const Eigen::Ref<const MatX>& Cx,
               MatX& ddq_x, Eigen::Ref<MatX> lambda_x) {
  ddq_x.noalias() = -d.P * Rx;
  if (n == 0) return;
  const auto Q = d.Q.leftCols(n);
  ddq_x.noalias() -= Q * Cx.topRows(n);
  lambda_x.topRows(n).noalias() = Q.transpose() * Rx;
  lambda_x.topRows(n).noalias() -= d.Lambda.topLeftCorner(n, n) * Cx.topRows(n);
}

void set_point_forces(DerivativeData& d, std::span<const FrameIndex> contacts) {
  d.point_forces.clear();
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    d.point_forces.push_back({contacts[c], d.lambda.segment<3>(3 * static_cast<Eigen::Index>(c))});
  }
}

// Contact dynamics and its derivatives (no contacts: forward dynamics).
void constrained_dynamics_derivatives(const Model& model, DerivativeData& d, const ConstVec& q,
                                      const ConstVec& v, const ConstVec& tau,
                                      std::span<const FrameIndex> contacts,
                                      const ContactOptions& options, std::span<const Vec3> anchors,
                                      const char* algorithm) {
  check_contacts(model, d, contacts, algorithm);
  check_sizes(model, "tau", tau.size(), model.nv);
  const bool use_anchors = options.baumgarte_position != 0.0;
  ensure(!use_anchors || anchors.size() == contacts.size(),
         "{}: baumgarte_position needs one anchor per contact ({} anchors, {} contacts)", algorithm,
         anchors.size(), contacts.size());
  const int nc = static_cast<int>(contacts.size());
  const int n = 3 * nc;
  d.num_contacts = nc;

  // Sweep at ddq = 0: M, the bias forces b = rnea(q, v, 0) and the contact bias C(ddq = 0).
  d.scratch_a.setZero();
  detail::forward_sweep(model, d, q, v, d.scratch_a, model.gravity, true);
  detail::backward_sweep(model, d);
  detail::mass_matrix(model, d);
  detail::generalized_forces(model, d, d.scratch_v);
  for (int c = 0; c < nc; ++c) {
    const auto point = detail::point_state(model, d, contacts[at(c)], model.gravity);
    Vec3 bias = point.acceleration + options.baumgarte_velocity * point.velocity;
    if (use_anchors) bias += options.baumgarte_position * (point.position - anchors[at(c)]);
    d.rhs.segment<3>(3 * c) = -bias;
  }
  contact_jacobian(model, d, contacts);
  invert_mass_matrix(model, d);
  kkt_blocks(model, d, n, options.regularization, algorithm);

  // Solve: ddq_free = M^-1 (tau - b), lambda = Lambda (rhs - J ddq_free), ddq = ddq_free + Y
  // lambda.
  d.scratch_v = tau - d.scratch_v;
  d.ddq.noalias() = d.Minv * d.scratch_v;
  if (n > 0) {
    d.rhs.head(n).noalias() -= d.Jc.topRows(n) * d.ddq;
    d.lambda.head(n).noalias() = d.Lambda.topLeftCorner(n, n) * d.rhs.head(n);
    d.ddq.noalias() += d.Y.leftCols(n) * d.lambda.head(n);
  }

  // The RNEA at (q, v, ddq, lambda) by adding ddq and the forces, then every derivative.
  detail::add_acceleration(model, d, d.ddq);
  set_point_forces(d, contacts);
  detail::add_point_forces_to_composites(model, d, d.point_forces);
  detail::rnea_partials(model, d);
  if (n > 0) {
    contact_point_derivatives(model, d, contacts);
    auto Cq = d.Cq.topRows(n);
    auto Cv = d.Cv.topRows(n);
    Cq = d.dac_dq.topRows(n) + options.baumgarte_velocity * d.dvc_dq.topRows(n);
    if (use_anchors) Cq += options.baumgarte_position * d.Jc.topRows(n);
    Cv = d.dac_dv.topRows(n) + options.baumgarte_velocity * d.Jc.topRows(n);
  }
  kkt_apply(d, n, d.dtau_dq, d.Cq, d.ddq_dq, d.lambda_dq);
  kkt_apply(d, n, d.dtau_dv, d.Cv, d.ddq_dv, d.lambda_dv);
  d.ddq_dtau = d.P;
  d.lambda_dtau.topRows(n) = -d.Q.leftCols(n).transpose();
}

}  // namespace

void forward_dynamics_derivatives(const Model& model, DerivativeData& d, const ConstVec& q,
                                  const ConstVec& v, const ConstVec& tau) {
  constrained_dynamics_derivatives(model, d, q, v, tau, {}, {}, {}, "forward_dynamics_derivatives");
}

void contact_dynamics_derivatives(const Model& model, DerivativeData& d, const ConstVec& q,
                                  const ConstVec& v, const ConstVec& tau,
                                  std::span<const FrameIndex> contacts,
                                  const ContactOptions& options, std::span<const Vec3> anchors) {
  constrained_dynamics_derivatives(model, d, q, v, tau, contacts, options, anchors,
                                   "contact_dynamics_derivatives");
}

void impulse_dynamics_derivatives(const Model& model, DerivativeData& d, const ConstVec& q,
                                  const ConstVec& v_minus, std::span<const FrameIndex> contacts,
                                  double restitution, double regularization) {
  const char* algorithm = "impulse_dynamics_derivatives";
  check_contacts(model, d, contacts, algorithm);
  check_sizes(model, "v_minus", v_minus.size(), model.nv);
  const int nc = static_cast<int>(contacts.size());
  const int n = 3 * nc;
  d.num_contacts = nc;

  // M and J at rest without gravity: the sweep is then rnea(q, 0, a, f) = M a - J^T f.
  d.scratch_v.setZero();
  d.scratch_a.setZero();
  detail::forward_sweep(model, d, q, d.scratch_v, d.scratch_a, Vec3::Zero(), true);
  detail::backward_sweep(model, d);
  detail::mass_matrix(model, d);
  contact_jacobian(model, d, contacts);
  invert_mass_matrix(model, d);
  kkt_blocks(model, d, n, regularization, algorithm);
  d.lambda.head(n).noalias() = d.Jc.topRows(n) * v_minus;
  d.rhs.head(n).noalias() =
      -(1.0 + restitution) * (d.Lambda.topLeftCorner(n, n) * d.lambda.head(n));
  d.lambda.head(n) = d.rhs.head(n);
  d.v_plus = v_minus;
  d.v_plus.noalias() += d.Y.leftCols(n) * d.lambda.head(n);

  // R(q) = M(q) (v+ - v-) - J(q)^T Lambda_i and its q derivative.
  d.scratch_a = d.v_plus - v_minus;
  detail::add_acceleration(model, d, d.scratch_a);
  set_point_forces(d, contacts);
  detail::add_point_forces_to_composites(model, d, d.point_forces);
  detail::rnea_partials(model, d);
  // C(q) = J(q) (v+ + e v-): the contact point velocities at that velocity.
  d.scratch_v = d.v_plus + restitution * v_minus;
  d.scratch_a.setZero();
  kinematics_derivatives(model, d, q, d.scratch_v, d.scratch_a);
  contact_point_derivatives(model, d, contacts);
  kkt_apply(d, n, d.dtau_dq, d.dvc_dq, d.v_plus_dq, d.lambda_dq);
  const auto Q = d.Q.leftCols(n);
  const auto J = d.Jc.topRows(n);
  d.v_plus_dv.setIdentity();
  d.v_plus_dv.noalias() -= (1.0 + restitution) * (Q * J);
  d.lambda_dv.topRows(n).noalias() = -(1.0 + restitution) * (d.Lambda.topLeftCorner(n, n) * J);
  d.lambda_dtau.topRows(n).setZero();
}

}  // namespace mato::model
