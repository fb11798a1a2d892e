# The built-in registration: every planner and environment that ships with rtplan, registered
# by one explicit call (registerBuiltins). The CLI, the tests and the benchmarks link it; the
# experiment runner does not (it is given the registries it runs).
add_library(rtplan_builtin SHARED builtin.cpp)
add_library(rtplan::builtin ALIAS rtplan_builtin)
rtplan_target_defaults(rtplan_builtin)
rtplan_component(rtplan_builtin INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(rtplan_builtin PUBLIC rtplan::planners rtplan::environments)
