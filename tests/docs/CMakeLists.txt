# The example planner of docs/adding-a-planner.md, compiled from the docs folder.
add_library(rtplan_example_planner STATIC ${PROJECT_SOURCE_DIR}/docs/examples/plain_rrt/plain_rrt.cpp)
rtplan_target_defaults(rtplan_example_planner)
target_include_directories(rtplan_example_planner PUBLIC ${PROJECT_SOURCE_DIR}/docs/examples/plain_rrt)
target_link_libraries(rtplan_example_planner PUBLIC rtplan::planners)

rtplan_add_test(rtplan_docs_test SOURCES example_planner_test.cpp LIBS rtplan_example_planner)
