# Tests of mato::qp (ctest -L qp).

# Problem generators shared with tests/bench/bench_qp.cpp.
add_library(mato_qp_test_problems STATIC random_qp.cpp)
target_include_directories(mato_qp_test_problems PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(mato_qp_test_problems PRIVATE ${MATO_WARNINGS})
target_link_libraries(mato_qp_test_problems PUBLIC mato::qp)

# Independent references: KKT conditions, a direct KKT solve, and Ipopt.
add_library(mato_qp_test_references STATIC kkt.cpp ipopt_qp.cpp)
target_include_directories(mato_qp_test_references PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(mato_qp_test_references PRIVATE ${MATO_WARNINGS})
target_link_libraries(mato_qp_test_references PUBLIC mato::qp PRIVATE PkgConfig::IPOPT)

mato_add_test(test_qp LABEL qp
  SOURCES
    test_versus_ipopt.cpp
    test_infeasible.cpp
    test_equality.cpp
    test_warm_start.cpp
    test_degenerate.cpp
    test_invalid_input.cpp
    test_mpc_shaped.cpp
    test_semidefinite.cpp
  DEPS mato::qp mato_qp_test_problems mato_qp_test_references)

# Its own binary: it replaces the global allocation functions to count them.
mato_add_test(test_qp_allocations LABEL qp
  SOURCES test_allocations.cpp
  DEPS mato::qp mato_qp_test_problems)
