# mato::centroidal: Formulation 1 of the paper (centroidal trajectory optimisation) on Ipopt.
mato_add_library(centroidal
  SOURCES
    src/options.cpp
    src/rotation.cpp
    src/ellipsoid.cpp
    src/problem.cpp
    src/reference.cpp
    src/initial_guess.cpp
    src/solution.cpp
    src/linear_blocks.cpp
    src/nlp.cpp
    src/ipopt_adapter.cpp
    src/diagnosis.cpp
    src/ordering.cpp
    src/solve.cpp
    src/to_trajectory.cpp
  DEPS mato::core mato::model mato::motion
  PRIVATE_DEPS PkgConfig::IPOPT Ceres::ceres ${MATO_SCOTCH_LIBRARY})
target_include_directories(mato_centroidal SYSTEM PRIVATE ${MATO_SCOTCH_INCLUDE_DIR})
