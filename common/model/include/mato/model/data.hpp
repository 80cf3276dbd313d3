#pragma once
// Workspace of the algorithms for one Model: every buffer is sized here, once, so that the
// algorithms never allocate. One Data per thread; a Data is only valid with the Model it was
// built from. Body-indexed quantities are in the body's own (local) frame unless named o*.
#include <vector>

#include "mato/model/model.hpp"

namespace mato::model {

template <typename S> struct DataTpl {
  // max_contacts: the largest number of point contacts the contact and impulse dynamics
  // will be asked to handle with this workspace.
  explicit DataTpl(const ModelTpl<S>& model, int max_contacts = 8);

  // Kinematics (forward_kinematics, rnea, crba, ...).
  std::vector<SE3T<S>> liMi;      // body in parent body frame
  std::vector<SE3T<S>> oMi;       // body in world frame
  std::vector<SE3T<S>> oMf;       // frames in world (update_frame_placements)
  std::vector<MotionT<S>> v;      // body twist, local
  std::vector<MotionT<S>> a;      // body spatial acceleration, local (forward_kinematics)
  std::vector<MotionT<S>> a_gf;   // a minus gravity, local (rnea: the fictitious-gravity trick)
  std::vector<ForceT<S>> f;       // body force, local (rnea: subtree totals after the pass)
  std::vector<InertiaT<S>> Ycrb;  // composite inertia of the subtree, local (crba, ccrba)

  // Centre of mass (center_of_mass, com_jacobian).
  S mass = S(0);
  Vec3T<S> com = Vec3T<S>::Zero();
  Vec3T<S> vcom = Vec3T<S>::Zero();
  std::vector<S> subtree_mass;
  std::vector<Vec3T<S>> subtree_moment;  // sum of m c over the subtree, world
  MatXT<S> Jcom;                         // 3 x nv

  // Jacobian scratch / output (frame_jacobian writes into a caller's matrix; this one is
  // used by the contact algorithms).
  MatXT<S> J;  // 6 x nv

  // Dynamics.
  VecXT<S> tau;  // rnea
  VecXT<S> nle;  // nonlinear_effects
  VecXT<S> g;    // gravity_terms
  MatXT<S> M;    // crba (full symmetric, armature included)
  VecXT<S> ddq;  // forward / contact dynamics

  // Centroidal quantities (centroidal_momentum_matrix, ...), [linear; angular] about the CoM.
  MatXT<S> Ag;                        // 6 x nv
  Vec6T<S> hg = Vec6T<S>::Zero();     // centroidal momentum
  Vec6T<S> dAg_v = Vec6T<S>::Zero();  // dA/dt v
  Mat3T<S> Icrb = Mat3T<S>::Zero();   // composite rigid-body inertia about the CoM, world

  // Tree-sparse factorisation M = L^T D L (cholesky_decompose); L unit lower triangular,
  // stored below the diagonal of L.
  MatXT<S> L;
  VecXT<S> D;
  VecXT<S> Dinv;
  VecXT<S> scratch_nv;

  // Contact and impulse dynamics. Only the leading 3 * num_contacts rows are meaningful.
  int max_contacts = 0;
  int num_contacts = 0;
  MatXT<S> Jc;        // 3 max_contacts x nv, stacked point Jacobians (world)
  MatXT<S> Y;         // nv x 3 max_contacts, L^-T Jc^T
  MatXT<S> schur;     // 3 max_contacts square, Jc M^-1 Jc^T (then its Cholesky factor)
  VecXT<S> gamma;     // contact acceleration right-hand side
  VecXT<S> lambda_c;  // contact forces (contact_dynamics) or impulses (impulse_dynamics), world
  VecXT<S> dq_after;  // impulse_dynamics: velocity after the impact

  // Contact forces / impulses of the last contact or impulse dynamics call: 3 per contact.
  auto contact_forces() const { return lambda_c.head(3 * num_contacts); }
};

using Data = DataTpl<double>;

template <typename S> DataTpl<S>::DataTpl(const ModelTpl<S>& model, int max_contacts_in) {
  const std::size_t nb = static_cast<std::size_t>(model.nbodies);
  const int nv = model.nv;
  liMi.assign(nb, SE3T<S>::Identity());
  oMi.assign(nb, SE3T<S>::Identity());
  oMf.assign(model.frames.size(), SE3T<S>::Identity());
  v.assign(nb, MotionT<S>::Zero());
  a.assign(nb, MotionT<S>::Zero());
  a_gf.assign(nb, MotionT<S>::Zero());
  f.assign(nb, ForceT<S>::Zero());
  Ycrb.assign(nb, InertiaT<S>::Zero());
  subtree_mass.assign(nb, S(0));
  subtree_moment.assign(nb, Vec3T<S>::Zero());
  Jcom = MatXT<S>::Zero(3, nv);
  J = MatXT<S>::Zero(6, nv);
  tau = VecXT<S>::Zero(nv);
  nle = VecXT<S>::Zero(nv);
  g = VecXT<S>::Zero(nv);
  M = MatXT<S>::Zero(nv, nv);
  ddq = VecXT<S>::Zero(nv);
  Ag = MatXT<S>::Zero(6, nv);
  L = MatXT<S>::Zero(nv, nv);
  D = VecXT<S>::Zero(nv);
  Dinv = VecXT<S>::Zero(nv);
  scratch_nv = VecXT<S>::Zero(nv);
  ensure(max_contacts_in >= 0, "Data: max_contacts must be >= 0, got {}", max_contacts_in);
  max_contacts = max_contacts_in;
  const int nc = 3 * max_contacts;
  Jc = MatXT<S>::Zero(nc, nv);
  Y = MatXT<S>::Zero(nv, nc);
  schur = MatXT<S>::Zero(nc, nc);
  gamma = VecXT<S>::Zero(nc);
  lambda_c = VecXT<S>::Zero(nc);
  dq_after = VecXT<S>::Zero(nv);
}

}  // namespace mato::model
