rtplan_add_test(rtplan_experiments_test SOURCES experiments_test.cpp LIBS rtplan::experiments)
