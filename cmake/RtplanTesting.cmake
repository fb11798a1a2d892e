include(GoogleTest)

# rtplan_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LABELS <labels...>])
# builds one GoogleTest executable and registers each of its tests with ctest.
function(rtplan_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  rtplan_target_defaults(${name})
  target_link_libraries(${name} PRIVATE rtplan_test_support GTest::gmock_main ${ARG_LIBS})
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
    PROPERTIES LABELS "unit;${ARG_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()
