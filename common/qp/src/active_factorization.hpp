#pragma once
// The orthogonal factorization of the active constraints, L^-1 N = Q R, kept up to date as
// constraints enter (one Gram-Schmidt step with re-orthogonalization) and leave (Givens
// rotations), in O(n q) per change instead of a fresh O(n q^2) factorization.
//
// Here L L' = H is the reduced Hessian, N (nf x q) holds the oriented normals of the active
// constraints, Q (nf x q) has orthonormal columns and R (q x q) is upper triangular. With
// m_p = L^-1 n_p for a new normal n_p, the Goldfarb-Idnani step directions are
//   dual:   r = R^-1 Q' m_p           (how the active multipliers change)
//   primal: z = L^-T (I - Q Q') m_p   (zero when n_p is dependent on N)
#include "mato/qp/workspace.hpp"

namespace mato::qp::detail {

// Splits `transformed` (m_p) into coefficients = Q' m_p and projected = (I - Q Q') m_p; returns
// the norm of the projected part (classical Gram-Schmidt applied twice, which keeps Q
// orthonormal to working precision).
double project_out_active(Workspace& ws, const VecX& transformed, VecX& coefficients,
                          VecX& projected);

// Appends a constraint whose projection was just computed (projected norm `rho` > 0), with
// its metadata and current multiplier.
void append_active(Workspace& ws, double rho, int id, int sign, bool equality, double rhs,
                   double multiplier);

// Removes active constraint k, restoring R to triangular form.
void remove_active(Workspace& ws, int k);

// v.head(q) := R^-1 v.head(q)  and  v.head(q) := R^-T v.head(q).
void solve_r(const Workspace& ws, VecX& v);
void solve_r_transposed(const Workspace& ws, VecX& v);

// v.head(nf) := L^-1 v.head(nf)  and  v.head(nf) := L^-T v.head(nf).
void solve_l(const Workspace& ws, VecX& v);
void solve_l_transposed(const Workspace& ws, VecX& v);

}  // namespace mato::qp::detail
