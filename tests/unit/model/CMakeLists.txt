# Tests of mato::model (ctest -L model). Each file checks the algorithms against something
# independent of them: finite differences through forward kinematics and integrate(),
# algebraic identities, conservation laws and hand-computed values.
mato_add_test(test_model LABEL model
  SOURCES
    test_loader.cpp
    test_loader_bounds.cpp
    test_configuration.cpp
    test_kinematics.cpp
    test_dynamics.cpp
    test_centroidal.cpp
    test_contact.cpp
    test_no_allocation.cpp
  DEPS mato::model)
target_compile_definitions(test_model PRIVATE MATO_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# The Jet instantiation is compiled on its own: it pulls in every template definition.
mato_add_test(test_model_autodiff LABEL model
  SOURCES test_autodiff.cpp
  DEPS mato::model Ceres::ceres)
target_compile_definitions(test_model_autodiff PRIVATE
  MATO_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Analytic derivatives (forward, contact and impulse dynamics) against finite differences.
mato_add_test(test_model_derivatives LABEL model
  SOURCES test_derivatives_rnea.cpp test_derivatives_dynamics.cpp test_derivatives_autodiff.cpp
  DEPS mato::model Ceres::ceres)
target_compile_definitions(test_model_derivatives PRIVATE
  MATO_MODEL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
