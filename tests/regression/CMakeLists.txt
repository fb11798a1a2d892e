# Pinned trial records (refactors and optimisations must leave them identical); the ci preset
# runs them, the sanitizer preset skips them (label regression) for time.
rtplan_add_test(rtplan_pinned_records_test SOURCES pinned_records_test.cpp)
target_compile_definitions(rtplan_pinned_records_test PRIVATE
  RTPLAN_PINNED_RECORDS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/pinned_records.jsonl")
