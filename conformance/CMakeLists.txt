# rtplan::conformance: the planner contract tests as a library, so that any planner (built in
# or out of tree) gets them from one macro (RTPLAN_PLANNER_CONFORMANCE_TESTS). It needs
# GoogleTest, so it is built only when GTest is found, and exported in its own set.
find_package(GTest 1.12 QUIET)
if(NOT GTest_FOUND)
  message(STATUS "rtplan: GoogleTest not found; rtplan::conformance is not built")
  return()
endif()
add_library(rtplan_conformance SHARED src/planner_contract.cpp)
add_library(rtplan::conformance ALIAS rtplan_conformance)
rtplan_target_defaults(rtplan_conformance)
rtplan_component(rtplan_conformance INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include"
                 EXPORT rtplanConformanceTargets)
target_link_libraries(rtplan_conformance PUBLIC rtplan::environments GTest::gtest
  PRIVATE fmt::fmt)
