#pragma once
// Contract: the equations of motion of every knot interval [k, k+1], re-derived with the model
// library's RNEA, CRBA, centroidal map and point Jacobians. The planner's discretisation
// (semi-implicit Euler): v_{k+1} = v_k + dt a_k, q_{k+1} = q_k (+) dt v_{k+1}, with
//   M(q_k) a_k + b(q_k, v_k) = [0; tau_k] + sum_legs J_leg(q_k)^T f_leg,k      (forces world frame)
// so the residual r = rnea(q_k, v_k, (v_{k+1} - v_k) / dt) - [0; tau_k] - sum J^T f is judged,
// rows 0-2 in N (force on the base), 3-5 in N m (moment about the base origin), joints in N m.
// All four stored forces enter the sum (the lift-off check judges swing-foot forces).
// Into a touchdown knot, v_{k+1} is the pre-impact v- (kinematics.hpp).
// Flight intervals (no stance leg at knot k), in every motion: with nothing touching the ground
// the centroidal momentum h = A(q) v must follow dh/dt = [m g; 0], whatever step the planner
// took, so the base is judged by (h_{k+1} - h_k) / dt - [m g + sum f; sum (p - c) x f]
// (Momentum; not into a touchdown, whose v- carries that momentum by construction), and the
// joint rows by the torque the stored joint accelerations need in free flight (base rows of
// M a + b = J^T f solved for the base acceleration). Euler's step fails this by O(dt |v_j|^2)
// per knot, which an optimiser can turn into momentum from nothing.
#include "mato/check/kinematics.hpp"
#include "mato/check/report.hpp"

namespace mato::check {

struct DynamicsResults {
  CheckResult integration = make_result(CheckKind::Integration, Sense::AtMost, "m/s | rad/s");
  CheckResult base = make_result(CheckKind::DynamicsBase, Sense::AtMost, "N | N m");
  CheckResult joints = make_result(CheckKind::DynamicsJoints, Sense::AtMost, "N m");
  CheckResult momentum = make_result(CheckKind::Momentum, Sense::AtMost, "N | N m");
};

// Needs compute_kinematics first (touchdown knots and their v-).
DynamicsResults check_dynamics(const CheckModel& cm, CheckData& data,
                               const motion::Trajectory& trajectory);

// The residual r (nv) of one Euler interval, as above: exposed for tests and for tools.
VecX euler_residual(const CheckModel& cm, CheckData& data, const motion::TrajectoryKnot& knot,
                    const VecX& v_next, double dt);

}  // namespace mato::check
