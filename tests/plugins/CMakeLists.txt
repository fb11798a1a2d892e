# Runtime plugins built the way a user builds one: a MODULE linking rtplan::framework, with
# hidden visibility, so that RTPLAN_PLUGIN's symbol is the only one it exports.
#   rtplan_test_plugin       the straight_line planner and the open_field scenario
#   rtplan_wrong_abi_plugin  a plugin of ABI version 1
#   rtplan_clashing_plugin   registers a planner named fmt_star
set(RTPLAN_TEST_PLUGINS test wrong_abi clashing)
set(sources_test straight_line_plugin.cpp)
set(sources_wrong_abi wrong_abi_plugin.cpp)
set(sources_clashing clashing_plugin.cpp)
foreach(plugin IN LISTS RTPLAN_TEST_PLUGINS)
  add_library(rtplan_${plugin}_plugin MODULE ${sources_${plugin}})
  rtplan_target_defaults(rtplan_${plugin}_plugin)
  set_target_properties(rtplan_${plugin}_plugin PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_libraries(rtplan_${plugin}_plugin PRIVATE rtplan::framework)
endforeach()

rtplan_add_test(rtplan_plugin_loader_test SOURCES plugin_loader_test.cpp)
add_dependencies(rtplan_plugin_loader_test
  rtplan_test_plugin rtplan_wrong_abi_plugin rtplan_clashing_plugin)
target_compile_definitions(rtplan_plugin_loader_test PRIVATE
  RTPLAN_TEST_PLUGIN="$<TARGET_FILE:rtplan_test_plugin>"
  RTPLAN_WRONG_ABI_PLUGIN="$<TARGET_FILE:rtplan_wrong_abi_plugin>"
  RTPLAN_CLASHING_PLUGIN="$<TARGET_FILE:rtplan_clashing_plugin>"
  RTPLAN_FRAMEWORK_LIBRARY="$<TARGET_FILE:rtplan_framework>")

# The command line with plugins: --plugin before and after the subcommand, RTPLAN_PLUGIN_PATH,
# a suite naming its plugins, the records' origin, and every refusal as exit code 2.
add_test(NAME cli.plugins
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plugin_cli_test.sh $<TARGET_FILE:rtplan>
    $<TARGET_FILE:rtplan_test_plugin> $<TARGET_FILE:rtplan_wrong_abi_plugin>
    $<TARGET_FILE:rtplan_clashing_plugin> $<TARGET_FILE:rtplan_framework>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.plugins PROPERTIES LABELS "cli;plugins" TIMEOUT 120)

# `rtplan bench`: the plugin's planner beside a built-in one, the JSON output, family and filter
# choices, a failing case (exit 1) and every refusal (exit 2).
add_test(NAME cli.bench
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/bench_cli_test.sh $<TARGET_FILE:rtplan>
    $<TARGET_FILE:rtplan_test_plugin>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bench PROPERTIES LABELS "cli;plugins" TIMEOUT 120)
