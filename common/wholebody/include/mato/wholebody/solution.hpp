#pragma once
// What the whole-body optimisation returns, per knot of the motion: the state, the torques and
// contact forces over the step that leaves the knot, and what the centroidal level needs back
// (CoM, h = A(q) v, feet, I_crb(q)), plus the conversion to a mato::motion::Trajectory.
#include <optional>
#include <string>
#include <vector>

#include "mato/core/types.hpp"
#include "mato/motion/legs.hpp"
#include "mato/motion/trajectory.hpp"
#include "mato/ocp/augmented_lagrangian.hpp"
#include "mato/ocp/fddp.hpp"
#include "mato/wholebody/wholebody_problem.hpp"

namespace mato::wholebody {

struct WholeBodyKnot {
  double time = 0.0;
  VecX q, v;  // v after the impact at a touchdown knot
  VecX tau;   // joint torques over [t_k, t_k+1) (the last knot repeats the one before)
  motion::LegVectors forces = motion::LegVectors::Zero();  // contact forces over the step, world
  // Where the contact dynamics held each stance foot over the step (Baumgarte anchors), world.
  motion::LegVectors anchors = motion::LegVectors::Zero();
  motion::ContactSet contacts{};
  Vec3 com = Vec3::Zero();
  Vec6 h = Vec6::Zero();                                 // A(q) v = [linear; angular about the CoM]
  motion::LegVectors feet = motion::LegVectors::Zero();  // foot-frame origins, world
  Mat3 inertia = Mat3::Zero();                           // I_crb(q), world axes, about the CoM
  // At a touchdown knot: the velocity before the impact and the impulses (N s) on the feet.
  std::optional<VecX> v_before_impact;
  motion::LegVectors impulses = motion::LegVectors::Zero();
};

struct WholeBodySolution {
  std::vector<WholeBodyKnot> knots;
  ocp::SolveResult solver;            // status, message, per-iteration log, times, raw xs / us
  ocp::ConstraintReport constraints;  // violations of the problem's constraints (when it has them)
};

// Evaluates the problem's nodes at the solver's iterate and fills every knot. If the iterate
// cannot be evaluated (status InvalidInitialGuess) only q, v and tau are filled.
WholeBodySolution extract_solution(const WholeBodyProblem& problem, ocp::SolveResult result);

// The knots as a motion::Trajectory (q, v, tau, forces, h, com, feet, contacts).
motion::Trajectory to_trajectory(const WholeBodySolution& solution, const std::string& robot,
                                 const std::string& motion);

}  // namespace mato::wholebody
