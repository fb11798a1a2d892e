add_executable(rtplan cli/main.cpp cli/bench_command.cpp cli/bench_growth.cpp cli/commands.cpp
                      cli/data_dir.cpp cli/describe_files.cpp)
rtplan_target_defaults(rtplan)
rtplan_executable(rtplan)
target_link_libraries(rtplan PRIVATE rtplan::builtin rtplan::metrics rtplan::experiments
                                     rtplan_bench_kit CLI11::CLI11)
# A relative path ("../share/rtplan"): the executable finds its data next to itself.
target_compile_definitions(rtplan PRIVATE RTPLAN_BIN_TO_DATA="${RTPLAN_BIN_TO_DATA}"
                                          RTPLAN_BIN_TO_PLUGINS="${RTPLAN_BIN_TO_PLUGINS}")

# The data the executable finds in share/rtplan, copied into <build>/share/rtplan as well.
set(scenarioFiles "")
foreach(name IN LISTS RTPLAN_BUILTIN_SCENARIOS)
  list(APPEND scenarioFiles "${PROJECT_SOURCE_DIR}/scenarios/${name}.json")
endforeach()
rtplan_data_files(rtplan DESTINATION scenarios FILES ${scenarioFiles})
rtplan_data_files(rtplan DESTINATION suites FILES
  "${PROJECT_SOURCE_DIR}/bench/suites/ompl.json"
  "${PROJECT_SOURCE_DIR}/bench/suites/paper.json"
  "${PROJECT_SOURCE_DIR}/bench/suites/quick.json"
  "${PROJECT_SOURCE_DIR}/bench/suites/hard_cases.json"
  "${PROJECT_SOURCE_DIR}/bench/suites/walk_rate.json"
  "${PROJECT_SOURCE_DIR}/bench/suites/scale.json"
  "${PROJECT_SOURCE_DIR}/bench/suites/safe_targets.json")
# report.py imports the modules beside it, so they are installed together.
rtplan_data_files(rtplan DESTINATION scripts FILES
  "${PROJECT_SOURCE_DIR}/scripts/report.py"
  "${PROJECT_SOURCE_DIR}/scripts/report_blocks.py"
  "${PROJECT_SOURCE_DIR}/scripts/report_data.py"
  "${PROJECT_SOURCE_DIR}/scripts/report_document.py"
  "${PROJECT_SOURCE_DIR}/scripts/report_figures.py"
  "${PROJECT_SOURCE_DIR}/scripts/report_render.py")
