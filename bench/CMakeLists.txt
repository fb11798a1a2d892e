# Google Benchmark micro-benchmarks (docs/benchmarks.md). Each program has its own main(),
# which registers its sweeps with benchmark::RegisterBenchmark and rejects unknown flags.
set(RTPLAN_MICRO_BENCHMARKS neighbor_index collision planner_step rt_fmt rt_rrt_star)

foreach(name IN LISTS RTPLAN_MICRO_BENCHMARKS)
  set(target rtplan_${name}_bench)
  add_executable(${target} micro/${name}_bench.cpp)
  rtplan_target_defaults(${target})
  target_link_libraries(${target} PRIVATE rtplan::builtin fmt::fmt benchmark::benchmark)
  list(APPEND RTPLAN_MICRO_BENCH_TARGETS ${target})

  # The smoke run: every benchmark once at a tiny minimum time (1.7.1 syntax: no "s" suffix),
  # so that a benchmark that crashes or throws fails ctest (SkipWithError alone does not fail
  # the run in 1.7.1).
  if(RTPLAN_BUILD_TESTS)
    add_test(NAME bench_smoke_${name} COMMAND ${target} --benchmark_min_time=0.01)
    set_tests_properties(bench_smoke_${name} PROPERTIES LABELS bench TIMEOUT 120)
  endif()
endforeach()

# `cmake --build <dir> --target rtplan_bench` builds every benchmark program.
add_custom_target(rtplan_bench DEPENDS ${RTPLAN_MICRO_BENCH_TARGETS})
