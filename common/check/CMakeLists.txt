# mato::check - an independent judge of plans: re-derives dynamics, contacts, forces and joint
# limits of a Trajectory from the robot model by its own code path (docs/check.md).
mato_add_library(check
  SOURCES
    src/report.cpp
    src/check_model.cpp
    src/terrain_distance.cpp
    src/kinematics.cpp
    src/dynamics_checks.cpp
    src/impulse_checks.cpp
    src/contact_checks.cpp
    src/force_checks.cpp
    src/joint_checks.cpp
    src/check.cpp
  DEPS mato::core mato::model mato::motion)
