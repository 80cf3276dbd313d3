# the mato command line: one Command per subcommand (see command.hpp)
mato_add_executable(mato
  SOURCES main.cpp deploy_dir.cpp model_command.cpp model_eval.cpp
          report_command.cpp report_figures.cpp report_page.cpp report_store.cpp execute_command.cpp
          check_command.cpp check_report_json.cpp plan_file.cpp plan_file_check.cpp
  DEPS mato::model mato::report mato::consensus mato::check mato_command_line nlohmann_json::nlohmann_json)
target_include_directories(mato PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mato PRIVATE MATO_SOURCE_DEPLOY_DIR="${MATO_DEPLOY_DIR}")
# mato plan (plan_command.hpp): the DDS client and the in-process planner.
target_sources(mato PRIVATE plan_id.cpp plan_command.cpp plan_command_remote.cpp plan_command_local.cpp plan_command_output.cpp)
target_link_libraries(mato PRIVATE mato::consensus mato::dds mato_plan_iterations)
# mato campaign: perturbed flights of mato-sim and mato-mpc as child processes.
target_sources(mato PRIVATE subprocess.cpp campaign_flight.cpp campaign_table.cpp campaign_figures.cpp campaign_command.cpp)
# The perturbation file is read as mato-sim reads it (its loader, not its ODE world).
target_link_libraries(mato PRIVATE mato::sim)
# mato estop / arm / status: the operator's requests and every service's status over DDS.
target_sources(mato PRIVATE estop_command.cpp arm_command.cpp status_command.cpp status_lines.cpp)
# mato view: 3D replays in the browser. three.js is Debian's libjs-three, copied next to the
# viewer's own scripts into <build>/share/mato/web (installed as share/mato/web).
target_sources(mato PRIVATE robot_visuals.cpp view_tracks.cpp view_scene.cpp view_build.cpp
               view_page.cpp view_command.cpp)
target_link_libraries(mato PRIVATE mato::centroidal mato_urdfdom)
find_file(MATO_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(MATO_THREE_ORBIT_CONTROLS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls NO_DEFAULT_PATH)
if(NOT MATO_THREE_JS OR NOT MATO_THREE_ORBIT_CONTROLS)
  message(FATAL_ERROR "mato view needs three.js from Debian's libjs-three (deploy/mato-dev deps installs it)")
endif()
set(MATO_WEB_BUILD_DIR ${CMAKE_BINARY_DIR}/share/mato/web)
set(mato_web_files)
foreach(source ${MATO_THREE_JS} ${MATO_THREE_ORBIT_CONTROLS} ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.js
               ${CMAKE_CURRENT_SOURCE_DIR}/web/viewer.css)
  get_filename_component(name ${source} NAME)
  add_custom_command(OUTPUT ${MATO_WEB_BUILD_DIR}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${source} ${MATO_WEB_BUILD_DIR}/${name} DEPENDS ${source})
  list(APPEND mato_web_files ${MATO_WEB_BUILD_DIR}/${name})
endforeach()
add_custom_target(mato_web ALL DEPENDS ${mato_web_files})
add_dependencies(mato mato_web)
target_compile_definitions(mato PRIVATE MATO_BUILD_WEB_DIR="${MATO_WEB_BUILD_DIR}")
install(FILES ${mato_web_files} DESTINATION share/mato/web)
