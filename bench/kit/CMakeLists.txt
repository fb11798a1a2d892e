# The planner benchmark kit: Google Benchmark cases for any registered planner, built-in or
# from a plugin (rtplan/bench/planner_benchmarks.hpp). `rtplan bench` and the programs in
# bench/micro use it; it is not installed (the rtplan executable carries it).
add_library(rtplan_bench_kit STATIC planner_benchmarks.cpp)
rtplan_target_defaults(rtplan_bench_kit)
target_include_directories(rtplan_bench_kit PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rtplan_bench_kit PUBLIC rtplan::framework benchmark::benchmark
                                       PRIVATE fmt::fmt)
