#include "mato/consensus/options.hpp"

#include <algorithm>
#include <cmath>

#include "mato/core/error.hpp"

namespace mato::consensus {

void check_policy(const ConsensusPolicy& policy) {
  ensure(policy.max_iterations >= 1, "consensus policy: max_iterations is {}, must be at least 1",
         policy.max_iterations);
  if (policy.relative_change) {
    ensure(std::isfinite(*policy.relative_change) && *policy.relative_change > 0.0 &&
               *policy.relative_change <= 1.0,
           "consensus policy: relative_change is {}, must be in (0, 1]", *policy.relative_change);
  }
  if (!policy.tolerances) return;
  const auto check = [](double value, const char* name) {
    ensure(std::isfinite(value) && value >= 0.0,
           "consensus policy: tolerance on the {} residual is {}, must be finite and >= 0", name,
           value);
  };
  check(policy.tolerances->com, "CoM");
  check(policy.tolerances->ee, "EE");
  check(policy.tolerances->am, "AM");
}

bool within(const motion::ConsensusResiduals& residuals, const Tolerances& tolerances) {
  return residuals.com <= tolerances.com && residuals.ee <= tolerances.ee &&
         residuals.am <= tolerances.am;
}

bool settled(const motion::ConsensusResiduals& previous, const motion::ConsensusResiduals& last,
             double relative_change) {
  const auto steady = [&](double a, double b) {
    const double scale = std::max(std::abs(a), std::abs(b));
    return scale <= kNegligibleResidual || std::abs(a - b) <= relative_change * scale;
  };
  return steady(previous.com, last.com) && steady(previous.ee, last.ee) &&
         steady(previous.am, last.am);
}

bool another_iteration(const ConsensusPolicy& policy, int completed,
                       const motion::ConsensusResiduals& last,
                       const motion::ConsensusResiduals* previous) {
  if (completed >= policy.max_iterations) return false;
  if (policy.tolerances && within(last, *policy.tolerances)) return false;
  return !(policy.relative_change && previous && settled(*previous, last, *policy.relative_change));
}

wholebody::WholeBodyOptions consensus_wholebody_options() {
  wholebody::WholeBodyOptions options;
  wholebody::CostWeights& w = options.problem.weights;
  w.base_orientation = 1e3;
  w.com = 1e5;
  w.feet_swing = 1e4;
  w.momentum.tail<3>().setConstant(1e3);
  return options;
}

ConsensusOptions::ConsensusOptions() : wholebody(consensus_wholebody_options()) {}

centroidal::CentroidalOptions centroidal_options_for(const centroidal::CentroidalOptions& options,
                                                     const IntermediateCentroidal& intermediate,
                                                     bool continued) {
  const auto check = [](double value, const char* name) {
    ensure(std::isfinite(value) && value > 0.0,
           "consensus options: intermediate_centroidal.{} is {}, must be finite "
           "and positive",
           name, value);
  };
  check(intermediate.tolerance, "tolerance");
  check(intermediate.constraint_tolerance, "constraint_tolerance");
  centroidal::CentroidalOptions o = options;
  if (continued && intermediate.enabled) {
    o.solver.tolerance = std::max(o.solver.tolerance, intermediate.tolerance);
    o.solver.constraint_tolerance =
        std::max(o.solver.constraint_tolerance, intermediate.constraint_tolerance);
  }
  return o;
}

wholebody::WholeBodyOptions wholebody_options_for(const ConsensusOptions& options, bool continued) {
  ensure(options.intermediate_fddp_iterations >= 0,
         "consensus options: intermediate_fddp_iterations is {}, must be "
         "at least 0 (0: the full budget)",
         options.intermediate_fddp_iterations);
  wholebody::WholeBodyOptions o = options.wholebody;
  if (continued && options.intermediate_fddp_iterations > 0)
    o.fddp.max_iterations = std::min(o.fddp.max_iterations, options.intermediate_fddp_iterations);
  return o;
}

const char* to_string(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::Consensus: return "consensus";
    case PlannerKind::SrbmIk: return "srbm_ik";
    case PlannerKind::WbdOnly: return "wbd_only";
  }
  return "unknown";
}

PlannerKind planner_kind_from_string(const std::string& name) {
  for (PlannerKind kind : {PlannerKind::Consensus, PlannerKind::SrbmIk, PlannerKind::WbdOnly})
    if (name == to_string(kind)) return kind;
  fail(
      "unknown planner '{}' (consensus: the CEN-WBD alternation, srbm_ik: one rigid-body CEN "
      "solve and IK, wbd_only: one whole-body solve of the spec's seed)",
      name);
}

const char* to_string(WeightPolicy policy) {
  switch (policy) {
    case WeightPolicy::Tuned: return "tuned";
    case WeightPolicy::Paper: return "paper";
  }
  return "unknown";
}

WeightPolicy weight_policy_from_string(const std::string& name) {
  if (name == "tuned") return WeightPolicy::Tuned;
  if (name == "paper") return WeightPolicy::Paper;
  fail("unknown weight policy '{}' (tuned: the specs' weights, paper: one set for every plan)",
       name);
}

motion::WholeBodyTracking tracking_for(const motion::MotionSpec& spec, WeightPolicy policy,
                                       int iteration) {
  if (policy == WeightPolicy::Paper) return {};
  return spec.options.tracking_in_iteration(iteration);
}

}  // namespace mato::consensus
