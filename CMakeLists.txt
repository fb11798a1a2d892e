cmake_minimum_required(VERSION 3.25)
project(rtplan VERSION 0.2.0 DESCRIPTION "Benchmarking real-time sampling-based motion planners"
        LANGUAGES CXX)

option(RTPLAN_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(RTPLAN_BUILD_BENCH "Build the Google Benchmark programs" ${PROJECT_IS_TOP_LEVEL})
option(RTPLAN_BUILD_FUZZ "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)
option(RTPLAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI presets turn this on)" OFF)
set(RTPLAN_SANITIZERS "" CACHE STRING "Comma-separated -fsanitize= list, e.g. address,undefined")
# The binary interface between rtplan and its runtime plugins (planner contract v2; ABI 3 since
# StaticWorld grew a free area and a box index, which changed its size); the
# bump rules are in docs/packaging.md. The plugin loader refuses any other number.
set(RTPLAN_PLUGIN_ABI_VERSION 4)
# The built-in scenes (scenarios/<name>.json): compiled into rtplan_environments and
# installed under share/rtplan/scenarios/.
set(RTPLAN_BUILTIN_SCENARIOS maze mine wall dynamic narrow_passage crossing crowd)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(RtplanDependencies)
include(RtplanTargetDefaults)
include(RtplanPackage)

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
add_subdirectory(bench/kit)  # rtplan bench, and the programs in bench/ (RTPLAN_BUILD_BENCH)
add_subdirectory(apps)
# Optional: OMPL's planners as the default plugin `ompl`, when libompl-dev is installed.
add_subdirectory(ompl_bridge)
rtplan_install_package()

if(RTPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(RTPLAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RTPLAN_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
