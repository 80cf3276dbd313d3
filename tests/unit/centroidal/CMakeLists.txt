# Tests of mato::centroidal (ctest -L centroidal).
mato_add_test(test_centroidal_math LABEL centroidal SOURCES test_math.cpp DEPS mato::centroidal)

mato_add_test(test_centroidal_derivatives LABEL centroidal SOURCES test_derivatives.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_twisting_jump LABEL centroidal SOURCES test_twisting_jump.cpp DEPS mato::centroidal)
