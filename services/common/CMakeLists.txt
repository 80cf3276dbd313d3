# The command-line conventions of every mato binary, mato's own included (command_line.hpp:
# --version, one-line argument errors, exit 2), with the version written at build time.
set(MATO_VERSION_SOURCE ${CMAKE_CURRENT_BINARY_DIR}/version_info.cpp)
set(MATO_VERSION_ARGS -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${MATO_VERSION_SOURCE}
    -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${CMAKE_SOURCE_DIR}/cmake/MatoVersionInfo.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} ${MATO_VERSION_ARGS})  # so that the source exists at configure time
add_custom_target(mato_version_info COMMAND ${CMAKE_COMMAND} ${MATO_VERSION_ARGS}
  BYPRODUCTS ${MATO_VERSION_SOURCE} COMMENT "git commit for --version" VERBATIM)
add_library(mato_command_line STATIC command_line.cpp state_directory.cpp ${MATO_VERSION_SOURCE})
add_dependencies(mato_command_line mato_version_info)
target_compile_options(mato_command_line PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_command_line PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_command_line PUBLIC CLI11::CLI11)

# What every service's main shares (start-up, shutdown, exit statuses), the SIGUSR1/SIGUSR2
# operator signals of mato-mpc and mato-sim, and the e-stop latch and arm requests of
# mato-gateway and mato-sim; not a library of computation, so not in common/.
add_library(mato_service_support STATIC service_main.cpp user_signals.cpp estop_latch.cpp)
target_compile_options(mato_service_support PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_service_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_service_support PUBLIC mato::core mato::dds mato::hardware mato_command_line)

# What the planning services share (mato-cen and mato-wbd): the robot catalogue of deploy/robots,
# the default process name <host>/<pid>, who sent a sample, throttled refusals and who may speak
# for a name. mato-cen's own pieces (its motion catalogue
# included) stay in services/cen, so mato-wbd links nothing of it.
add_library(mato_planning_service STATIC robot_catalog.cpp sender_cache.cpp refusal_log.cpp name_binding.cpp)
target_compile_options(mato_planning_service PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_planning_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_planning_service PUBLIC mato::model mato::motion mato::dds)

# A plan's iterations as PlanStatus carries them, one conversion each way: mato-cen writes them,
# `mato plan` reads them (plan_iterations.hpp); and the planner and weights a PlanRequest asks
# for, which `mato plan` writes and mato-cen and mato-wbd read (planner_choice.hpp).
add_library(mato_plan_iterations STATIC plan_iterations.cpp planner_choice.cpp)
target_compile_options(mato_plan_iterations PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_plan_iterations PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_plan_iterations PUBLIC mato::consensus mato::dds)
