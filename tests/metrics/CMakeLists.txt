rtplan_add_test(rtplan_metrics_test SOURCES
  statistics_test.cpp
  suite_trial_test.cpp
  summary_test.cpp
  trial_replay_test.cpp
  svg_png_test.cpp
  LIBS rtplan::metrics PNG::PNG
)
