# Instruction set of the build. The planners' hot loops (rigid-body derivatives, the FDDP Riccati
# pass, the CEN callbacks) are dense 18x18 / 36x36 linear algebra, about 25 % faster per FDDP
# iteration with AVX2 + FMA than with the x86-64 baseline (bench_wholebody).
#
#   MATO_ARCH=auto      (default) x86-64-v3 (AVX2, FMA) when building natively on a CPU that has
#                       them; the baseline otherwise (e.g. the Mini Cheetah's UP board, an Atom
#                       without AVX, builds its own baseline binaries).
#   MATO_ARCH=baseline  the compiler's default target: binaries that run on any x86-64 (packages).
#   MATO_ARCH=<name>    -march=<name>, e.g. x86-64-v3 when building for another machine.
#
# EIGEN_MAX_ALIGN_BYTES=16 keeps Eigen's object layout and heap alignment those of the baseline,
# so that mato's code matches the Debian libraries built with it (Ceres shares Eigen types with
# us); AVX then only changes the instructions, not the ABI.
set(MATO_ARCH "auto" CACHE STRING "instruction set: auto, baseline or an -march value")

set(_mato_march "")
if(MATO_ARCH STREQUAL "auto")
  if(CMAKE_CXX_FLAGS MATCHES "-march=")
    message(STATUS "mato: CMAKE_CXX_FLAGS chooses the instruction set (${CMAKE_CXX_FLAGS})")
  elseif(NOT CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    include(CheckCXXSourceRuns)
    # Probed at every configure: a build directory may move to another machine.
    unset(MATO_HOST_HAS_AVX2_FMA CACHE)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_cxx_source_runs([=[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") ? 0 : 1;
      }]=] MATO_HOST_HAS_AVX2_FMA)
    unset(CMAKE_REQUIRED_FLAGS)
    if(MATO_HOST_HAS_AVX2_FMA)
      set(_mato_march "x86-64-v3")
    endif()
  endif()
elseif(NOT MATO_ARCH STREQUAL "baseline")
  include(CheckCXXCompilerFlag)
  unset(MATO_ARCH_ACCEPTED CACHE)
  check_cxx_compiler_flag("-march=${MATO_ARCH}" MATO_ARCH_ACCEPTED)
  if(NOT MATO_ARCH_ACCEPTED)
    message(FATAL_ERROR "MATO_ARCH=${MATO_ARCH}: the compiler does not accept -march=${MATO_ARCH} "
                        "(use auto, baseline or an -march value such as x86-64-v3)")
  endif()
  set(_mato_march "${MATO_ARCH}")
endif()

add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16)
if(_mato_march)
  add_compile_options(-march=${_mato_march})
  # GCC 12 warns (-Warray-bounds) on assignments of a fixed 3-vector expression to a
  # dynamic-size block (J.col(k) = a.cross(b)): Eigen's loop holds a 4-wide AVX packet path
  # that runs only when the runtime size is at least 4, which GCC cannot see; it never runs here.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wno-array-bounds>)
  endif()
  message(STATUS "mato: building for -march=${_mato_march} (MATO_ARCH=${MATO_ARCH})")
else()
  message(STATUS "mato: building for the compiler's baseline target (MATO_ARCH=${MATO_ARCH})")
endif()
# For the development package (MatoInstall.cmake): a client compiles mato's headers for the same
# target ("" : the baseline).
set(MATO_MARCH "${_mato_march}")
unset(_mato_march)
