# Tests of mato::ocp (ctest -L ocp), on small robot-free problems with known answers.
# FDDP and the executor: LQ against the closed-form Riccati / KKT solution, first-order
# optimality by finite differences, gap closing, cancelling, bad input.
mato_add_test(test_ocp_fddp LABEL ocp
  SOURCES test_fddp.cpp
  DEPS mato::ocp)

# The augmented-Lagrangian loop on a scalar integrator whose KKT points (controls and
# multipliers of an equality, an active and an inactive bound) are known in closed form.
mato_add_test(test_ocp_augmented_lagrangian LABEL ocp
  SOURCES test_augmented_lagrangian.cpp
  DEPS mato::ocp)

# The augmented-Lagrangian arithmetic of constraint rows against its formulas and finite
# differences.
mato_add_test(test_ocp_constraint_penalty LABEL ocp
  SOURCES test_constraint_penalty.cpp
  DEPS mato::ocp)

# Residuals, activations, the named cost sum and the constraint set on toy residuals; the
# finite-difference checkers pass exact Jacobians and catch a wrong entry or an undeclared column.
mato_add_test(test_ocp_cost_sum LABEL ocp
  SOURCES test_cost_sum.cpp
  DEPS mato::ocp)
