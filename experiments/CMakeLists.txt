# Experiment suites: parsing, the trial matrix, the parallel resumable runner, shards and their
# merge, the claim sets a suite can have checked, and the interoperable outputs (trials.csv,
# OMPL logs).
add_library(rtplan_experiments STATIC
  src/suite.cpp
  src/runner.cpp
  src/outputs.cpp
  src/claims.cpp
  src/rt_fmt_paper_claims.cpp
)
add_library(rtplan::experiments ALIAS rtplan_experiments)
rtplan_target_defaults(rtplan_experiments)
target_include_directories(rtplan_experiments PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rtplan_experiments
  PUBLIC rtplan::environments rtplan::metrics
  PRIVATE Threads::Threads)
target_compile_definitions(rtplan_experiments PRIVATE
  RTPLAN_REPORT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/report.py")
