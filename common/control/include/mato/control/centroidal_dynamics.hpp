#pragma once
// The full centroidal dynamics of eq. (8), linearized along the plan as in eq. (9), and their
// exact discretization (10).
//
//   x = [h (6) = (k, l), q_b (6) = (p, theta), q_j (12), qd_j (12), g (3)]      39 states
//   u = [f_0 .. f_3 (12, world, on the robot at the foot frames), a (12)]        24 inputs
//
//   dh/dt    = sum_j f_j + m g  ;  sum_j (p_j - r) x f_j            (eq. 2)
//   dq_b/dt  = A~_h h - A~_j qd_j,  A~_h = T_b A_b^-1,  A~_j = T_b A_b^-1 A_j        (eq. 7)
//   dq_j/dt  = qd_j,  dqd_j/dt = a,  dg/dt = 0
//
// with T_b = diag(I, W(theta)) (eq. 5, orientation.hpp) and A = [A_b A_j] the centroidal
// momentum matrix, all evaluated on the plan (q_ref, p_ref, r_ref).
//
// Discretization. The augmented matrix M = [H G; 0 0] is nilpotent, M^3 = 0 (inputs and g
// drive h and qd_j, which drive q_b and q_j, which drive nothing), so the matrix exponential
// of eq. (10) is exactly exp(M dt) = I + M dt + M^2 dt^2 / 2: zero-order hold with no
// truncation error. tests/unit/control compare it with a general matrix exponential.
#include "mato/control/types.hpp"
#include "mato/model/data.hpp"
#include "mato/model/model.hpp"

namespace mato::control {

namespace layout {
inline constexpr int kMomentum = 0;         // h = (k, l)
inline constexpr int kAngularMomentum = 3;  // l
inline constexpr int kBasePosition = 6;     // p
inline constexpr int kBaseOrientation = 9;  // theta = (roll, pitch, yaw)
inline constexpr int kJointPosition = 12;
inline constexpr int kJointVelocity = 24;
inline constexpr int kGravity = 36;
inline constexpr int kStateSize = 39;
inline constexpr int kForces = 0;  // f_j at 3 j
inline constexpr int kJointAcceleration = 12;
inline constexpr int kInputSize = 24;
}  // namespace layout

using CentroidalState = Eigen::Matrix<double, layout::kStateSize, 1>;
using CentroidalInput = Eigen::Matrix<double, layout::kInputSize, 1>;
using Mat6x12 = Eigen::Matrix<double, 6, kNumJoints>;

// Everything of H(q_ref) and G(p_ref, r_ref) that is not a constant.
struct StepLinearization {
  Mat6 Ah = Mat6::Zero();        // A~_h = T_b A_b^-1
  Mat6x12 Aj = Mat6x12::Zero();  // A~_j = T_b A_b^-1 A_j
  Mat6x12 F = Mat6x12::Zero();   // force block of G: [I I I I; [p_j - r]x ...]
  double mass = 0.0;
};

// Linearizes at the plan's configuration q_ref (with its unwrapped Euler angles rpy_ref) and
// foot positions feet_ref (columns, world). The CoM r is the model's at q_ref, so that it is
// the point A(q_ref) is taken about. Uses data (centroidal_momentum_matrix).
void linearize(const model::Model& model, model::Data& data, const ConfigVector& q_ref,
               const Vec3& rpy_ref, const LegVectors& feet_ref, StepLinearization& out);

// Continuous-time H (39 x 39) and G (39 x 24) of eq. (8).
void continuous_dynamics(const StepLinearization& lin, MatX& H, MatX& G);
// Discrete H~, G~ of eq. (10) (exact, see above).
void discrete_dynamics(const StepLinearization& lin, double dt, MatX& Hd, MatX& Gd);
// x_next = H~ x + G~ u, without forming the matrices.
void discrete_step(const StepLinearization& lin, double dt, const CentroidalState& x,
                   const CentroidalInput& u, CentroidalState& x_next);

// The MPC state of a robot state: h = A(q) v, p, theta (unwrapped near rpy_hint), q_j, qd_j, g.
void centroidal_state(const model::Model& model, model::Data& data, const ConfigVector& q,
                      const VelocityVector& v, const Vec3& rpy_hint, CentroidalState& x);

}  // namespace mato::control
