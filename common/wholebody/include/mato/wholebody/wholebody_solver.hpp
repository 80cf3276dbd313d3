#pragma once
// One whole-body solve (Formulation 2): build the problem from the robot, the motion spec and
// the centroidal reference, make an initial guess, run FDDP (inside the augmented-Lagrangian
// loop when the problem has constraints), and extract the solution.
#include <optional>

#include "mato/ocp/augmented_lagrangian.hpp"
#include "mato/ocp/executor.hpp"
#include "mato/ocp/fddp.hpp"
#include "mato/wholebody/solution.hpp"
#include "mato/wholebody/warm_start.hpp"
#include "mato/wholebody/wholebody_problem.hpp"

namespace mato::wholebody {

enum class GuessKind {
  WarmStart,  // Ceres fit to the reference (warm_start.hpp)
  Standing,   // the initial state everywhere (standing_guess)
};

struct WholeBodyOptions {
  WholeBodyProblemSettings problem;
  ocp::FddpOptions fddp = default_fddp_options();
  WarmStartOptions warm_start;
  GuessKind guess = GuessKind::WarmStart;
  // The outer loop that makes problem.constraints hold (unused when they are off). Its
  // tolerance on the normalised rows (knot_constraints.hpp): 2e-3 = 0.2 % of body weight,
  // 0.2 mm, 0.2 % of a limit (mato check's bounds are 1 %, 1 mm and 1 %); on the anchors, in m:
  // a touchdown 2 mm from its anchor lets the contact dynamics drag the stance foot by as much,
  // a fifth of mato check's 1 cm drift bound.
  ocp::AugmentedLagrangianOptions augmented_lagrangian;

  // FDDP settings suited to Formulation 2 (costs of order 1e0-1e3, 100 knots).
  static ocp::FddpOptions default_fddp_options() {
    ocp::FddpOptions o;
    o.max_iterations = 400;
    o.stop_tolerance = 1e-6;
    o.gap_tolerance = 1e-8;
    // Feasible and less than 0.1 % cost decrease over 10 iterations: the zero-g
    // reorientation otherwise spends 100+ iterations on the last 1 % of its cost.
    o.acceptable_iterations = 10;
    o.acceptable_decrease = 1e-3;
    return o;
  }
};

struct WholeBodyReport {
  WarmStartReport warm_start;  // when the Ceres warm start ran
  double guess_seconds = 0.0;  // building the guess
  double solve_seconds = 0.0;  // FDDP (all outer iterations)
};

// `guess`: an explicit initial guess (e.g. the previous consensus iteration's xs / us); when
// absent, options.guess decides. The executor evaluates the knots' derivatives (threads are the
// caller's: SerialExecutor by default, a ThreadPool to use several cores).
WholeBodySolution solve_wholebody(const model::Robot& robot, const motion::MotionSpec& spec,
                                  const CentroidalReference& reference,
                                  const WholeBodyOptions& options = {},
                                  const std::optional<ocp::InitialGuess>& guess = std::nullopt,
                                  ocp::Executor* executor = nullptr,
                                  WholeBodyReport* report = nullptr);

}  // namespace mato::wholebody
