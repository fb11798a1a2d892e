# The version header is generated into the build tree, next to the sources' include tree, and
# installed with it.
set(generatedInclude "${CMAKE_CURRENT_BINARY_DIR}/include")
configure_file(version.hpp.in "${generatedInclude}/rtplan/framework/version.hpp" @ONLY)

add_library(rtplan_framework SHARED
  src/errors.cpp
  src/geometry.cpp
  src/world.cpp
  src/box_grid_index.cpp
  src/rng.cpp
  src/params.cpp
  src/free_space.cpp
  src/obstacles.cpp
  src/kd_tree_index.cpp
  src/cell_ordered_points.cpp
  src/scratch_vector.cpp
  src/planner.cpp
  src/robot_motion.cpp
  src/trial_simulation.cpp
  src/collision_analysis.cpp
  src/brute_force_index.cpp
  src/cpu_clock.cpp
  src/stats.cpp
  src/trial.cpp
  src/trial_runs.cpp
  src/record_json.cpp
  src/file_io.cpp
  src/record_json_parts.cpp
  src/plugin_loader.cpp
)
add_library(rtplan::framework ALIAS rtplan_framework)
rtplan_target_defaults(rtplan_framework)
rtplan_component(rtplan_framework INCLUDE_DIRS
  "${CMAKE_CURRENT_SOURCE_DIR}/include" "${generatedInclude}")
target_link_libraries(rtplan_framework
  PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json
  PRIVATE nanoflann::nanoflann ${CMAKE_DL_LIBS})
