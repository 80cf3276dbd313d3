#pragma once
// Derivatives of the centroidal momentum h = A(q) v (= [k; l], l about the CoM, world axes) for
// the momentum-tracking cost of Formulation 2. d/dq is on the manifold (columns are tangent
// directions of mato::model::integrate, as in mato/model/derivatives.hpp); d/dv = A(q).
//
// Method (world-frame spatial vectors at the origin): with S_j the world axis of joint j, H_j
// and Y_j the momentum and composite inertia of its subtree and V_p the twist of its parent,
//   d H / d q_j = S_j x* H_j - Y_j (S_j x V_p)
// (the subtree turns rigidly about the axis while the joint rates stay fixed); the base
// translation leaves h unchanged, a base rotation column e gives D x* H - Y_0 (D x V_0) with
// D = [p x e; e]. The moment is then moved from the origin to the (moving) CoM.
#include <vector>

#include "mato/model/data.hpp"
#include "mato/model/model.hpp"
#include "mato/wholebody/eigen_refs.hpp"

namespace mato::wholebody {

// Per-body scratch of centroidal_momentum_derivatives (world frame), sized once per model.
struct MomentumDerivativeData {
  explicit MomentumDerivativeData(const model::Model& model);
  std::vector<model::Motion> twist;     // body twists
  std::vector<model::Force> momentum;   // subtree momenta
  std::vector<model::Inertia> inertia;  // subtree inertias
};

// Fills dh_dq (6 x nv) and dh_dv (6 x nv, = A(q)); data.hg, data.com, data.Ag, data.oMi and
// data.v are left at (q, v).
void centroidal_momentum_derivatives(const model::Model& model, model::Data& data,
                                     MomentumDerivativeData& work, const ConstVecRef& q,
                                     const ConstVecRef& v, MatRef dh_dq, MatRef dh_dv);

}  // namespace mato::wholebody
