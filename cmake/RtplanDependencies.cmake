# Every dependency is a Debian 12 package (scripts/install-deps.sh installs them) and is
# consumed only through its imported target, so its headers arrive as -isystem.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann 1.4 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
# ROS map_server maps (docs/ros-maps.md): the YAML through yaml-cpp, PNG images through libpng.
find_package(yaml-cpp 0.7 REQUIRED)
find_package(PNG 1.6 REQUIRED)
# PNG snapshots of the trial SVGs (docs/cli.md): librsvg renders the SVG onto a cairo surface.
find_package(PkgConfig REQUIRED)
pkg_check_modules(RSVG REQUIRED IMPORTED_TARGET librsvg-2.0>=2.52 cairo>=1.16)
if(RTPLAN_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
endif()
# Google Benchmark: `rtplan bench` (apps/cli) and the programs in bench/.
find_package(benchmark 1.7 REQUIRED)
