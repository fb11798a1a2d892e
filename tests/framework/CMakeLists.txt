rtplan_add_test(rtplan_framework_test SOURCES
  geometry_test.cpp
  neighbor_index_test.cpp
  cell_ordered_points_test.cpp
  params_test.cpp
  record_json_test.cpp
  registry_test.cpp
  rng_test.cpp
  free_space_test.cpp
  stats_test.cpp
  trial_test.cpp
  trial_runs_test.cpp
  goal_sequence_test.cpp
  world_index_test.cpp
)
