# Google Benchmark binaries, one per library: bench_<library>. Not registered with ctest.
get_property(MATO_BENCH_LIST GLOBAL PROPERTY MATO_BENCHMARKS)
