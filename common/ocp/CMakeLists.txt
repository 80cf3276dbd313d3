# mato::ocp - the generic optimal-control core (docs/ocp.md): state manifold, action model,
# shooting problem, executor, FDDP and the augmented-Lagrangian outer loop. Knows no robot.
mato_add_library(ocp
  SOURCES
    src/state.cpp
    src/action_model.cpp
    src/executor.cpp
    src/shooting_problem.cpp
    src/fddp.cpp
    src/constraint_penalty.cpp
    src/augmented_lagrangian.cpp
  DEPS mato::core)
