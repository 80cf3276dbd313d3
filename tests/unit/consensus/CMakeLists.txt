# Tests of mato::consensus (ctest -L consensus), and the Table I program (not a test, not installed).
mato_add_test(test_consensus_policy LABEL consensus SOURCES test_policy.cpp DEPS mato::consensus)
mato_add_test(test_consensus_twisting_jump LABEL consensus SOURCES test_twisting_jump.cpp DEPS mato::consensus)
mato_add_test(test_consensus_reorientation LABEL consensus SOURCES test_reorientation.cpp DEPS mato::consensus)
mato_add_test(test_consensus_srbm_ik LABEL consensus SOURCES test_srbm_ik.cpp DEPS mato::consensus)
mato_add_test(test_consensus_bad_input LABEL consensus SOURCES test_bad_input.cpp DEPS mato::consensus)
mato_add_test(test_consensus_alternation LABEL consensus SOURCES test_alternation.cpp DEPS mato::consensus)
mato_add_test(test_consensus_wbd_only LABEL consensus SOURCES test_wbd_only.cpp DEPS mato::consensus mato::check)

add_executable(consensus_table_one table_one.cpp)
target_compile_options(consensus_table_one PRIVATE ${MATO_WARNINGS})
target_link_libraries(consensus_table_one PRIVATE mato::consensus nlohmann_json::nlohmann_json)
target_compile_definitions(consensus_table_one PRIVATE MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}")

