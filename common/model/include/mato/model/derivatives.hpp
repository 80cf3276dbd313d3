#pragma once
// Analytic derivatives of the dynamics, as DDP and the MPC need them (double only).
//
// Tangent-space convention. Every "d/dq" is taken on the configuration manifold: column i of
// df/dq is d/d(delta_i) f(integrate(q, delta, 1)) at delta = 0 (configuration.hpp: the base
// moves by p + delta_lin and exp(delta_ang) R, the joints by + delta_j), so it has nv columns.
// d/dv and d/da are ordinary derivatives with respect to v and a = dv/dt (world-frame base
// convention of model.hpp). Generalised forces tau are full nv vectors (the first six act on
// the base: zero for a free robot), as in forward_dynamics and contact_dynamics.
//
// Method: the RNEA derivatives follow Carpentier & Mansard, "Analytical derivatives of rigid
// body dynamics algorithms" (RSS 2018): one world-frame forward sweep, composite inertias
// Ic, composite Coriolis matrices Bc and composite forces F in a backward sweep, then every
// entry of dtau/dq and dtau/dv is a few dot products (O(nv * depth)). The dynamics derivatives
// come from the KKT identity: with K = [M J^T; J 0] and R = rnea(q, v, ddq, lambda),
//   [d ddq; -d lambda] = K^-1 [d tau - dR; -d C],
// where C, the contact constraint at fixed ddq, is the classical acceleration of the contact
// points plus the Baumgarte terms. The *_dynamics_derivatives functions also evaluate the
// dynamics themselves (same equations and results as forward_dynamics, contact_dynamics and
// impulse_dynamics), sharing one sweep and one factorisation with the derivatives.
#include <span>
#include <vector>

#include "mato/model/contact_dynamics.hpp"
#include "mato/model/model.hpp"
#include "mato/model/rnea.hpp"

namespace mato::model {

using ConstVec = Eigen::Ref<const VecX>;
using Mat6x3 = Eigen::Matrix<double, 6, 3>;
using Mat6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

// Results and workspace of the derivative algorithms for one Model: every buffer is sized
// here, so the algorithms never allocate. One per thread, used only with its Model.
struct DerivativeData {
  explicit DerivativeData(const Model& model, int max_contacts = 4);

  // rnea_derivatives: d tau / dq, d tau / dv, and M = d tau / da (armature included).
  // Entries between dofs on different branches of the tree are structurally zero.
  MatX dtau_dq, dtau_dv, M;

  // forward_dynamics_derivatives and contact_dynamics_derivatives (ddq = dv/dt).
  VecX ddq;
  MatX ddq_dq, ddq_dv, ddq_dtau;  // nv x nv
  // contact_dynamics_derivatives: contact forces (world, 3 per contact, acting on the robot);
  // impulse_dynamics_derivatives: contact impulses. Leading 3 * num_contacts rows are valid.
  VecX lambda;
  MatX lambda_dq, lambda_dv, lambda_dtau;  // 3 max_contacts x nv
  // impulse_dynamics_derivatives: velocity after the impact and its derivatives with respect
  // to q and v_minus (there is no dependence on tau: impulsive forces dominate).
  VecX v_plus;
  MatX v_plus_dq, v_plus_dv;
  int max_contacts = 0;
  int num_contacts = 0;

  // ---- workspace (world frame: spatial vectors at the world origin, [linear; angular]) ----
  struct Body {
    Mat3 rotation;  // body frame in world
    Vec3 position;
    Vec6 v, a;                     // twist and acceleration (a includes -gravity)
    Mat6 inertia;                  // the body's own spatial inertia
    Mat6 Ic, Bc;                   // composite inertia and Coriolis matrix of the subtree
    Vec6 force;                    // composite force F of the subtree
    Mat6x3 Phic = Mat6x3::Zero();  // composite d(world point forces)/d(rotation)
    Vec6 delta;                    // scratch
  };
  std::vector<Body> bodies;
  std::vector<int> dof_body;  // body whose joint owns velocity dof k (0 for the base)
  // Branches: the subtrees hanging from the base (the legs), as dof ranges [first, end).
  // Dynamics derivatives of a branch's dofs involve only the base, that branch and the
  // contacts on it, which the KKT products exploit.
  struct Branch {
    int first = 0, end = 0;
  };
  std::vector<Branch> branches;
  std::vector<int> dof_branch;      // branch of dof k (-1 for the base)
  std::vector<int> contact_branch;  // branch of each contact of the last call (-1: on the base)
  // Per velocity dof k: motion axis S_k and the column terms of the q / v derivatives.
  Mat6X S, alpha, w, beta, gamma;
  // Per velocity dof j (rows): Ic S_j, Bc^T S_j, Phic^T S_j of the dof's own body.
  Mat6X u, b;
  Eigen::Matrix<double, 3, Eigen::Dynamic> phi;
  // Contact point derivatives (3 rows per contact): J, d v_c/dq, d a_c/dq, d a_c/dv, and
  // the constraint derivatives C_q, C_v (a_c plus the Baumgarte terms).
  MatX Jc, dvc_dq, dac_dq, dac_dv, Cq, Cv;
  // KKT blocks: M = L^T D L (tree-sparse), M^-1, Y = M^-1 J^T,
  // Lambda = (J M^-1 J^T + reg)^-1, Q = Y Lambda, P = M^-1 - Q Y^T (so K^-1 = [P Q; Q^T -Lambda]
  // and [ddq_x; lambda_x] = [-P -Q; Q^T -Lambda] [R_x; C_x]).
  MatX L, U, Minv, Y, Lambda, Q, P;  // U = L^-1
  VecX D;
  std::vector<std::vector<int>> dof_ancestors;  // strict ancestor dofs of each dof, nearest first
  std::vector<int> dof_subtree_end;             // dof k's subtree is [k, dof_subtree_end[k])
  std::vector<PointForce> point_forces;
  VecX scratch_v, scratch_a, rhs;  // nv, nv, 3 max_contacts
};

// dtau/dq, dtau/dv, M of rnea(q, v, a, external_forces) (gravity = model.gravity). Also
// leaves the kinematics for frame_point_derivatives.
void rnea_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                      const ConstVec& v, const ConstVec& a,
                      std::span<const PointForce> external_forces = {});
// The same with an explicit gravity (e.g. zero: then rnea(q, 0, a, f) = M a - sum J^T f).
void rnea_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                      const ConstVec& v, const ConstVec& a,
                      std::span<const PointForce> external_forces, const Vec3& gravity);

// Only the kinematic part of rnea_derivatives (placements, twists, accelerations, column
// terms), enough for frame_point_derivatives at (q, v, a).
void kinematics_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                            const ConstVec& v, const ConstVec& a);

// Derivatives of a frame origin's world velocity v_c = J v and classical acceleration
// a_c = J a + dJ/dt v at the state of the last rnea_derivatives or kinematics_derivatives call:
// J (3 x nv), dv_c/dq, da_c/dq, da_c/dv (each 3 x nv; d a_c / da = J). Columns of dofs that
// do not move the frame are zero.
void frame_point_derivatives(const Model& model, const DerivativeData& deriv, FrameIndex frame,
                             Eigen::Ref<MatX> J, Eigen::Ref<MatX> dv_dq, Eigen::Ref<MatX> da_dq,
                             Eigen::Ref<MatX> da_dv);

// ddq = forward_dynamics(q, v, tau) and ddq_dq, ddq_dv, ddq_dtau (= M^-1).
void forward_dynamics_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                                  const ConstVec& v, const ConstVec& tau);

// ddq, lambda = contact_dynamics(q, v, tau, contacts, options, anchors) and their derivatives
// ddq_dq, ddq_dv, ddq_dtau, lambda_dq, lambda_dv, lambda_dtau (Baumgarte terms and
// regularisation included). Throws mato::Error for rank-deficient contacts without
// regularisation, too many contacts, or a missing anchor.
void contact_dynamics_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                                  const ConstVec& v, const ConstVec& tau,
                                  std::span<const FrameIndex> contacts,
                                  const ContactOptions& options = {},
                                  std::span<const Vec3> anchors = {});

// v_plus, lambda (impulses) = impulse_dynamics(q, v_minus, contacts, restitution,
// regularization) and v_plus_dq, v_plus_dv, lambda_dq, lambda_dv.
void impulse_dynamics_derivatives(const Model& model, DerivativeData& deriv, const ConstVec& q,
                                  const ConstVec& v_minus, std::span<const FrameIndex> contacts,
                                  double restitution = 0.0, double regularization = 0.0);

}  // namespace mato::model
