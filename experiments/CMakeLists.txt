# Experiment suites: parsing, the trial matrix, the parallel resumable runner, shards and their
# merge, the claim sets a suite can have checked, and the interoperable outputs (trials.csv,
# OMPL logs).
add_library(rtplan_experiments SHARED
  src/suite.cpp
  src/runner.cpp
  src/outputs.cpp
  src/process.cpp
  src/fingerprint.cpp
  src/trials_file.cpp
  src/claims.cpp
  src/claim_kit.cpp
  src/rt_fmt_paper_claims.cpp
  src/rt_fmt_safe_claims.cpp
  src/slurm_script.cpp
  src/replays.cpp
  src/records_diff.cpp
)
add_library(rtplan::experiments ALIAS rtplan_experiments)
rtplan_target_defaults(rtplan_experiments)
rtplan_component(rtplan_experiments INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rtplan_experiments
  PUBLIC rtplan::environments rtplan::metrics
  PRIVATE Threads::Threads)
