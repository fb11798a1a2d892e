include(GoogleTest)

# rtplan_add_test(<name> SOURCES <files...> [LIBS <targets...>])
# builds one GoogleTest executable and registers each of its tests with ctest, labelled
# with the executable name (ctest -L rtplan_planners_test).
function(rtplan_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  rtplan_target_defaults(${name})
  target_link_libraries(${name} PRIVATE rtplan_test_support GTest::gmock_main ${ARG_LIBS})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES LABELS "${name}"
    DISCOVERY_TIMEOUT 60)
endfunction()
