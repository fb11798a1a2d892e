# The bridge's tests (label ompl): parameters, the harness, determinism, the conformance suite
# on a few planners, and the cross-checks against rtplan's FMT* and RRT* (label ompl_cross).
rtplan_add_test(rtplan_ompl_bridge_test
  SOURCES ompl_bridge_test.cpp ompl_conformance_test.cpp
  LIBS rtplan_ompl_bridge rtplan::conformance)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "")
