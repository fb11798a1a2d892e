# A project outside rtplan's tree that uses only the installed (or exported) package: the
# consumer test (tests/package/package_test.sh) configures and builds it against a
# temporary install prefix, then against the build tree (rtplan_DIR).
cmake_minimum_required(VERSION 3.25)
project(rtplan_consumer LANGUAGES CXX)

find_package(rtplan REQUIRED)

# A program that uses the framework library.
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE rtplan::framework)

# A runtime plugin, loaded by the installed `rtplan --plugin`.
add_library(consumer_plugin MODULE field_plugin.cpp)
set_target_properties(consumer_plugin PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                 VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(consumer_plugin PRIVATE rtplan::framework)
