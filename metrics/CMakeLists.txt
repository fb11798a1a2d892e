add_library(rtplan_metrics STATIC
  src/path_metrics.cpp
  src/trial_svg.cpp
)
add_library(rtplan::metrics ALIAS rtplan_metrics)
rtplan_target_defaults(rtplan_metrics)
target_include_directories(rtplan_metrics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rtplan_metrics PUBLIC rtplan::framework)
