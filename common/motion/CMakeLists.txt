# mato::motion: motion specs, terrain, trajectories, consensus residuals. Pure data and queries.
mato_add_library(motion
  SOURCES
    src/legs.cpp
    src/contact_schedule.cpp
    src/terrain.cpp
    src/terrain_distance.cpp
    src/motion_spec.cpp
    src/motion_spec_yaml.cpp
    src/trajectory.cpp
    src/trajectory_json.cpp
    src/residuals.cpp
    src/motion_catalog.cpp
  DEPS mato::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
