# mato::ocp - the generic optimal-control core (docs/ocp.md): state manifold, action model,
# shooting problem, executor, FDDP, the augmented-Lagrangian outer loop, and the cost and
# constraint vocabulary (residuals, activations, named cost sums and constraint sets,
# finite-difference checks). Knows no robot.
mato_add_library(ocp
  SOURCES
    src/state.cpp
    src/action_model.cpp
    src/executor.cpp
    src/shooting_problem.cpp
    src/fddp.cpp
    src/constraint_penalty.cpp
    src/activation.cpp
    src/residual.cpp
    src/bound_constraint.cpp
    src/cost_sum.cpp
    src/constraint_set.cpp
    src/derivative_check.cpp
    src/augmented_lagrangian.cpp
  DEPS mato::core)
