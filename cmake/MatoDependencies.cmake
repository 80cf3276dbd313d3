# Every dependency comes from a Debian package and is found the CMake way.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(CycloneDDS REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Ceres REQUIRED)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# urdfdom's config exports plain variables; wrap them in one imported target.
if(NOT TARGET mato_urdfdom)
  add_library(mato_urdfdom INTERFACE)
  target_include_directories(mato_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
  target_link_libraries(mato_urdfdom INTERFACE ${urdfdom_LIBRARIES})
  set_target_properties(mato_urdfdom PROPERTIES EXPORT_NAME urdfdom)  # in mato's package (MatoInstall.cmake)
endif()

# SCOTCH, the nested-dissection ordering MUMPS uses under Ipopt (Debian's MUMPS links it):
# the centroidal solver resets its random state before each solve, so a plan is reproducible.
find_path(MATO_SCOTCH_INCLUDE_DIR scotch.h PATH_SUFFIXES scotch REQUIRED)
find_library(MATO_SCOTCH_LIBRARY NAMES scotch REQUIRED)
