# Each planner lives in its own folder (<name>/<name>.hpp and .cpp), built on the framework's
# interfaces and the planner kit. Headers are included as "<name>/<name>.hpp".
add_library(rtplan_planners SHARED
  fmt_star/fmt_star.cpp
  rrt_star/rrt_star.cpp
  rt_fmt/rt_fmt.cpp
  rt_fmt/rt_fmt_costs.cpp
  rt_fmt/rt_fmt_expand.cpp
  rt_fmt/rt_fmt_invariants.cpp
  rt_fmt/rt_fmt_params.cpp
  rt_fmt/rt_fmt_path.cpp
  rt_fmt/rt_fmt_rewire.cpp
  rt_fmt/rt_fmt_time_check.cpp
  rt_rrt_star/rt_rrt_star.cpp
  rt_rrt_star/rt_rrt_star_replan.cpp
  rt_rrt_star/rt_rrt_star_checks.cpp
  rt_rrt_star/rt_rrt_star_params.cpp
  rt_rrt_star/tree_index.cpp
  src/register.cpp
)
add_library(rtplan::planners ALIAS rtplan_planners)
rtplan_target_defaults(rtplan_planners)
rtplan_component(rtplan_planners INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include")
# The planners' own headers ("<name>/<name>.hpp") are for the build tree only: the installed
# interface is include/rtplan/planners/.
target_include_directories(rtplan_planners PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(rtplan_planners PUBLIC rtplan::planner_kit)
