add_library(rtplan_framework STATIC
  src/errors.cpp
  src/geometry.cpp
  src/world.cpp
  src/rng.cpp
  src/params.cpp
  src/free_space.cpp
  src/obstacles.cpp
  src/kd_tree_index.cpp
  src/planner.cpp
  src/robot_motion.cpp
  src/trial_simulation.cpp
  src/brute_force_index.cpp
  src/cpu_clock.cpp
  src/stats.cpp
  src/trial.cpp
  src/record_json.cpp
)
add_library(rtplan::framework ALIAS rtplan_framework)
rtplan_target_defaults(rtplan_framework)
target_include_directories(rtplan_framework PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(rtplan_framework
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE nanoflann::nanoflann)
