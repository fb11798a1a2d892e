# Shared helpers for the tests: the built-in registries and small fixtures.
add_library(rtplan_test_support STATIC support/test_support.cpp)
rtplan_target_defaults(rtplan_test_support)
target_include_directories(rtplan_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(rtplan_test_support PUBLIC rtplan::builtin GTest::gmock)

add_subdirectory(framework)
add_subdirectory(environments)
add_subdirectory(planners)
add_subdirectory(experiments)
add_subdirectory(metrics)
add_subdirectory(regression)
add_subdirectory(plugins)
add_subdirectory(scale)
add_subdirectory(robustness)
add_subdirectory(browser)

add_test(NAME cli.end_to_end COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:rtplan>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.end_to_end PROPERTIES LABELS cli TIMEOUT 120)
add_test(NAME cli.diff COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/diff_test.sh $<TARGET_FILE:rtplan>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.diff PROPERTIES LABELS cli TIMEOUT 120)

# Every relative link and anchor of the Markdown files resolves (scripts/check-doc-links.py).
add_test(NAME docs.links COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-doc-links.py
         ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links_self_test
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/check-doc-links.py --self-test)
set_tests_properties(docs.links docs.links_self_test PROPERTIES LABELS docs TIMEOUT 60)

add_test(NAME report.render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/run_report_test.sh)
set_tests_properties(report.render PROPERTIES LABELS report TIMEOUT 180 SKIP_REGULAR_EXPRESSION "SKIPPED:")

# The consumer test: install into a temporary prefix and build tests/package/consumer against
# it with find_package(rtplan), then against the build tree (docs/packaging.md).
add_test(NAME package.consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/package_test.sh ${CMAKE_COMMAND}
    ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_GENERATOR} ${CMAKE_CXX_COMPILER})
set_tests_properties(package.consumer PROPERTIES LABELS package TIMEOUT 300)

# The out-of-tree example (examples/plugin) built against an installed rtplan, its conformance
# tests, and its suite through the installed `rtplan --plugin` (docs/adding-a-planner.md).
add_test(NAME package.example
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package/example_test.sh ${CMAKE_COMMAND}
    ${CMAKE_CTEST_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_GENERATOR}
    ${CMAKE_CXX_COMPILER})
set_tests_properties(package.example PROPERTIES LABELS package TIMEOUT 600)
