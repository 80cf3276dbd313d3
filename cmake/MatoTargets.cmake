# Helpers that give every mato library, service, test and benchmark the same shape.

set(MATO_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

# mato_add_library(<name> SOURCES ... [DEPS ...]) -> target mato_<name>, alias mato::<name>.
# Public headers live in common/<name>/include/mato/<name>/. Every such library is part of the
# development package (MatoInstall.cmake): installed with its headers, and exported as
# mato::<name> for find_package(mato).
function(mato_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(mato_${name} ${ARG_SOURCES})
  add_library(mato::${name} ALIAS mato_${name})
  set_target_properties(mato_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY MATO_LIBRARIES mato_${name})
  set_property(GLOBAL APPEND PROPERTY MATO_HEADER_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_include_directories(mato_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_compile_options(mato_${name} PRIVATE ${MATO_WARNINGS})
  target_link_libraries(mato_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# mato_add_service(<exe> SOURCES ... DEPS ...) -> an installed executable.
function(mato_add_executable exe)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${exe} ${ARG_SOURCES})
  target_compile_options(${exe} PRIVATE ${MATO_WARNINGS})
  target_link_libraries(${exe} PRIVATE ${ARG_DEPS})
  install(TARGETS ${exe} RUNTIME DESTINATION bin)
endfunction()

# mato_add_test(<name> LABEL <lib> SOURCES ... DEPS ... [ENV k=v ...] [TIMEOUT s])
# A GoogleTest binary registered with ctest as one test, labelled by library.
function(mato_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;DEPS;ENV" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${MATO_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}"
    MATO_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name} --gtest_brief=1)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT ${ARG_TIMEOUT})
  # SCOTCH on one thread: the CEN solves of a test order as mato-cen's do (ordering.hpp).
  set(environment SCOTCH_PTHREAD_NUMBER=1 ${ARG_ENV})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${environment}")
endfunction()

# mato_add_benchmark(bench_<lib> SOURCES ... DEPS ...): Google Benchmark binary, not a test.
function(mato_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_compile_options(${name} PRIVATE ${MATO_WARNINGS})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(${name} PRIVATE MATO_DEPLOY_DIR="${MATO_DEPLOY_DIR}")
  set_property(GLOBAL APPEND PROPERTY MATO_BENCHMARKS ${name})
endfunction()
