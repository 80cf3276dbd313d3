# What `cmake --install` puts under the prefix (docs/deploy.md):
#   bin/                          mato, mato-sim, mato-mpc, mato-gateway, mato-cen, mato-wbd
#   share/mato/{robots,motions,dds,perturbations,config,env,systemd}
#   share/mato/security/init.sh   makes the DDS Security files (docs/deploy.md)
#   lib/systemd/system/           units and the three role targets
#   lib/sysusers.d/mato.conf      the service user
#   etc/mato/mato.env             (or /etc with prefix /usr) the sim-host environment, only if
#                                 none exists yet: an edited one is never overwritten
#   share/doc/mato/               the docs the units' Documentation= lines point at
# and the development package (component `development`, docs/deploy.md):
#   include/mato/<library>/       every library's headers; include/mato/msg/*.h from the IDL
#   lib/libmato_<library>.a       the libraries (static), exported as mato::<library>
#   share/mato/idl/mato/msg/      the IDL files
#   lib/cmake/mato/               the CMake package: find_package(mato), mato::wholebody, ...
# Units and environment files are written at install time, so that `--prefix` and DESTDIR
# (packaging) give paths for where the files finally live.
set(MATO_SERVICE_USER mato CACHE STRING "user the installed systemd units run the services as")

install(DIRECTORY deploy/robots deploy/motions deploy/dds deploy/perturbations DESTINATION share/mato)
# The services' configs (services/*/*.yaml) are written by MatoInstallUnits.cmake, with their
# source-tree paths (../../deploy/x) turned into the installed ones (../x).
install(PROGRAMS deploy/security/init.sh deploy/security/governance.sh deploy/security/permissions.sh
        DESTINATION share/mato/security)
install(FILES deploy/systemd/sim-host.conf DESTINATION share/mato/systemd)
install(FILES deploy/systemd/mato.sysusers DESTINATION lib/sysusers.d RENAME mato.conf)
install(DIRECTORY docs/ DESTINATION share/doc/mato)
install(CODE "
  set(MATO_SOURCE_DIR \"${CMAKE_CURRENT_SOURCE_DIR}\")
  set(MATO_SERVICE_USER \"${MATO_SERVICE_USER}\")
  include(\"${CMAKE_CURRENT_SOURCE_DIR}/cmake/MatoInstallUnits.cmake\")")

# The development package: find_package(mato) in a client's CMakeLists, then
# target_link_libraries(app mato::wholebody) (or any mato::<library>, mato::idl).
include(CMakePackageConfigHelpers)
get_property(mato_libraries GLOBAL PROPERTY MATO_LIBRARIES)
get_property(mato_header_dirs GLOBAL PROPERTY MATO_HEADER_DIRS)
list(REMOVE_DUPLICATES mato_header_dirs)
# mato_urdfdom wraps urdfdom's plain variables (MatoDependencies.cmake); the static libraries
# name it, so it goes along.
# A client compiles mato's (Eigen) headers as mato did: with another -march the same program
# holds two versions of Eigen's inline code and corrupts its heap (the client of
# deploy_install_dev aborted with "double free or corruption" built for the baseline against an
# x86-64-v3 mato). Installed interface only: mato's own build is unchanged.
target_compile_definitions(mato_core INTERFACE $<INSTALL_INTERFACE:EIGEN_MAX_ALIGN_BYTES=16>)
if(MATO_MARCH)
  target_compile_options(mato_core INTERFACE $<INSTALL_INTERFACE:-march=${MATO_MARCH}>)
endif()
install(TARGETS mato_idl mato_urdfdom ${mato_libraries} EXPORT mato-targets
        ARCHIVE DESTINATION lib COMPONENT development
        LIBRARY DESTINATION lib COMPONENT development)
foreach(dir IN LISTS mato_header_dirs)
  install(DIRECTORY ${dir}/ DESTINATION include COMPONENT development)
endforeach()
install(DIRECTORY common/hardware/emulator/include/ DESTINATION include COMPONENT development)
install(DIRECTORY ${PROJECT_BINARY_DIR}/idl/mato/msg DESTINATION include/mato COMPONENT development
        FILES_MATCHING PATTERN "*.h")
install(DIRECTORY idl/mato/msg DESTINATION share/mato/idl/mato COMPONENT development FILES_MATCHING PATTERN "*.idl")
install(EXPORT mato-targets NAMESPACE mato:: DESTINATION lib/cmake/mato COMPONENT development)
configure_package_config_file(cmake/mato-config.cmake.in ${PROJECT_BINARY_DIR}/mato-config.cmake
                              INSTALL_DESTINATION lib/cmake/mato PATH_VARS CMAKE_INSTALL_PREFIX)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mato-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mato-config.cmake ${PROJECT_BINARY_DIR}/mato-config-version.cmake
        DESTINATION lib/cmake/mato COMPONENT development)
