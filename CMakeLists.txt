cmake_minimum_required(VERSION 3.25)
project(rtplan VERSION 0.1.0 DESCRIPTION "Benchmarking real-time sampling-based motion planners"
        LANGUAGES CXX)

option(RTPLAN_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(RTPLAN_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(RTPLAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI presets turn this on)" OFF)
set(RTPLAN_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list, e.g. address,undefined")

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(RtplanDependencies)
include(RtplanTargetDefaults)

if(RTPLAN_BUILD_TESTS)
  enable_testing()
  include(RtplanTesting)
endif()

add_subdirectory(framework)
add_subdirectory(environments)
add_subdirectory(planner_kit)
add_subdirectory(planners)
add_subdirectory(metrics)
add_subdirectory(experiments)
add_subdirectory(conformance)
add_subdirectory(builtin)
add_subdirectory(apps)

if(RTPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RTPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
