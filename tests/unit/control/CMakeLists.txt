# Tests of mato::control (ctest -L control). Plans are built by hand (test_support): standing
# plans, plans rolled out through an independent copy of the discrete model, ballistic twists
# integrated from the model.
add_library(mato_control_test_support STATIC test_support.cpp contact_simulation.cpp)
target_include_directories(mato_control_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(mato_control_test_support PRIVATE ${MATO_WARNINGS})
target_compile_definitions(mato_control_test_support PUBLIC MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}")
target_link_libraries(mato_control_test_support PUBLIC mato::control)

mato_add_test(test_control LABEL control
  SOURCES
    test_orientation.cpp
    test_centroidal_dynamics.cpp
    test_condensing.cpp
    test_mpc_versus_ipopt.cpp
    test_mpc_reference.cpp
    test_prediction.cpp
    test_inverse_dynamics.cpp
    test_touchdown.cpp
    test_plan_hold.cpp
    test_plan_joint_reference.cpp
    test_stand.cpp
    test_baselines.cpp
    test_supervisor.cpp
    test_flight_twist.cpp
  DEPS mato::control mato_control_test_support PkgConfig::IPOPT)

# Its own binary: it interposes malloc to count allocations in a control tick.
mato_add_test(test_control_no_allocation LABEL control
  SOURCES test_no_allocation.cpp
  DEPS mato::control mato_control_test_support)

# The ranges a measured state must be in before the controller sees it (mato-mpc checks every
# RobotState against them).
mato_add_test(test_control_state_bounds LABEL control
  SOURCES test_state_bounds.cpp
  DEPS mato::control mato_control_test_support)
