# The bridge's tests: parameters, the harness, replanning, determinism and the conformance
# suite on a few planners (rtplan_ompl_bridge_test), and the cross-checks against rtplan's
# FMT* and RRT* (rtplan_ompl_cross_check_test). ctest -L ompl runs both.
rtplan_add_test(rtplan_ompl_bridge_test
  SOURCES ompl_bridge_test.cpp ompl_conformance_test.cpp ompl_determinism_test.cpp
  LIBS rtplan_ompl_bridge rtplan::conformance)
rtplan_add_test(rtplan_ompl_cross_check_test
  SOURCES ompl_cross_check_test.cpp
  LIBS rtplan_ompl_bridge)
