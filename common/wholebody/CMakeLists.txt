# mato::wholebody - Formulation 2 of the paper: whole-body trajectory optimisation by FDDP
# (docs/wholebody.md), on the generic optimal-control core mato::ocp (docs/ocp.md): the
# floating-base state, action models for contact / flight / impact nodes, costs and
# constraints, problem builder from a MotionSpec + CentroidalReference, Ceres warm start, outputs.
mato_add_library(wholebody
  SOURCES
    src/multibody_state.cpp
    src/centroidal_derivatives.cpp
    src/centroidal_reference.cpp
    src/knot_shared.cpp
    src/centroidal_residuals.cpp
    src/feet_residual.cpp
    src/state_residuals.cpp
    src/force_residuals.cpp
    src/knot_cost.cpp
    src/friction_constraint.cpp
    src/liftoff_ramp_constraint.cpp
    src/force_step_constraint.cpp
    src/clearance_constraint.cpp
    src/touchdown_constraint.cpp
    src/foothold_constraint.cpp
    src/stance_speed_constraint.cpp
    src/final_orientation_constraint.cpp
    src/joint_bounds.cpp
    src/torque_speed_constraint.cpp
    src/knot_constraints.cpp
    src/constrained_wholebody_problem.cpp
    src/semi_implicit_euler.cpp
    src/flight_step.cpp
    src/wholebody_actions.cpp
    src/wholebody_problem.cpp
    src/solution.cpp
    src/warm_start.cpp
    src/wholebody_solver.cpp
  DEPS mato::core mato::ocp mato::model mato::motion
  PRIVATE_DEPS Ceres::ceres)
