#pragma once
// Initial guesses for the whole-body FDDP.
//
// warm_start(): a Ceres least-squares fit of the whole trajectory (inverse kinematics of base
// pose and joints, all knots at once) to the centroidal reference: CoM, base orientation and
// feet at every knot, a weak pull to the standing joints, and smoothness between neighbouring
// knots; joints stay inside their limits. Then v by differentiation on the manifold,
// v_k = difference(q_{k-1}, q_k) / dt (what the semi-implicit Euler step reproduces), the
// post-impact velocity by impulse dynamics at touchdowns, and tau by inverse dynamics with the
// reference contact forces: tau_k = rnea(q_k, v_k, (v_{k+1} - v_k) / dt, f_ref_k), joint part.
//
// standing_guess(): the initial state everywhere with the torques that hold it: the baseline
// the warm start is measured against.
//
// Ceres runs on the calling thread unless `threads` > 1 (then Ceres starts its own threads for
// the duration of the call: the caller's choice, documented in docs/wholebody.md).
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/model/urdf_loader.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/ocp/initial_guess.hpp"
#include "mato/wholebody/wholebody_problem.hpp"

namespace mato::wholebody {

struct WarmStartOptions {
  // Residual scales (the cost is the sum of squared scaled residuals).
  double com = 10.0;         // 1 / m
  double orientation = 3.0;  // 1 / rad
  double feet = 10.0;        // 1 / m
  double posture = 0.1;      // 1 / rad, joints toward the standing pose
  double smoothness = 1.0;   // on the change of the configuration between knots
  int max_iterations = 50;
  double function_tolerance = 1e-8;
  int threads = 1;
};

struct WarmStartReport {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  double seconds = 0.0;
  bool converged = false;
  std::string message;          // Ceres' termination message
  double max_com_error = 0.0;   // m, fitted CoM against the reference
  double max_feet_error = 0.0;  // m, fitted stance feet against the reference
};

// x0 = [q; v] from the spec's initial pose: base position and rpy; joints given, or fitted to
// the initial footholds (foot-sphere centres above them on the terrain; foot_radius above them
// where there is no terrain), or the standing pose;
// base velocities as given (zero otherwise); joint rates that hold the feet in contact at t = 0
// still (least norm: zero for the legs in swing, and for all when the base is at rest).
VecX initial_state(const model::Robot& robot, const motion::MotionSpec& spec);

ocp::InitialGuess standing_guess(const WholeBodyProblem& problem);

ocp::InitialGuess warm_start(const WholeBodyProblem& problem, const WarmStartOptions& options = {},
                             WarmStartReport* report = nullptr);

}  // namespace mato::wholebody
