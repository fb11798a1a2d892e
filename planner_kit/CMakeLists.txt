# The planner kit: what a planner plugin builds on besides the framework's interfaces. A batch
# planner base that publishes and follows a fixed path, free-space sampling, and path helpers.
# Built-in and out-of-tree planners use the same kit (a shared library, so that a plugin and
# the host share one copy of BatchPlanner).
add_library(rtplan_planner_kit SHARED
  src/batch_planner.cpp
  src/paths.cpp
  src/sampling.cpp
)
add_library(rtplan::planner_kit ALIAS rtplan_planner_kit)
rtplan_target_defaults(rtplan_planner_kit)
rtplan_component(rtplan_planner_kit INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rtplan_planner_kit PUBLIC rtplan::framework)
