# Tests of mato::wholebody (ctest -L wholebody). The solver core has its own (tests/unit/ocp).
# Whole-body pieces against finite differences on the state manifold.
mato_add_test(test_wholebody_actions LABEL wholebody
  SOURCES test_actions.cpp
  DEPS mato::wholebody)

# The knot cost's named terms: each residual alone against finite differences
# (ocp::check_residual_jacobian), the terms of each knot kind, values adding up, the gradient.
mato_add_test(test_wholebody_knot_terms LABEL wholebody
  SOURCES test_knot_terms.cpp
  DEPS mato::wholebody)

# Knot constraints: rows against hand-computed geometry, Jacobians against finite differences,
# the augmented-Lagrangian term and multiplier update against their formulas.
mato_add_test(test_wholebody_constraints LABEL wholebody
  SOURCES test_constraints.cpp
  DEPS mato::wholebody)

# The twisting jump against a hand-built CEN-like reference (jump_reference.hpp).
mato_add_test(test_wholebody_jump LABEL wholebody
  SOURCES test_jump.cpp
  DEPS mato::wholebody mato::motion)

# Problem builder, reference checks, initial state, warm start, bad input.
mato_add_test(test_wholebody_problem LABEL wholebody
  SOURCES test_problem.cpp
  DEPS mato::wholebody mato::motion)

# Other motions: trot (two-foot stances, five touchdowns), zero-gravity limb waving.
mato_add_test(test_wholebody_gaits LABEL wholebody
  SOURCES test_gaits.cpp
  DEPS mato::wholebody mato::motion)

# The momentum-conserving flight step: exact momentum, consistency and bang-bang torques against
# a fine RK4 reference of the continuous dynamics (rk4_reference.hpp), next to Euler.
mato_add_test(test_wholebody_flight_step LABEL wholebody
  SOURCES test_flight_step.cpp
  DEPS mato::wholebody)

# The knot's constraint terms, each alone against finite differences (ocp::check_residual_jacobian),
# one ctest per constraint kind (test_wholebody_constraint_<kind>), and KnotConstraints' sets of
# terms by knot kind (test_wholebody_constraint_set). A filter that selects no test fails.
add_executable(test_wholebody_constraint_terms test_constraint_terms.cpp)
target_compile_options(test_wholebody_constraint_terms PRIVATE ${MATO_WARNINGS})
target_link_libraries(test_wholebody_constraint_terms PRIVATE mato::wholebody mato::motion
  GTest::gtest GTest::gtest_main)
target_compile_definitions(test_wholebody_constraint_terms PRIVATE
  MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}" MATO_BINARY_DIR="${CMAKE_BINARY_DIR}")
set(term_test "Kind/ConstraintTerm.JacobianMatchesFiniteDifferences")
foreach(kind friction liftoff_ramp force_step impulse_friction clearance touchdown foothold stance_speed
        final_orientation joint_position joint_velocity torque torque_speed)
  set(filter "${term_test}/${kind}")
  if(kind STREQUAL "stance_speed")
    string(APPEND filter ":${term_test}/stance_speed_terminal")
  endif()
  add_test(NAME test_wholebody_constraint_${kind}
    COMMAND test_wholebody_constraint_terms --gtest_brief=1 --gtest_filter=${filter})
  set_tests_properties(test_wholebody_constraint_${kind} PROPERTIES LABELS wholebody TIMEOUT 300
    FAIL_REGULAR_EXPRESSION " 0 tests from ")
endforeach()
add_test(NAME test_wholebody_constraint_set
  COMMAND test_wholebody_constraint_terms --gtest_brief=1
          --gtest_filter=KnotConstraintSet.*:LiftoffRampConstraint.*:ForceStepConstraint.*)
set_tests_properties(test_wholebody_constraint_set PROPERTIES LABELS wholebody TIMEOUT 300
  FAIL_REGULAR_EXPRESSION " 0 tests from ")
