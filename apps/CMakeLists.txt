add_library(rtplan_builtin STATIC builtin/builtin.cpp)
add_library(rtplan::builtin ALIAS rtplan_builtin)
rtplan_target_defaults(rtplan_builtin)
target_include_directories(rtplan_builtin PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/builtin/include>)
target_link_libraries(rtplan_builtin PUBLIC rtplan::planners rtplan::environments)

add_executable(rtplan cli/main.cpp cli/commands.cpp)
rtplan_target_defaults(rtplan)
target_link_libraries(rtplan PRIVATE rtplan::builtin rtplan::metrics rtplan::experiments CLI11::CLI11)
