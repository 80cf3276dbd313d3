#pragma once
// The condensed dense QP (11) of the full-centroidal MPC: with the states eliminated,
//   x_vec = H~^A x[k] + G~^A u_vec,
//   Psi_qp = |x_vec - x_ref|^2_Q + |u_vec - u_ref|^2_R = 1/2 u' P u + q' u + const.
//
// G~^A is never formed. The structure of (10) gives its blocks in closed form: an input u_s
// moves x_i (i > s) by
//   h   : dt F_s f_s
//   q_j : dt^2 (i - s - 1/2) a_s          qd_j : dt a_s
//   q_b : dt^2 [(S_h(i) - S_h(s) - A~_h,s / 2) F_s f_s - (S_j(i) - S_j(s) - A~_j,s / 2) a_s]
// with the prefix sums S_h(i) = sum_{l < i} A~_h,l, S_j(i) = sum_{l < i} A~_j,l. The momentum
// and joint parts of P then have closed forms; only the six base rows per step need a
// (block-triangular) rank-6 update. Q and R are diagonal. tests/unit/control check P and q
// against the definition, with H~ and G~ from a general matrix exponential.
#include <span>
#include <vector>

#include "mato/control/centroidal_dynamics.hpp"

namespace mato::control {

class CentroidalCondenser {
 public:
  explicit CentroidalCondenser(int horizon);
  int horizon() const { return horizon_; }

  // steps[s]: linearization used from x[s] to x[s+1]; x_ref[i]: reference of x[i + 1];
  // u_ref[s]: reference of u[s]. P (24 N square, both triangles) and q (24 N) must be sized.
  void condense(std::span<const StepLinearization> steps, double dt, const CentroidalState& x0,
                std::span<const CentroidalState> x_ref, std::span<const CentroidalInput> u_ref,
                const CentroidalState& state_weights, const CentroidalInput& input_weights, MatX& P,
                VecX& q);

  // x[i] (i = 0..N) with every input zero, from the last condense().
  const std::vector<CentroidalState>& free_response() const { return free_; }

 private:
  int horizon_;
  std::vector<Mat6> Sh_;     // S_h(i), i = 0..N
  std::vector<Mat6x12> Sj_;  // S_j(i)
  MatX Bq_;                  // 6 N x 24 N: base rows of G~^A (block lower triangular)
  MatX weighted_;            // 6 x 24 N scratch
  VecX base_residual_;       // 6 N: Q_b (x_free - x_ref) on the base rows
  std::vector<CentroidalState> free_;
  std::vector<CentroidalState> weighted_error_;  // Q (x_free[i] - x_ref[i - 1]), i = 1..N
};

}  // namespace mato::control
