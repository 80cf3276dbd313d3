# Google Benchmark binaries, one per library: bench_<library>. Not registered with ctest.
mato_add_benchmark(bench_model SOURCES bench_model.cpp DEPS mato::model)
get_property(MATO_BENCH_LIST GLOBAL PROPERTY MATO_BENCHMARKS)
