cmake_minimum_required(VERSION 3.25)
project(mato VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Momentum-aware trajectory optimization and MPC for agile quadrupeds")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(MatoArch)
include(MatoDependencies)
include(MatoTargets)

enable_testing()
# Where tests and services find the shipped robot, motion and DDS files.
set(MATO_DEPLOY_DIR ${CMAKE_CURRENT_SOURCE_DIR}/deploy)

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(services)
add_subdirectory(tests)
include(MatoInstall)
