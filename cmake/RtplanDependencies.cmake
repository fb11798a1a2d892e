# Every dependency is a Debian 12 package (scripts/install-deps.sh installs them) and is
# consumed only through its imported target, so its headers arrive as -isystem.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nanoflann 1.4 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Threads REQUIRED)
if(RTPLAN_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
endif()
if(RTPLAN_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
endif()
