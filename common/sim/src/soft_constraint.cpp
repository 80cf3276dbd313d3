#include "mato/sim/soft_constraint.hpp"

#include <cmath>

#include "mato/core/error.hpp"

namespace mato::sim {

SoftConstraint soft_constraint(double stiffness, double damping, double time_step) {
  ensure(std::isfinite(time_step) && time_step > 0.0,
         "soft constraint: time step must be > 0, got {}", time_step);
  ensure(std::isfinite(stiffness) && stiffness >= 0.0,
         "soft constraint: stiffness must be finite and >= 0, got {}", stiffness);
  ensure(std::isfinite(damping) && damping >= 0.0,
         "soft constraint: damping must be finite and >= 0, got {}", damping);
  const double denominator = time_step * stiffness + damping;
  ensure(denominator > 0.0, "soft constraint: stiffness and damping cannot both be zero");
  return {time_step * stiffness / denominator, 1.0 / denominator};
}

double soft_stiffness(const SoftConstraint& soft, double time_step) {
  return soft.erp / (time_step * soft.cfm);
}

double soft_damping(const SoftConstraint& soft) { return (1.0 - soft.erp) / soft.cfm; }

}  // namespace mato::sim
