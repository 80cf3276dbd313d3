# mato-wbd: the whole-body worker of the planning services (docs/planning.md). The pieces live
# in a small static library so that tests can build them; main only parses and runs.
add_library(mato_wbd_service STATIC worker_config.cpp planner_gate.cpp wbd_worker.cpp)
target_compile_options(mato_wbd_service PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_wbd_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_wbd_service PUBLIC mato_planning_service mato_plan_iterations mato::consensus mato::dds_consensus)

mato_add_executable(mato-wbd SOURCES main.cpp DEPS mato_wbd_service mato_service_support)
