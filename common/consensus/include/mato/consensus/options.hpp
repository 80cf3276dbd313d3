#pragma once
// How the alternating CEN-WBD scheme (Fig. 3 of the paper) is run: which planner, how many
// iterations or until which residuals, and the options of the two solvers.
#include <optional>
#include <string>

#include "mato/centroidal/options.hpp"
#include "mato/motion/motion_spec.hpp"
#include "mato/motion/residuals.hpp"
#include "mato/wholebody/wholebody_solver.hpp"

namespace mato::consensus {

// Per-quantity residual bounds (same units as motion::ConsensusResiduals: m, m, kg m^2/s).
using Tolerances = motion::ConsensusResiduals;

// When to stop alternating. One iteration = one CEN solve followed by one WBD solve.
struct ConsensusPolicy {
  int max_iterations = 3;                // the paper runs 3 (Sec. V-A)
  std::optional<Tolerances> tolerances;  // stop early once every residual is at or below these
  // Stop early once the alternation has settled: every residual changed by at most this
  // fraction of the larger of its last two values (or both are below kNegligibleResidual).
  std::optional<double> relative_change;

  static ConsensusPolicy hierarchical() {
    return {1, std::nullopt, std::nullopt};
  }  // CEN then WBD, once
  static ConsensusPolicy fixed(int iterations) { return {iterations, std::nullopt, std::nullopt}; }
  static ConsensusPolicy until(const Tolerances& tolerances, int max_iterations) {
    return {max_iterations, tolerances, std::nullopt};
  }
  static ConsensusPolicy converged(double relative_change, int max_iterations) {
    return {max_iterations, std::nullopt, relative_change};
  }
  // Whether any iteration may be the last (a stop that depends on the residuals).
  bool adaptive() const { return tolerances.has_value() || relative_change.has_value(); }
  // spec.options.consensus_iterations fixed iterations.
  static ConsensusPolicy from_spec(const motion::MotionSpec& spec) {
    return fixed(spec.options.consensus_iterations);
  }
};

// A residual this small (m, m, kg m^2/s summed over the knots) is round-off: the zero-g's AM of
// 1e-13 changes by 50 % between iterations without meaning anything.
inline constexpr double kNegligibleResidual = 1e-6;

// Throws mato::Error when max_iterations < 1, a tolerance is negative or not finite, or
// relative_change is not in (0, 1].
void check_policy(const ConsensusPolicy& policy);

// Every residual moved by at most `relative_change` of the larger of its two values.
bool settled(const motion::ConsensusResiduals& previous, const motion::ConsensusResiduals& last,
             double relative_change);

// Every residual at or below its tolerance.
bool within(const motion::ConsensusResiduals& residuals, const Tolerances& tolerances);

// Whether another iteration follows `completed` iterations whose last residuals are `last`
// (and, from the second on, the iteration before's `previous`).
bool another_iteration(const ConsensusPolicy& policy, int completed,
                       const motion::ConsensusResiduals& last,
                       const motion::ConsensusResiduals* previous = nullptr);

// Which tracking weights the whole-body solves use (the "Tracking weights" of docs/consensus.md).
enum class WeightPolicy {
  // What ships: consensus_wholebody_options() with the terms the spec sets replaced, per
  // iteration (MotionOptions::tracking_in_iteration: first_iteration_tracking in iteration 1,
  // wholebody_tracking in every one).
  Tuned,
  // The paper's setting: one set of weights for the whole plan, consensus_wholebody_options()
  // unchanged in every iteration of every motion; the spec's wholebody_tracking and
  // first_iteration_tracking are ignored. A hierarchical plan and an alternating one then solve
  // the same whole-body problem in their first iteration.
  Paper,
};
const char* to_string(WeightPolicy policy);
// "tuned" or "paper"; throws mato::Error naming the choices otherwise.
WeightPolicy weight_policy_from_string(const std::string& name);
// The spec's tracking weights that the WBD solve of alternating iteration `iteration` (1-based)
// applies on top of the planner's: the spec's for Tuned, none for Paper.
motion::WholeBodyTracking tracking_for(const motion::MotionSpec& spec, WeightPolicy policy,
                                       int iteration);

enum class PlannerKind {
  // The paper's CEN-WBD alternation. Hybrid inertia (Sec. III-C): the ellipsoid variables are on
  // exactly when the spec asks for inertia shaping (spec.options.ellipsoid, unless
  // centroidal.ellipsoid overrides it); otherwise CEN uses the WBD's I_crb directly.
  Consensus,
  // The SRBM+IK baseline of Sec. V-A: one CEN solve of a single rigid body with the constant
  // inertia I_crb(q0) (ellipsoid forced off, no reference), then inverse kinematics (the Ceres
  // fit of mato::wholebody::warm_start) to its trajectory. No DDP, no consensus.
  SrbmIk,
  // Fig. 4's "only WBD optimization": no CEN solve. The whole-body solver (Formulation 2, from
  // its Ceres warm start) tracks the spec's own seed (centroidal::guess_from_spec: base poses
  // interpolated between the spec's targets, ballistic flights, footholds under the hips, the
  // weight shared among the stance feet) once. Its residuals compare the WBD with that seed.
  WbdOnly,
};
const char* to_string(PlannerKind kind);
// "consensus", "srbm_ik" or "wbd_only"; throws mato::Error naming the choices otherwise.
PlannerKind planner_kind_from_string(const std::string& name);

// The WBD options the consensus runs with: mato::wholebody's defaults with CEN tracked harder.
// Base orientation 1e3 instead of 10: with less, feet and momentum tracking win over
// orientation and the WBD's trunk turns away from CEN's. CoM 1e5 instead of 1e4, swing feet 1e4
// instead of 1e3 and angular momentum 1e3 instead of 1e2: with the lighter weights the twisting
// jump's EE residual, the canter's AM and the parkour's CoM stay above the paper's Table I
// (docs/consensus.md; the figures in docs/RESULTS.md). A motion that needs other weights sets them
// in its spec (MotionOptions::wholebody_tracking, first_iteration_tracking): the zero-g
// reorientation tracks CEN's swing feet at 100 (the A1's at 1e3) in its first iteration only, the
// canter at 3e4 after its first.
wholebody::WholeBodyOptions consensus_wholebody_options();

// Ipopt tolerances (tol, constr_viol_tol) of a CEN solve that a later iteration continues from:
// every iteration but the last of a fixed count, as for the WBD's intermediate_fddp_iterations.
// Its solution is only the reference the next WBD solve tracks and the warm start of the next
// CEN solve; the last CEN solve, whose trajectory the residuals and the plan compare, keeps
// centroidal.solver's 1e-6 / 1e-8. The earlier solves then take fewer Ipopt iterations for
// residuals within a few percent (docs/consensus.md).
struct IntermediateCentroidal {
  bool enabled = true;
  double tolerance = 1e-4;             // Ipopt tol (scaled KKT error)
  double constraint_tolerance = 1e-5;  // Ipopt constr_viol_tol (absolute)
};

// The CEN options of one solve: `continued` loosens the Ipopt tolerances to `intermediate`'s
// (never tightens them). Throws mato::Error when an intermediate tolerance is not finite and
// positive.
centroidal::CentroidalOptions centroidal_options_for(const centroidal::CentroidalOptions& options,
                                                     const IntermediateCentroidal& intermediate,
                                                     bool continued);

struct ConsensusOptions {
  ConsensusOptions();  // wholebody = consensus_wholebody_options(), the rest as written here

  PlannerKind planner = PlannerKind::Consensus;
  WeightPolicy weights = WeightPolicy::Tuned;
  ConsensusPolicy policy;
  centroidal::CentroidalOptions centroidal;
  wholebody::WholeBodyOptions wholebody;
  // Start each CEN solve from the previous CEN result, each WBD solve from the previous WBD
  // solution (its xs, us). The first WBD solve starts from options.wholebody.guess.
  bool warm_start_centroidal = true;
  bool warm_start_wholebody = true;
  // FDDP iteration budget of a WBD solve that a later iteration continues from (every iteration
  // but the last of a fixed-count policy; 0: the full budget). Its iterate only has to be a
  // dynamically feasible reference for the next CEN solve: the next WBD solve starts from it
  // and the last one runs to its own stop (wbd_iteration: one stopped here with gaps left goes
  // on to the full budget). The first solves of the parkour and the zero-g reorientation
  // otherwise take 131 and 134 iterations, the last 30 on a fraction of a percent of a cost that
  // the next iteration changes anyway; 100 leaves every Table I residual within 3 % and 60
  // would not (the zero-g EE about 20 % higher; docs/consensus.md).
  int intermediate_fddp_iterations = 100;
  IntermediateCentroidal intermediate_centroidal;
};

// The WBD options of one solve: `continued` (a later iteration continues from it) caps its
// FDDP iterations at intermediate_fddp_iterations. Throws mato::Error when that is negative.
wholebody::WholeBodyOptions wholebody_options_for(const ConsensusOptions& options, bool continued);

}  // namespace mato::consensus
