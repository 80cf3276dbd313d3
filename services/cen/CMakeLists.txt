# mato-cen: the planning front (docs/planning.md). The pieces live in a small static library so
# that tests can build them; main only parses and runs.
add_library(mato_cen_service STATIC motion_catalog.cpp cen_config.cpp plan_book.cpp worker_roster.cpp answer_box.cpp rendezvous.cpp
  claim_ledger.cpp planner_roster.cpp parked_claims.cpp fleet.cpp
  status_board.cpp remote_wholebody.cpp request_limits.cpp cen_service.cpp)
target_compile_options(mato_cen_service PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_cen_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_cen_service PUBLIC mato_planning_service mato_plan_iterations mato::consensus mato::dds_consensus)

mato_add_executable(mato-cen SOURCES main.cpp DEPS mato_cen_service mato_service_support)
