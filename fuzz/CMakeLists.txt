# libFuzzer targets (docs/fuzzing.md): one per reader of outside input. Built by the `fuzz`
# preset only: clang, the libraries instrumented with -fsanitize=fuzzer-no-link plus ASan and
# UBSan (RTPLAN_SANITIZERS), the targets linked with libFuzzer's main.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "RTPLAN_BUILD_FUZZ needs clang (libFuzzer); use the fuzz preset")
endif()

# rtplan_add_fuzzer(<name> SOURCES <files...> LIBS <targets...>)
function(rtplan_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  rtplan_target_defaults(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/fuzz")
endfunction()

rtplan_add_fuzzer(rtplan_fuzz_scenario SOURCES scenario_fuzzer.cpp LIBS rtplan::environments)
# The map image reader is private to environments/: its header comes from the source folder,
# its symbols from the shared library (default visibility).
rtplan_add_fuzzer(rtplan_fuzz_map_image SOURCES map_image_fuzzer.cpp
  LIBS rtplan::environments fmt::fmt)
target_include_directories(rtplan_fuzz_map_image PRIVATE "${PROJECT_SOURCE_DIR}/environments/src")
rtplan_add_fuzzer(rtplan_fuzz_suite SOURCES suite_fuzzer.cpp
  LIBS rtplan::experiments rtplan::builtin)
rtplan_add_fuzzer(rtplan_fuzz_record SOURCES record_fuzzer.cpp
  LIBS rtplan::framework rtplan::metrics)
