# Google Benchmark micro-benchmarks (docs/benchmarks.md). Each program has its own main(),
# which registers its sweeps with benchmark::RegisterBenchmark and rejects unknown flags.
set(RTPLAN_MICRO_BENCHMARKS neighbor_index collision planner_step rt_fmt rt_rrt_star)

foreach(name IN LISTS RTPLAN_MICRO_BENCHMARKS)
  set(target rtplan_${name}_bench)
  add_executable(${target} micro/${name}_bench.cpp)
  rtplan_target_defaults(${target})
  target_link_libraries(${target} PRIVATE rtplan::builtin rtplan_bench_kit fmt::fmt benchmark::benchmark)
  list(APPEND RTPLAN_MICRO_BENCH_TARGETS ${target})

  # The smoke run: every benchmark once at a tiny minimum time (1.7.1 syntax: no "s" suffix),
  # so that a benchmark that crashes or throws fails ctest (SkipWithError alone does not fail
  # the run in 1.7.1).
  if(RTPLAN_BUILD_TESTS)
    # The real-time planners' 45 000-sample cases run the same code as their 4500-sample
    # ones and take most of the smoke time (a grown 45 000-node tree each): 4500 only.
    set(filter "")
    if(name STREQUAL "rt_fmt" OR name STREQUAL "rt_rrt_star")
      set(filter "--benchmark_filter=samples=4500(/|$)")
    endif()
    add_test(NAME bench_smoke_${name} COMMAND ${target} --benchmark_min_time=0.01 ${filter})
    set_tests_properties(bench_smoke_${name} PROPERTIES LABELS bench TIMEOUT 120)
  endif()
endforeach()

# rtplan's FMT* and RRT* against OMPL's, only when OMPL is installed (libompl-dev). OMPL's
# headers come in as system headers: they do not pass our warning flags.
# OMPL_LIBRARIES also names Boost's development libraries, which Debian's libompl-dev does not
# pull in; libompl itself brings the Boost run-time libraries it needs.
find_package(ompl QUIET)
if(OMPL_FOUND)
  list(GET OMPL_LIBRARIES 0 RTPLAN_OMPL_LIBRARY)
  add_executable(rtplan_ompl_compare_bench micro/ompl_compare_bench.cpp)
  rtplan_target_defaults(rtplan_ompl_compare_bench)
  target_include_directories(rtplan_ompl_compare_bench SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(rtplan_ompl_compare_bench
    PRIVATE rtplan::builtin fmt::fmt benchmark::benchmark ${RTPLAN_OMPL_LIBRARY})
  list(APPEND RTPLAN_MICRO_BENCH_TARGETS rtplan_ompl_compare_bench)
  if(RTPLAN_BUILD_TESTS)
    add_test(NAME bench_smoke_ompl_compare
      COMMAND rtplan_ompl_compare_bench --benchmark_filter=samples=4500/)
    set_tests_properties(bench_smoke_ompl_compare PROPERTIES LABELS bench TIMEOUT 300)
  endif()
endif()

# `cmake --build <dir> --target rtplan_bench` builds every benchmark program.
add_custom_target(rtplan_bench DEPENDS ${RTPLAN_MICRO_BENCH_TARGETS})
