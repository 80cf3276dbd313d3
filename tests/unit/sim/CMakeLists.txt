# Tests of mato::sim (ctest -L sim): ODE against mato::model, physics laws, terrain, commands.
mato_add_test(test_sim LABEL sim
  SOURCES
    test_world_state.cpp
    test_dynamics.cpp
    test_conservation.cpp
    test_contact.cpp
    test_motor.cpp
    test_command.cpp
    test_terrain_solids.cpp
    test_terrain_distance.cpp
    test_determinism.cpp
    test_spawn_log_config.cpp
    test_perturbation.cpp
  DEPS mato::sim mato::model mato::motion)

# mato-sim's service pieces (config file, conversions, pacer).
mato_add_test(test_sim_service LABEL sim
  SOURCES test_service.cpp
  DEPS mato_sim_service)
target_compile_definitions(test_sim_service PRIVATE MATO_SERVICE_DIR="${CMAKE_SOURCE_DIR}/services/sim")
