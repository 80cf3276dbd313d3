// Derivatives of forward, contact-constrained and impulse dynamics from the RNEA and contact
// point derivatives, through the KKT identity (see derivatives.hpp):
//   K = [M J^T; J 0],  K^-1 = [P Q; Q^T -Lambda],  Lambda = (J M^-1 J^T + reg)^-1,
//   Y = M^-1 J^T, Q = Y Lambda, P = M^-1 - Q Y^T.
// Contact dynamics: M ddq + b - J^T lambda = tau, a_c(q, v, ddq) + kd v_c + kp (p - anchor) = 0,
//   ddq_x = -P R_x - Q C_x,  lambda_x = Q^T R_x - Lambda C_x  (x = q, v),
//   ddq_tau = P,  lambda_tau = -Q^T,
// with R_x = d rnea(q, v, ddq, lambda)/dx and C_x the derivative of the constraint at fixed ddq.
// Impulse dynamics: M (v+ - v-) - J^T Lambda = 0, J (v+ + e v-) = 0,
//   v+_q = -P R_q - Q C_q  (R = rnea(q, 0, v+ - v-, Lambda) without gravity, C = J (v+ + e v-)),
//   Lambda_q = Q^T R_q - Lambda C_q,  v+_v = I - (1 + e) Q J,  Lambda_v = -(1 + e) Lambda J.
#include "mato/model/contact_dynamics.hpp"
#include "mato/model/derivatives.hpp"
#include "mato/model/forward_dynamics.hpp"

namespace mato::model {
namespace {

void check_contact_count(const DerivativeData& d, std::span<const FrameIndex> contacts,
                         const char* algorithm) {
  ensure(static_cast<int>(contacts.size()) <= d.max_contacts,
         "{}: {} contacts, but DerivativeData was built for at most {}", algorithm, contacts.size(),
         d.max_contacts);
}

// M^-1 from deriv.M.
void invert_mass_matrix(const Model& model, DerivativeData& d) {
  d.llt_M.compute(d.M);
  ensure(d.llt_M.info() == Eigen::Success, "model '{}': mass matrix is not positive definite",
         model.name);
  d.Minv.setIdentity();
  d.llt_M.solveInPlace(d.Minv);
}

// Y, Lambda, Q, P for the first n contact rows of deriv.Jc (needs deriv.Minv).
void kkt_blocks(const Model& model, DerivativeData& d, int n, double regularization,
                const char* algorithm) {
  const auto J = d.Jc.topRows(n);
  auto Y = d.Y.leftCols(n);
  Y.noalias() = d.Minv * J.transpose();
  auto schur = d.Lambda.topLeftCorner(n, n);
  schur.noalias() = J * Y;
  schur.diagonal().array() += regularization;
  d.llt_schur.compute(schur);
  ensure(d.llt_schur.info() == Eigen::Success,
         "{} (model '{}'): J M^-1 J^T is not positive definite (rank-deficient contacts, e.g. a "
         "straight leg); pass a positive regularization", algorithm, model.name);
  schur.setIdentity();
  d.llt_schur.solveInPlace(schur);  // now Lambda
  auto Q = d.Q.leftCols(n);
  Q.noalias() = Y * schur;
  d.P = d.Minv;
  d.P.noalias() -= Q * Y.transpose();
}

// x_dq / x_dv blocks from R_x (nv rows) and C_x (n rows).
void kkt_apply(DerivativeData& d, int n, const MatX& R, const MatX& C, MatX& top, MatX& bottom) {
  const auto Q = d.Q.leftCols(n);
  const auto Cn = C.topRows(n);
  top.noalias() = -d.P * R;
  top.noalias() -= Q * Cn;
  auto b = bottom.topRows(n);
  b.noalias() = Q.transpose() * R;
  b.noalias() -= d.Lambda.topLeftCorner(n, n) * Cn;
}

// Stacks the point derivatives of the contacts into deriv.Jc, dvc_dq, dac_dq, dac_dv.
void contact_point_derivatives(const Model& model, DerivativeData& d,
                               std::span<const FrameIndex> contacts) {
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const Eigen::Index r = 3 * static_cast<Eigen::Index>(c);
    frame_point_derivatives(model, d, contacts[c], d.Jc.middleRows(r, 3), d.dvc_dq.middleRows(r, 3),
                            d.dac_dq.middleRows(r, 3), d.dac_dv.middleRows(r, 3));
  }
}

}  // namespace

void forward_dynamics_derivatives(const Model& model, Data& data, DerivativeData& d,
                                  const ConstVec& q, const ConstVec& v, const ConstVec& tau) {
  d.ddq = forward_dynamics(model, data, q, v, tau);
  rnea_derivatives(model, d, q, v, d.ddq);
  invert_mass_matrix(model, d);
  d.ddq_dq.noalias() = -d.Minv * d.dtau_dq;
  d.ddq_dv.noalias() = -d.Minv * d.dtau_dv;
  d.ddq_dtau = d.Minv;
  d.num_contacts = 0;
}

void contact_dynamics_derivatives(const Model& model, Data& data, DerivativeData& d,
                                  const ConstVec& q, const ConstVec& v, const ConstVec& tau,
                                  std::span<const FrameIndex> contacts,
                                  const ContactOptions& options, std::span<const Vec3> anchors) {
  check_contact_count(d, contacts, "contact_dynamics_derivatives");
  const int nc = static_cast<int>(contacts.size());
  const int n = 3 * nc;
  d.ddq = contact_dynamics(model, data, q, v, tau, contacts, options, anchors);
  d.num_contacts = nc;
  d.lambda.head(n) = data.contact_forces();
  d.point_forces.clear();
  for (int c = 0; c < nc; ++c) {
    d.point_forces.push_back({contacts[static_cast<std::size_t>(c)], d.lambda.segment<3>(3 * c)});
  }
  rnea_derivatives(model, d, q, v, d.ddq, d.point_forces);
  contact_point_derivatives(model, d, contacts);
  // Constraint a_c + kd v_c + kp (p - anchor) = 0 at fixed ddq.
  auto Cq = d.Cq.topRows(n);
  auto Cv = d.Cv.topRows(n);
  Cq = d.dac_dq.topRows(n) + options.baumgarte_velocity * d.dvc_dq.topRows(n) +
       options.baumgarte_position * d.Jc.topRows(n);
  Cv = d.dac_dv.topRows(n) + options.baumgarte_velocity * d.Jc.topRows(n);
  invert_mass_matrix(model, d);
  kkt_blocks(model, d, n, options.regularization, "contact_dynamics_derivatives");
  kkt_apply(d, n, d.dtau_dq, d.Cq, d.ddq_dq, d.lambda_dq);
  kkt_apply(d, n, d.dtau_dv, d.Cv, d.ddq_dv, d.lambda_dv);
  d.ddq_dtau = d.P;
  d.lambda_dtau.topRows(n) = -d.Q.leftCols(n).transpose();
}

void impulse_dynamics_derivatives(const Model& model, Data& data, DerivativeData& d,
                                  const ConstVec& q, const ConstVec& v_minus,
                                  std::span<const FrameIndex> contacts, double restitution,
                                  double regularization) {
  check_contact_count(d, contacts, "impulse_dynamics_derivatives");
  const int nc = static_cast<int>(contacts.size());
  const int n = 3 * nc;
  d.v_plus = impulse_dynamics(model, data, q, v_minus, contacts, restitution, regularization);
  d.num_contacts = nc;
  d.lambda.head(n) = data.contact_forces();
  d.point_forces.clear();
  for (int c = 0; c < nc; ++c) {
    d.point_forces.push_back({contacts[static_cast<std::size_t>(c)], d.lambda.segment<3>(3 * c)});
  }
  // R(q) = M(q) (v+ - v-) - J(q)^T Lambda: the RNEA at zero velocity and gravity.
  d.scratch_v.setZero();
  d.scratch_a = d.v_plus - v_minus;
  rnea_derivatives(model, d, q, d.scratch_v, d.scratch_a, d.point_forces, Vec3::Zero());
  // C(q) = J(q) (v+ + e v-): the contact point velocities at that velocity.
  d.scratch_v = d.v_plus + restitution * v_minus;
  d.scratch_a.setZero();
  kinematics_derivatives(model, d, q, d.scratch_v, d.scratch_a);
  contact_point_derivatives(model, d, contacts);
  invert_mass_matrix(model, d);
  kkt_blocks(model, d, n, regularization, "impulse_dynamics_derivatives");
  kkt_apply(d, n, d.dtau_dq, d.dvc_dq, d.v_plus_dq, d.lambda_dq);
  const auto Q = d.Q.leftCols(n);
  const auto J = d.Jc.topRows(n);
  d.v_plus_dv.setIdentity();
  d.v_plus_dv.noalias() -= (1.0 + restitution) * (Q * J);
  d.lambda_dv.topRows(n).noalias() = -(1.0 + restitution) * (d.Lambda.topLeftCorner(n, n) * J);
  d.lambda_dtau.topRows(n).setZero();
}

}  // namespace mato::model
