# An rtplan plugin built outside rtplan's source tree, against an installed rtplan:
#
#   cmake -S examples/plugin -B build-example -DCMAKE_PREFIX_PATH=<rtplan prefix>
#   cmake --build build-example && ctest --test-dir build-example
#   <rtplan prefix>/bin/rtplan --plugin build-example/librtplan_example_plugin.so list
#
# It uses nothing but find_package(rtplan): the planner kit and the framework for the plugin,
# the conformance library for its tests.
cmake_minimum_required(VERSION 3.25)
project(rtplan_example_plugin VERSION 1.0.0 LANGUAGES CXX)

find_package(rtplan 0.2 REQUIRED)

# The planner and the generator, compiled once, for the plugin and for the tests.
add_library(example_planners OBJECT src/plain_rrt.cpp src/slalom.cpp)
target_compile_features(example_planners PUBLIC cxx_std_17)
set_target_properties(example_planners PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(example_planners PUBLIC src)
target_link_libraries(example_planners PUBLIC rtplan::planner_kit)

# The plugin: a MODULE library with the RTPLAN_PLUGIN entry point.
add_library(rtplan_example_plugin MODULE src/plugin.cpp)
target_link_libraries(rtplan_example_plugin PRIVATE example_planners)

# The tests: rtplan's conformance suite for plain_rrt, and the generator's checks.
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(example_test tests/example_test.cpp)
target_link_libraries(example_test PRIVATE example_planners rtplan::conformance GTest::gtest_main)
gtest_discover_tests(example_test DISCOVERY_TIMEOUT 60)
