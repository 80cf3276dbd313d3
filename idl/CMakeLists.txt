# DDS message definitions: the only contract between processes.
# idlc (CycloneDDS's C generator) turns each file into mato/msg/<name>.{h,c}.
set(MATO_IDL_FILES
  mato/msg/common.idl
  mato/msg/robot.idl
  mato/msg/estop.idl
  mato/msg/plan.idl
  mato/msg/trajectory.idl
  mato/msg/consensus.idl
  mato/msg/fleet.idl
  mato/msg/status.idl
  mato/msg/execution.idl
  mato/msg/sim.idl)

# "final" extensibility: every process is built from this one folder, and final types keep
# the fixed-size ones eligible for zero-copy transports (see docs/dds.md).
idlc_generate(TARGET mato_idl_sources
  FILES ${MATO_IDL_FILES}
  BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}
  INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}
  DEFAULT_EXTENSIBILITY final)

# idlc_generate gives an INTERFACE library whose sources every consumer would compile
# again; compile them once into a static library instead.
get_target_property(mato_idl_generated mato_idl_sources INTERFACE_SOURCES)
add_library(mato_idl STATIC ${mato_idl_generated})
add_library(mato::idl ALIAS mato_idl)
add_dependencies(mato_idl mato_idl_sources_generate)
target_include_directories(mato_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}> $<INSTALL_INTERFACE:include>)
set_target_properties(mato_idl PROPERTIES EXPORT_NAME idl)
target_link_libraries(mato_idl PUBLIC CycloneDDS::ddsc)
