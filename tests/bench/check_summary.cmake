# ctest: mato_bench_summary on a hand-made Google Benchmark JSON gives the hand-computed
# numbers: BM_Solve repetitions 2.0 2.2 1.8 5.0 ms -> median 2.1 ms, p99 (nearest rank) 5.0 ms;
# BM_Tick per-call counters p50 100 110 90 -> 100, p99 200 220 180 -> 200; CPU 90 / 190.
execute_process(COMMAND ${SUMMARY} ${OUT} ${FIXTURE} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mato_bench_summary failed: ${rc}")
endif()
file(READ ${OUT} md)
foreach(expected "| BM_Solve | 4 | 2.1 ms | 5 ms |" "| BM_Tick | 3 |" "| 100.0 / 200.0 | 90.0 / 190.0 |" "fixture, 2 CPUs")
  string(FIND "${md}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "summary lacks '${expected}':\n${md}")
  endif()
endforeach()
