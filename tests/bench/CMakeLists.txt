# Google Benchmark binaries, one per library: bench_<library>. Not registered with ctest.
mato_add_benchmark(bench_model SOURCES bench_model.cpp DEPS mato::model)
mato_add_benchmark(bench_wholebody SOURCES bench_wholebody.cpp DEPS mato::wholebody mato::motion)
mato_add_benchmark(bench_sim SOURCES bench_sim.cpp DEPS mato::sim mato_system_test_support)
target_include_directories(bench_sim PRIVATE ${CMAKE_SOURCE_DIR}/tests/system)
target_compile_definitions(bench_sim PRIVATE MATO_SIM_EXECUTABLE="$<TARGET_FILE:mato-sim>")
add_dependencies(bench_sim mato-sim)
mato_add_benchmark(bench_control SOURCES bench_control.cpp DEPS mato::control mato_control_test_support)
get_property(MATO_BENCH_LIST GLOBAL PROPERTY MATO_BENCHMARKS)
