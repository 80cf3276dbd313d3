# Tests of mato::sim (ctest -L sim): ODE against mato::model, physics laws, terrain, commands.
mato_add_test(test_sim LABEL sim
  SOURCES
    test_world_state.cpp
    test_dynamics.cpp
    test_conservation.cpp
    test_contact.cpp
  DEPS mato::sim mato::model mato::motion)
