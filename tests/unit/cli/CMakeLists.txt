# tests of the mato command line: they run the real binary
mato_add_test(test_cli_model LABEL cli
  SOURCES test_cli_model.cpp cli_runner.cpp
  DEPS Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp mato_urdfdom)
target_compile_definitions(test_cli_model PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(test_cli_model mato)
# mato plan: --local runs the planner; the DDS path only meets an empty domain of its own.
mato_add_test(test_cli_plan LABEL cli SOURCES test_cli_plan.cpp cli_runner.cpp DEPS nlohmann_json::nlohmann_json
  ENV CYCLONEDDS_URI=file://${MATO_DEPLOY_DIR}/dds/loopback.xml MATO_DOMAIN_ID=34 TIMEOUT 240)
target_compile_definitions(test_cli_plan PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(test_cli_plan mato)
set_property(TEST test_cli_plan APPEND PROPERTY LABELS planning)
# mato check: hand-written plan files judged by the real binary (exit statuses 0 / 1 / 2).
mato_add_test(test_cli_check LABEL cli SOURCES test_cli_check.cpp cli_runner.cpp DEPS nlohmann_json::nlohmann_json)
target_compile_definitions(test_cli_check PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(test_cli_check mato)
# The argument conventions of mato and of every service (services/common/command_line.hpp).
mato_add_test(test_cli_arguments LABEL cli SOURCES test_cli_arguments.cpp cli_runner.cpp)
target_compile_definitions(test_cli_arguments PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>"
  MATO_CEN_EXE="$<TARGET_FILE:mato-cen>" MATO_WBD_EXE="$<TARGET_FILE:mato-wbd>" MATO_MPC_EXE="$<TARGET_FILE:mato-mpc>"
  MATO_SIM_EXE="$<TARGET_FILE:mato-sim>" MATO_GATEWAY_EXE="$<TARGET_FILE:mato-gateway>"
  MATO_PROJECT_VERSION="${PROJECT_VERSION}")
add_dependencies(test_cli_arguments mato mato-cen mato-wbd mato-mpc mato-sim mato-gateway)
# mato report on stores without plans: the store must exist, the page's header and tables.
mato_add_test(test_cli_report LABEL cli SOURCES test_cli_report.cpp cli_runner.cpp)
target_compile_definitions(test_cli_report PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(test_cli_report mato)
# mato view: the page's data against the plan and a real mato-sim log (domain 111).
mato_add_test(test_cli_view LABEL cli SOURCES test_cli_view.cpp view_inputs.cpp cli_runner.cpp
  DEPS nlohmann_json::nlohmann_json TIMEOUT 240)
target_compile_definitions(test_cli_view PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>" MATO_SIM_EXE="$<TARGET_FILE:mato-sim>")
add_dependencies(test_cli_view mato mato-sim)
# mato view's page in headless Chromium (Debian's chromium; deploy/mato-dev deps installs it):
# screenshots at two times and with the robot or the terrain hidden, read with libpng (domain 112).
find_program(MATO_CHROMIUM NAMES chromium chromium-browser)
if(NOT MATO_CHROMIUM)
  message(WARNING "chromium not found: test_cli_view_browser will fail until it is installed (deploy/mato-dev deps)")
  set(MATO_CHROMIUM "")
endif()
find_package(PNG REQUIRED)
mato_add_test(test_cli_view_browser LABEL cli
  SOURCES test_cli_view_browser.cpp headless_chromium.cpp png_image.cpp view_inputs.cpp cli_runner.cpp
  DEPS PNG::PNG TIMEOUT 300)
target_compile_definitions(test_cli_view_browser PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>"
  MATO_SIM_EXE="$<TARGET_FILE:mato-sim>" MATO_CHROMIUM="${MATO_CHROMIUM}")
add_dependencies(test_cli_view_browser mato mato-sim)
set_property(TEST test_cli_view_browser APPEND PROPERTY LABELS browser)
# mato plan's waits with no mato-cen on the domain (113) end at once with the reason.
mato_add_test(test_cli_plan_waits LABEL cli SOURCES test_cli_plan_waits.cpp cli_runner.cpp
  DEPS nlohmann_json::nlohmann_json ENV CYCLONEDDS_URI=file://${MATO_DEPLOY_DIR}/dds/loopback.xml MATO_DOMAIN_ID=113)
target_compile_definitions(test_cli_plan_waits PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(test_cli_plan_waits mato)
set_property(TEST test_cli_plan_waits APPEND PROPERTY LABELS planning)
# What mato report adds to Figs. 4 and 5 (services/cli/report_figures.cpp, compiled in).
mato_add_test(test_cli_report_figures LABEL cli
  SOURCES test_cli_report_figures.cpp ${PROJECT_SOURCE_DIR}/services/cli/report_figures.cpp DEPS mato::report)
target_include_directories(test_cli_report_figures PRIVATE ${PROJECT_SOURCE_DIR}/services/cli)
# The lines of mato status (services/cli/status_lines.cpp, compiled in; pure formatting).
mato_add_test(test_cli_status_lines LABEL cli
  SOURCES test_cli_status_lines.cpp ${PROJECT_SOURCE_DIR}/services/cli/status_lines.cpp DEPS mato::dds)
target_include_directories(test_cli_status_lines PRIVATE ${PROJECT_SOURCE_DIR}/services/cli)
