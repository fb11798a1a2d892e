# The replay page and report.html in headless Chromium (docs/replay.md, "Browser tests"); both
# skip (exit 77) when chromium is not installed. One browser per test, driven over the DevTools
# protocol; the replay test's truth comes from replay_probe, a TrialSimulation run of its own.
add_executable(rtplan_replay_probe replay_probe.cpp)
rtplan_target_defaults(rtplan_replay_probe)
target_link_libraries(rtplan_replay_probe PRIVATE rtplan::builtin rtplan::environments)

add_test(NAME browser.replay
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py replay
    $<TARGET_FILE:rtplan> $<TARGET_FILE:rtplan_replay_probe>
    ${CMAKE_CURRENT_BINARY_DIR}/replay_work)
add_test(NAME browser.report
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py report
    $<TARGET_FILE:rtplan> ${CMAKE_CURRENT_BINARY_DIR}/report_work)
set_tests_properties(browser.replay browser.report PROPERTIES
  LABELS browser TIMEOUT 120 SKIP_RETURN_CODE 77
  # One browser at a time: two start-ups at once on a loaded 2-core machine are slow.
  RESOURCE_LOCK chromium)
