# the mato command line: one Command per subcommand (see command.hpp)
mato_add_executable(mato
  SOURCES main.cpp deploy_dir.cpp model_command.cpp model_eval.cpp
          report_command.cpp report_page.cpp report_store.cpp execute_command.cpp
          check_command.cpp check_report_json.cpp plan_file.cpp plan_file_check.cpp
  DEPS mato::model mato::report mato::consensus mato::check mato_command_line nlohmann_json::nlohmann_json)
target_include_directories(mato PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mato PRIVATE MATO_SOURCE_DEPLOY_DIR="${MATO_DEPLOY_DIR}")
# mato plan (plan_command.hpp): the DDS client and the in-process planner.
target_sources(mato PRIVATE plan_id.cpp plan_command.cpp plan_command_remote.cpp plan_command_local.cpp plan_command_output.cpp)
target_link_libraries(mato PRIVATE mato::consensus mato::dds)
# mato campaign: perturbed flights of mato-sim and mato-mpc as child processes.
target_sources(mato PRIVATE subprocess.cpp campaign_flight.cpp campaign_table.cpp campaign_command.cpp)
# mato estop / arm / status: the operator's requests and every service's status over DDS.
target_sources(mato PRIVATE estop_command.cpp arm_command.cpp status_command.cpp status_lines.cpp)
