# mato::wholebody - Formulation 2 of the paper: whole-body trajectory optimisation by FDDP
# (docs/wholebody.md). Generic solver layer: state, action model, shooting problem, FDDP,
# executor. Whole-body layer: action models for contact / flight / impact nodes, costs and
# barriers, problem builder from a MotionSpec + CentroidalReference, Ceres warm start, outputs.
mato_add_library(wholebody
  SOURCES
    src/executor.cpp
    src/state.cpp
    src/multibody_state.cpp
    src/action_model.cpp
    src/shooting_problem.cpp
    src/fddp.cpp
    src/centroidal_derivatives.cpp
    src/centroidal_reference.cpp
    src/knot_cost.cpp
    src/knot_constraints.cpp
    src/augmented_lagrangian.cpp
    src/flight_step.cpp
    src/wholebody_actions.cpp
    src/wholebody_problem.cpp
    src/solution.cpp
    src/warm_start.cpp
    src/wholebody_solver.cpp
  DEPS mato::core mato::model mato::motion
  PRIVATE_DEPS Ceres::ceres)
