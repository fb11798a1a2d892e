add_library(rtplan_metrics SHARED
  src/path_metrics.cpp
  src/trial_svg.cpp
  src/svg_png.cpp
  src/statistics.cpp
  src/suite_trial.cpp
  src/summary.cpp
)
add_library(rtplan::metrics ALIAS rtplan_metrics)
rtplan_target_defaults(rtplan_metrics)
rtplan_component(rtplan_metrics INCLUDE_DIRS "${CMAKE_CURRENT_SOURCE_DIR}/include")
# Eigen (the ellipse's eigen-solver), fmt and nlohmann_json (the summary) come through the
# framework's PUBLIC links; Eigen is named too because statistics.cpp uses it directly.
target_link_libraries(rtplan_metrics PUBLIC rtplan::framework Eigen3::Eigen
  nlohmann_json::nlohmann_json fmt::fmt)
# --png: librsvg renders the trial SVG onto a cairo surface (docs/cli.md, "PNG snapshots").
target_link_libraries(rtplan_metrics PRIVATE PkgConfig::RSVG)
