#pragma once
// A physical spring-damper (stiffness kp, damping kd) expressed as ODE's error-reduction and
// constraint-force-mixing parameters for a step h. ODE solves each constraint row as
//   J v+ = erp * err / h - cfm * lambda,
// so with erp = h kp / (h kp + kd) and cfm = 1 / (h kp + kd) the row force is exactly
//   lambda = kp * err+ - kd * (J v+),   err+ = err - h (J v+)
// i.e. an implicit (unconditionally stable) spring-damper on the end-of-step error. The same
// conversion serves foot contacts (N/m, N s/m, per contact point) and joint stops (N m/rad,
// N m s/rad).
namespace mato::sim {

struct SoftConstraint {
  double erp = 0.0;
  double cfm = 0.0;
};

// Throws mato::Error unless h > 0, kp >= 0, kd >= 0 and kp + kd > 0.
SoftConstraint soft_constraint(double stiffness, double damping, double time_step);

// The inverse map (for checks and logs): kp = erp / (h cfm), kd = (1 - erp) / cfm.
double soft_stiffness(const SoftConstraint& soft, double time_step);
double soft_damping(const SoftConstraint& soft);

}  // namespace mato::sim
