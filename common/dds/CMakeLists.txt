# mato::dds: RAII C++ over the Cyclone DDS C API, QoS profiles, sample validation, and
# conversions between IDL samples and mato::motion types. The only library that knows DDS.
mato_add_library(dds
  SOURCES
    src/entity.cpp
    src/qos.cpp
    src/domain.cpp
    src/participant.cpp
    src/security.cpp
    src/unverified_participants.cpp
    src/announced.cpp
    src/intruder_watch.cpp
    src/listener.cpp
    src/writer.cpp
    src/reader.cpp
    src/origin.cpp
    src/waitset.cpp
    src/signal_stop.cpp
    src/validate_common.cpp
    src/validate_robot.cpp
    src/validate_plan.cpp
    src/validate_trajectory.cpp
    src/validate_consensus.cpp
    src/validate_fleet.cpp
    src/validate_status.cpp
    src/validate_sim.cpp
    src/validate_execution.cpp
    src/convert_robot.cpp
    src/convert_trajectory.cpp
    src/convert_plan.cpp
    src/convert_execution.cpp
  DEPS mato::core mato::idl mato::motion CycloneDDS::ddsc Threads::Threads)

# Cyclone's DDS Security plugins (security.cpp loads them by path): Debian's libddsc0debian
# puts them in a directory of their own, which is not on the loader's path.
find_path(MATO_DDS_SECURITY_PLUGIN_DIR libdds_security_auth.so
  PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libddsc0debian /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}
        /usr/local/lib /usr/lib
  NO_DEFAULT_PATH
  DOC "directory of libdds_security_{auth,ac,crypto}.so")
if(NOT MATO_DDS_SECURITY_PLUGIN_DIR)
  message(FATAL_ERROR "Cyclone DDS Security plugins (libdds_security_auth.so) not found: install libddsc0debian")
endif()
set_source_files_properties(src/security.cpp PROPERTIES
  COMPILE_DEFINITIONS "MATO_DDS_SECURITY_PLUGIN_DIR=\"${MATO_DDS_SECURITY_PLUGIN_DIR}\"")

# The consensus references <-> the solvers' own types (convert_consensus.hpp). Separate so that
# mato::dds does not link the solvers; the planning services and their tests use it.
mato_add_library(dds_consensus
  SOURCES src/convert_consensus.cpp
  DEPS mato::dds mato::centroidal mato::wholebody)
