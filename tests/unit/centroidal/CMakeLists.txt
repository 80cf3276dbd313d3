# Tests of mato::centroidal (ctest -L centroidal).
mato_add_test(test_centroidal_math LABEL centroidal SOURCES test_math.cpp DEPS mato::centroidal)

mato_add_test(test_centroidal_derivatives LABEL centroidal SOURCES test_derivatives.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_twisting_jump LABEL centroidal SOURCES test_twisting_jump.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_gaits LABEL centroidal SOURCES test_gaits.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_parkour LABEL centroidal SOURCES test_parkour.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_reorientation LABEL centroidal SOURCES test_reorientation.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_bad_input LABEL centroidal SOURCES test_bad_input.cpp DEPS mato::centroidal)
mato_add_test(test_centroidal_ordering LABEL centroidal SOURCES test_ordering.cpp DEPS mato::centroidal)
