add_executable(rtplan cli/main.cpp cli/commands.cpp)
rtplan_target_defaults(rtplan)
target_link_libraries(rtplan PRIVATE rtplan::builtin rtplan::metrics rtplan::experiments CLI11::CLI11)
