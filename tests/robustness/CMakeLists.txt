# Issue 9's hostile and careless inputs replayed from files (inputs/): each gives a one-line
# error with exit code 2, or the correct recovery (kill -9, torn tails, full disks).
add_test(NAME robustness.cli
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/robustness_test.sh $<TARGET_FILE:rtplan>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(robustness.cli PROPERTIES LABELS robustness TIMEOUT 120)

rtplan_add_test(rtplan_robustness_test SOURCES durability_test.cpp
  LIBS rtplan::experiments rtplan::builtin)
