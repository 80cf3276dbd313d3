# mato::model - URDF -> Model + Data, spatial algebra, kinematics, dynamics (docs/model.md).
# Algorithms are templates defined in include/mato/model/impl/*.hxx; each src/<algo>.cpp
# instantiates them for double so users compile only declarations.
find_library(MATO_TINYXML_LIBRARY tinyxml REQUIRED)

mato_add_library(model
  SOURCES
    src/robot_config.cpp
    src/urdf_structure.cpp
    src/inertia_check.cpp
    src/urdf_loader.cpp
    src/configuration.cpp
    src/kinematics.cpp
    src/jacobian.cpp
    src/center_of_mass.cpp
    src/rnea.cpp
    src/crba.cpp
    src/centroidal.cpp
    src/cholesky.cpp
    src/forward_dynamics.cpp
    src/contact_dynamics.cpp
    src/derivatives_rnea.cpp
    src/derivatives_dynamics.cpp
  DEPS mato::core
  PRIVATE_DEPS mato_urdfdom ${MATO_TINYXML_LIBRARY})
