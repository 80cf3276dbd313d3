# mato-mpc: the online controller behind DDS (docs/control.md). The pieces live in a small
# static library so that tests can build them; main only parses and runs.
add_library(mato_mpc_service STATIC service_config.cpp mailboxes.cpp operator_signals.cpp start_conditions.cpp
  watched_writers.cpp mpc_service.cpp)
target_compile_options(mato_mpc_service PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_mpc_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mato_mpc_service PUBLIC mato::control mato::estimation mato::dds mato_service_support)

mato_add_executable(mato-mpc SOURCES main.cpp DEPS mato_mpc_service CLI11::CLI11)
