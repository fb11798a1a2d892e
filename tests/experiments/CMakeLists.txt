rtplan_add_test(rtplan_experiments_test SOURCES
  claims_test.cpp
  experiments_test.cpp
  suite_cells_test.cpp
  LIBS rtplan::experiments
)
