# Tests of environments/ and of the dynamic-obstacle motion models.
# ctest -L environments / -L obstacles selects them (ctest names are Suite.Test).
rtplan_add_test(rtplan_environments_test
  SOURCES scenario_io_test.cpp builtin_scenes_test.cpp random_boxes_test.cpp
  LABELS environments)
rtplan_add_test(rtplan_obstacles_test SOURCES obstacles_test.cpp LABELS obstacles)
