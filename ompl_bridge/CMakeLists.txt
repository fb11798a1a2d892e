# The OMPL bridge (docs/ompl.md): OMPL 1.5's geometric planners as the rtplan plugin `ompl`,
# built only when Debian's libompl-dev is installed. It uses rtplan's public targets only
# (rtplan::planner_kit, and rtplan::conformance for its tests), as a plugin built outside
# rtplan's tree would; the plugin goes to <prefix>/lib/rtplan/plugins, where `rtplan` loads it
# without --plugin (docs/packaging.md, "Default plugins").
find_package(ompl QUIET)
if(NOT OMPL_FOUND)
  message(STATUS "rtplan: OMPL bridge off (OMPL not found; install libompl-dev)")
  return()
endif()
message(STATUS "rtplan: OMPL bridge on (OMPL ${OMPL_VERSION})")

# OMPL 1.5's config has no imported target; its include list names /usr/include (and its
# library list names Boost development libraries libompl-dev does not pull in). One
# interface target with SYSTEM includes and libompl itself keeps OMPL's headers quiet
# under -Werror.
add_library(rtplan_ompl_headers INTERFACE)
target_include_directories(rtplan_ompl_headers SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
list(GET OMPL_LIBRARIES 0 rtplanOmplLibrary)
target_link_libraries(rtplan_ompl_headers INTERFACE ${rtplanOmplLibrary})

add_library(rtplan_ompl_bridge OBJECT src/bridge_params.cpp src/coroutine.cpp src/ompl_planner.cpp
                                      src/ompl_planners.cpp src/ompl_world.cpp src/register.cpp)
rtplan_target_defaults(rtplan_ompl_bridge)
set_target_properties(rtplan_ompl_bridge PROPERTIES POSITION_INDEPENDENT_CODE ON
                                                    CXX_VISIBILITY_PRESET hidden
                                                    VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(rtplan_ompl_bridge PUBLIC src)
target_link_libraries(rtplan_ompl_bridge PUBLIC rtplan::planner_kit rtplan_ompl_headers)
target_compile_definitions(rtplan_ompl_bridge PUBLIC
  RTPLAN_OMPL_VERSION="${OMPL_VERSION}"
  RTPLAN_OMPL_BRIDGE_VERSION="${PROJECT_VERSION}+ompl${OMPL_VERSION}")

# The plugin, in the default plugin folder of the build tree (laid out like a prefix).
add_library(rtplan_ompl MODULE src/plugin.cpp)
rtplan_target_defaults(rtplan_ompl)
target_link_libraries(rtplan_ompl PRIVATE rtplan_ompl_bridge)
rtplan_default_plugin(rtplan_ompl)

if(RTPLAN_BUILD_TESTS)
  add_subdirectory(tests)
endif()
