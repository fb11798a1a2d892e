# Tests of environments/ and of the dynamic-obstacle motion models
# (ctest -L rtplan_environments_test, ctest -L rtplan_obstacles_test).
rtplan_add_test(rtplan_environments_test
  SOURCES scenario_io_test.cpp builtin_scenes_test.cpp random_boxes_test.cpp)
rtplan_add_test(rtplan_obstacles_test SOURCES obstacles_test.cpp traffic_models_test.cpp)
# ROS map_server maps (docs/ros-maps.md); libpng writes the PNG inputs.
rtplan_add_test(rtplan_maps_test SOURCES occupancy_map_test.cpp map_planners_test.cpp
  LIBS PNG::PNG rtplan::metrics)
