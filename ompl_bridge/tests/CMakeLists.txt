# The bridge's tests: parameters, the harness, replanning, determinism and the conformance
# suite on a few planners (rtplan_ompl_bridge_test), and the cross-checks against rtplan's
# FMT* and RRT* (rtplan_ompl_cross_check_test). ctest -L ompl runs both.
rtplan_add_test(rtplan_ompl_bridge_test
  SOURCES ompl_bridge_test.cpp ompl_conformance_test.cpp ompl_determinism_test.cpp
  LIBS rtplan_ompl_bridge rtplan::conformance rtplan::experiments)
rtplan_add_test(rtplan_ompl_cross_check_test
  SOURCES ompl_cross_check_test.cpp
  LIBS rtplan_ompl_bridge)

# The OMPL logs of a suite with OMPL planners through scripts/ompl_log_db.py (the grammar of
# OMPL's ompl_benchmark_statistics.py) into a Planner Arena database.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME ompl.log_db
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ompl_log_db_test.py
      $<TARGET_FILE:rtplan> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/log_db)
  set_tests_properties(ompl.log_db PROPERTIES LABELS ompl TIMEOUT 300)
endif()
