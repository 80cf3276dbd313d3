# Multi-process tests over real DDS on the loopback profile. The gtest binaries spawn
# mato_dds_peer (fork/exec) as the other processes; each test has its own domain id.
add_library(mato_system_test_support STATIC child_process.cpp test_data.cpp)
target_compile_options(mato_system_test_support PRIVATE ${MATO_WARNINGS})
target_include_directories(mato_system_test_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests/unit/dds)
target_link_libraries(mato_system_test_support PUBLIC mato::dds)

# A test helper, not a product: not installed.
add_executable(mato_dds_peer peer.cpp)
target_compile_options(mato_dds_peer PRIVATE ${MATO_WARNINGS})
target_link_libraries(mato_dds_peer PRIVATE mato_system_test_support CLI11::CLI11)

set(MATO_DDS_LOOPBACK "CYCLONEDDS_URI=file://${MATO_DEPLOY_DIR}/dds/loopback.xml")
function(mato_add_system_test name domain_id)
  mato_add_test(${name} LABEL system SOURCES ${name}.cpp DEPS mato_system_test_support
    ENV ${MATO_DDS_LOOPBACK} MATO_DOMAIN_ID=${domain_id} TIMEOUT 240)
  target_compile_definitions(${name} PRIVATE MATO_PEER_EXECUTABLE="$<TARGET_FILE:mato_dds_peer>")
  add_dependencies(${name} mato_dds_peer)
endfunction()

mato_add_system_test(test_system_trajectory_late_joiner 21)
mato_add_system_test(test_system_state_stream 22)
mato_add_system_test(test_system_discovery 23)

# mato-sim over DDS in lock-step (owned by the sim library's tests).
mato_add_system_test(sim_system_lockstep 45)
target_link_libraries(sim_system_lockstep PRIVATE mato_sim_service)
target_compile_definitions(sim_system_lockstep PRIVATE MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
add_dependencies(sim_system_lockstep mato-sim)
set_property(TEST sim_system_lockstep APPEND PROPERTY LABELS sim)
# mato-sim's operator interface (sim_control / sim_status, e-stop latch) and its command watchdog.
foreach(test_and_domain "sim_system_control;46" "sim_system_watchdog;47")
  list(GET test_and_domain 0 name)
  list(GET test_and_domain 1 domain)
  mato_add_system_test(${name} ${domain})
  target_link_libraries(${name} PRIVATE mato::model)
  target_compile_definitions(${name} PRIVATE MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
  add_dependencies(${name} mato-sim)
  set_property(TEST ${name} APPEND PROPERTY LABELS sim)
endforeach()

# mato-sim's arming and persisted e-stop latch, against the mato CLI (docs/safety.md).
mato_add_system_test(sim_system_arming 36)
target_link_libraries(sim_system_arming PRIVATE mato::model)
target_compile_definitions(sim_system_arming PRIVATE MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>"
                                                     MATO_CLI_EXECUTABLE="$<TARGET_FILE:mato>")
add_dependencies(sim_system_arming mato-sim mato)
set_property(TEST sim_system_arming APPEND PROPERTY LABELS sim)

# mato-gateway (docs/gateway.md): the tests start the binary themselves.
foreach(test_and_domain "test_system_gateway_safety;57" "test_system_gateway_inspect;58")
  list(GET test_and_domain 0 name)
  list(GET test_and_domain 1 domain)
  mato_add_system_test(${name} ${domain})
  target_compile_definitions(${name} PRIVATE MATO_GATEWAY_EXECUTABLE="$<TARGET_FILE:mato-gateway>"
                                             MATO_CLI_EXECUTABLE="$<TARGET_FILE:mato>")
  target_link_libraries(${name} PRIVATE mato::model nlohmann_json::nlohmann_json)
  add_dependencies(${name} mato-gateway mato)
endforeach()

# mato-gateway names writers of JointCommand / ArmRequest it does not expect (issue 23): the
# real mato-mpc is not one, a stranger is.
mato_add_system_test(test_system_gateway_intruders 151)
target_compile_definitions(test_system_gateway_intruders PRIVATE MATO_GATEWAY_EXECUTABLE="$<TARGET_FILE:mato-gateway>"
                                                                 MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>")
add_dependencies(test_system_gateway_intruders mato-gateway mato-mpc)
set_property(TEST test_system_gateway_intruders APPEND PROPERTY LABELS gateway)
# mato-mpc names strangers writing ExecutionRequest; the mato CLI is none (docs/safety.md).
mato_add_system_test(mpc_system_intruders 152)
target_compile_definitions(mpc_system_intruders PRIVATE MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>"
                                                        MATO_CLI_EXE="$<TARGET_FILE:mato>")
add_dependencies(mpc_system_intruders mato-mpc mato)
set_property(TEST mpc_system_intruders APPEND PROPERTY LABELS control)
# mato-mpc (docs/control.md): the test is the robot and the planner; it starts the binary.
mato_add_system_test(mpc_system_service 61)
target_compile_definitions(mpc_system_service PRIVATE MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>")
target_link_libraries(mpc_system_service PRIVATE mato_control_test_support)
add_dependencies(mpc_system_service mato-mpc)
set_property(TEST mpc_system_service APPEND PROPERTY LABELS control)
# mato-mpc's checks of every RobotState before the controller (NaN, out of range, bad streams).
mato_add_system_test(mpc_system_state_check 37)
target_compile_definitions(mpc_system_state_check PRIVATE MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>")
target_link_libraries(mpc_system_state_check PRIVATE mato_control_test_support)
add_dependencies(mpc_system_state_check mato-mpc)
set_property(TEST mpc_system_state_check APPEND PROPERTY LABELS control)
# mato-mpc with mato-sim in closed loop.
mato_add_system_test(mpc_system_sim_loop 62)
target_compile_definitions(mpc_system_sim_loop PRIVATE MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>"
                                                      MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
target_link_libraries(mpc_system_sim_loop PRIVATE mato_control_test_support)
add_dependencies(mpc_system_sim_loop mato-mpc mato-sim)
set_property(TEST mpc_system_sim_loop APPEND PROPERTY LABELS control)

# Planned maneuvers flown by mato-mpc on mato-sim, both on the lock-step clock
# (flight_support.hpp; docs/control.md). The plans are made in-process by mato::consensus; the
# simulator's log is read back and tracked by mato::report.
add_library(mato_flight_test_support STATIC flight_support.cpp)
target_compile_options(mato_flight_test_support PRIVATE ${MATO_WARNINGS})
target_compile_definitions(mato_flight_test_support PUBLIC MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}"
  MATO_BINARY_DIR="${CMAKE_BINARY_DIR}" MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>"
  MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
target_link_libraries(mato_flight_test_support PUBLIC mato_system_test_support mato::consensus mato::report GTest::gtest)
foreach(test_and_domain "flight_twisting_jump;63" "flight_zero_g;64" "flight_trot;65" "flight_fault;66"
                        "flight_canter;90")
  list(GET test_and_domain 0 name)
  list(GET test_and_domain 1 domain)
  mato_add_system_test(${name} ${domain})
  target_link_libraries(${name} PRIVATE mato_flight_test_support)
  add_dependencies(${name} mato-mpc mato-sim)
  set_property(TEST ${name} APPEND PROPERTY LABELS control flight)
  set_property(TEST ${name} PROPERTY SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endforeach()
# Two canters planned in-process (20-40 s each under ctest -j2) and flown.
set_tests_properties(flight_canter PROPERTIES TIMEOUT 420)

# mato-cen + mato-wbd + mato plan (docs/planning.md): the tests start the binaries themselves.
function(mato_add_planner_test name domain labels)
  mato_add_system_test(${name} ${domain})
  target_compile_definitions(${name} PRIVATE MATO_CEN_EXECUTABLE="$<TARGET_FILE:mato-cen>"
    MATO_WBD_EXECUTABLE="$<TARGET_FILE:mato-wbd>" MATO_CLI_EXECUTABLE="$<TARGET_FILE:mato>")
  target_link_libraries(${name} PRIVATE mato::dds_consensus nlohmann_json::nlohmann_json)
  add_dependencies(${name} mato-cen mato-wbd mato)
  set_property(TEST ${name} APPEND PROPERTY LABELS "${labels}")
endfunction()
mato_add_planner_test(planner_pipeline 31 planning)
mato_add_planner_test(planner_worker_failure 32 planning)
# No worker on the roster: the status says so, a late worker takes the plan, mato plan's
# --worker-wait ends at once with the reason (issue 24).
mato_add_planner_test(planner_no_worker 130 planning)
mato_add_planner_test(planner_requests 33 planning)
# --planner and --weights over DDS (issue 26); 214: ids above 232 are not Cyclone's.
mato_add_planner_test(planner_kinds 214 planning)
# A cancel during a long WBD solve ends it within 0.5 s (timed: not beside a CPU-bound test).
mato_add_planner_test(planner_cancel 41 planning)
set_property(TEST planner_cancel PROPERTY RUN_SERIAL TRUE)
# Quotas and floods of plan ids (issue 23): a client's share of the queue, the iteration cap;
# finished plans unregistered, so memory and late-joiner history stay flat.
mato_add_planner_test(planner_quotas 93 planning)
mato_add_planner_test(planner_flood 94 planning)
# CentroidalReferences from a participant that is no mato-cen: mato-wbd solves none (issue 23).
mato_add_planner_test(planner_worker_forged 150 planning)
# The planner fleet (several mato-cen on one domain): claims and failover. Heartbeats and claim
# windows are timed: not beside another CPU-bound test.
# planner_fleet_forged: claims and heartbeats written by a participant that is no mato-cen.
foreach(test_and_domain "planner_fleet;38" "planner_fleet_failover;39" "planner_fleet_forged;100")
  list(GET test_and_domain 0 name)
  list(GET test_and_domain 1 domain)
  mato_add_planner_test(${name} ${domain} "planning;fleet")
  set_property(TEST ${name} PROPERTY RUN_SERIAL TRUE)
endforeach()
# Starting and aborting plans over mato/execution_request.
mato_add_system_test(mpc_system_execution 67)
target_compile_definitions(mpc_system_execution PRIVATE MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>"
                                                       MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
target_link_libraries(mpc_system_execution PRIVATE mato_control_test_support)
add_dependencies(mpc_system_execution mato-mpc mato-sim)
set_property(TEST mpc_system_execution APPEND PROPERTY LABELS control)

# A SIGKILL at a plan's first tracking command: the id is already on disk, a restart refuses it.
mato_add_system_test(mpc_system_crash_start 141)
target_compile_definitions(mpc_system_crash_start PRIVATE MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>"
                                                         MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
target_link_libraries(mpc_system_crash_start PRIVATE mato_control_test_support)
add_dependencies(mpc_system_crash_start mato-mpc mato-sim)
set_property(TEST mpc_system_crash_start APPEND PROPERTY LABELS control)

# Deployment (docs/deploy.md): every service speaks systemd's notify protocol, and the
# installed units, env files and binaries fit together.
mato_add_system_test(test_system_notify 71)
target_compile_definitions(test_system_notify PRIVATE
  MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>" MATO_GATEWAY_EXECUTABLE="$<TARGET_FILE:mato-gateway>"
  MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>" MATO_CEN_EXECUTABLE="$<TARGET_FILE:mato-cen>"
  MATO_WBD_EXECUTABLE="$<TARGET_FILE:mato-wbd>")
add_dependencies(test_system_notify mato-sim mato-gateway mato-mpc mato-cen mato-wbd)
add_test(NAME deploy_install_verify
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy_install_verify.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_install_verify PROPERTIES LABELS "system;deploy" TIMEOUT 120
  ENVIRONMENT "MATO_DEPLOY_TEST_DOMAIN=72")
# The paths the installed configs and env files name exist under the prefix; installed mato-cen
# refuses to start without its motions directory.
add_test(NAME deploy_install_paths
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy_install_paths.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_install_paths PROPERTIES LABELS "system;deploy" TIMEOUT 120
  ENVIRONMENT "MATO_DEPLOY_TEST_DOMAIN=83")
# The development package (issue 24): installed from this build tree into a fresh prefix, a
# client found by find_package(mato) and linked with mato::wholebody builds and runs.
add_test(NAME deploy_install_dev
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deploy_install_dev.sh ${CMAKE_BINARY_DIR})
set_tests_properties(deploy_install_dev PROPERTIES LABELS "system;deploy" TIMEOUT 180)
# Robot side and workstation side in two network namespaces over a veth pair, each with its own
# Cyclone profile; skipped (77) where namespaces cannot be made.
add_test(NAME two_host COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/two_host.sh ${CMAKE_BINARY_DIR} ${MATO_DEPLOY_DIR} 73)
set_tests_properties(two_host PROPERTIES LABELS "system;deploy" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The planner fleet across that kind of link: a mato-cen and a mato-wbd in each namespace.
add_test(NAME fleet_two_host COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fleet_two_host.sh ${CMAKE_BINARY_DIR} ${MATO_DEPLOY_DIR} 74)
set_tests_properties(fleet_two_host PROPERTIES LABELS "system;planning;fleet" TIMEOUT 300 SKIP_RETURN_CODE 77)

# mato execute --plan FILE against mato-sim + mato-mpc (the real binaries, lock-step clock).
mato_add_system_test(cli_system_execute 68)
target_sources(cli_system_execute PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/cli/cli_runner.cpp)
target_include_directories(cli_system_execute PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/cli)
target_compile_definitions(cli_system_execute PRIVATE MATO_CLI_EXE="$<TARGET_FILE:mato>"
  MATO_MPC_EXECUTABLE="$<TARGET_FILE:mato-mpc>" MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
target_link_libraries(cli_system_execute PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_system_execute mato mato-mpc mato-sim)
set_property(TEST cli_system_execute APPEND PROPERTY LABELS cli control)

# Every shipped motion planned and judged by mato check (issue-independent physics: dynamics
# residual of every knot interval, contacts, friction, impulses, limits).
foreach(motion twisting_jump canter canter_stop canter_from_rest parkour zero_g_reorientation trot
               trot_walk trot_5s canter_a1 parkour_a1 zero_g_reorientation_a1)
  add_test(NAME plan_check_${motion}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plan_and_check.sh $<TARGET_FILE:mato> ${MATO_DEPLOY_DIR}
            ${motion} ${CMAKE_CURRENT_BINARY_DIR}/plan_check/${motion})
  set_tests_properties(plan_check_${motion} PROPERTIES LABELS "system;planning;check" TIMEOUT 300
                       FIXTURES_SETUP plan_${motion})
endforeach()

# Table I guarded (issue 26): the residuals of the four Table I plans that plan_check_<motion>
# made stay under the bounds recorded in table_one_bounds.txt (measured figure + 10 %).
foreach(motion twisting_jump canter parkour zero_g_reorientation)
  add_test(NAME paper_table_one_${motion}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_table_one.sh ${CMAKE_CURRENT_SOURCE_DIR}/table_one_bounds.txt
            ${motion} ${CMAKE_CURRENT_BINARY_DIR}/plan_check/${motion}/plan.txt)
  set_tests_properties(paper_table_one_${motion} PROPERTIES LABELS "paper;planning" TIMEOUT 30
                       FIXTURES_REQUIRED plan_${motion})
endforeach()

# The paper's claim with one set of weights in both runs (issue 26, WeightPolicy::Paper): the
# alternating plan's residuals are below the hierarchical one's. The motions whose specs set
# tracking weights of their own (for the others the policies plan the same); the parkour's
# orientation residual does not fall (docs/RESULTS.md), so it is not among them.
foreach(motion canter zero_g_reorientation)
  add_test(NAME paper_weights_claim_${motion}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paper_weights_claim.sh $<TARGET_FILE:mato> ${MATO_DEPLOY_DIR}
            ${motion} ${CMAKE_CURRENT_BINARY_DIR}/paper_weights/${motion})
  set_tests_properties(paper_weights_claim_${motion} PROPERTIES LABELS "paper;planning" TIMEOUT 120)
endforeach()

# mato campaign (docs/cli.md): perturbed flights of mato-sim + mato-mpc pairs, one DDS domain
# each (190..), started by the CLI; the test checks the table against the trials' logs.
mato_add_system_test(campaign_system 96)  # 74 is fleet_two_host's
target_compile_definitions(campaign_system PRIVATE MATO_CLI_EXECUTABLE="$<TARGET_FILE:mato>")
target_link_libraries(campaign_system PRIVATE mato::report mato::model nlohmann_json::nlohmann_json)
add_dependencies(campaign_system mato mato-sim mato-mpc)
set_property(TEST campaign_system APPEND PROPERTY LABELS campaign)
set_property(TEST campaign_system PROPERTY TIMEOUT 180)

# DDS Security (docs/dds.md): the services secured by the files of deploy/security/init.sh,
# against unauthenticated, self-made, unpermitted and permitted participants (security_client).
add_executable(mato_security_client security_client.cpp)
target_compile_options(mato_security_client PRIVATE ${MATO_WARNINGS})
target_link_libraries(mato_security_client PRIVATE mato::dds CLI11::CLI11)
mato_add_system_test(security_system 81)
target_compile_definitions(security_system PRIVATE MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}"
  MATO_BINARY_DIR="${CMAKE_BINARY_DIR}" MATO_SECURITY_CLIENT_EXECUTABLE="$<TARGET_FILE:mato_security_client>"
  MATO_GATEWAY_EXECUTABLE="$<TARGET_FILE:mato-gateway>" MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>"
  MATO_CEN_EXECUTABLE="$<TARGET_FILE:mato-cen>")
add_dependencies(security_system mato_security_client mato-gateway mato-sim mato-cen)
set_property(TEST security_system APPEND PROPERTY LABELS security)
