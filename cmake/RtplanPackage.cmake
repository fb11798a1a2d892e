# The installable package (docs/packaging.md): every component library is SHARED, so that a
# runtime plugin and the rtplan executable share one copy of the framework (one registry type,
# one RTTI, one ConfigError); the build tree is laid out like an install prefix (bin/, lib/,
# share/rtplan/), so the executable finds its data the same way in both.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RTPLAN_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/rtplan")
set(RTPLAN_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/rtplan")
# Relative paths from the executable's folder, the same in the build tree and in any prefix:
# the executable finds share/rtplan through it, and its RUNPATH finds lib/ through it.
file(RELATIVE_PATH RTPLAN_BIN_TO_LIB "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_LIBDIR}")
file(RELATIVE_PATH RTPLAN_BIN_TO_DATA "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_FULL_DATADIR}/rtplan")
set(RTPLAN_BUILD_BINDIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(RTPLAN_BUILD_LIBDIR "${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(RTPLAN_BUILD_DATADIR "${PROJECT_BINARY_DIR}/${RTPLAN_INSTALL_DATADIR}")
# The default plugin folder: `rtplan` loads every *.so there at start-up, without --plugin
# (docs/packaging.md, "Default plugins"). Found from the executable like share/rtplan.
set(RTPLAN_INSTALL_PLUGINDIR "${CMAKE_INSTALL_LIBDIR}/rtplan/plugins")
file(RELATIVE_PATH RTPLAN_BIN_TO_PLUGINS "${CMAKE_INSTALL_FULL_BINDIR}"
     "${CMAKE_INSTALL_PREFIX}/${RTPLAN_INSTALL_PLUGINDIR}")
set(RTPLAN_BUILD_PLUGINDIR "${PROJECT_BINARY_DIR}/${RTPLAN_INSTALL_PLUGINDIR}")

# rtplan_component(<target> [INCLUDE_DIRS <dir>...] [EXPORT <set>])
# makes <target> (a SHARED or INTERFACE library named rtplan_<component>) a component of the
# package: exported as rtplan::<component>, its headers taken from each include dir (the
# build uses the same trees through $<BUILD_INTERFACE>, so there is one spelling of every
# include) and installed under include/. Every component's CMakeLists.txt calls it once.
# EXPORT names another export set than rtplanTargets, for a component with dependencies of
# its own (conformance needs GoogleTest; rtplanConfig.cmake includes it only when found).
function(rtplan_component target)
  cmake_parse_arguments(ARG "" "EXPORT" "INCLUDE_DIRS" ${ARGN})
  if(NOT ARG_EXPORT)
    set(ARG_EXPORT rtplanTargets)
  endif()
  string(REGEX REPLACE "^rtplan_" "" component "${target}")
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  elseif(type STREQUAL "SHARED_LIBRARY")
    set(scope PUBLIC)
    set_target_properties(${target} PROPERTIES
      LIBRARY_OUTPUT_DIRECTORY "${RTPLAN_BUILD_LIBDIR}"
      VERSION "${PROJECT_VERSION}"
      # 0.x: every minor release may break the binary interface.
      SOVERSION "${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}"
      # The libraries find each other next to themselves, in the build tree as in the prefix,
      # so both use the install RUNPATH. (Otherwise CMake pads the build tree's RUNPATH with
      # ':' for the rewrite at install time, and an empty entry means the working directory.)
      BUILD_WITH_INSTALL_RPATH ON
      INSTALL_RPATH "$ORIGIN")
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      # -fPIC would otherwise let every call to a global function of the same library go
      # through the PLT, and forbid inlining it: we never interpose our own symbols.
      target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    endif()
  else()
    message(FATAL_ERROR "rtplan_component(${target}): a component is SHARED or INTERFACE, "
                        "not ${type} (a static framework would split host and plugins)")
  endif()
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${component})
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${dir}>)
    install(DIRECTORY "${dir}/" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
            COMPONENT rtplan_development)
  endforeach()
  target_include_directories(${target} ${scope} $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  install(TARGETS ${target} EXPORT ${ARG_EXPORT}
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT rtplan_runtime)
  if(ARG_EXPORT STREQUAL "rtplanTargets")
    set_property(GLOBAL APPEND PROPERTY RTPLAN_PACKAGE_COMPONENTS ${component})
  else()
    set_property(GLOBAL APPEND PROPERTY RTPLAN_EXTRA_EXPORTS ${ARG_EXPORT})
  endif()
endfunction()

# rtplan_executable(<target>): an installed program of the package, in <build>/bin like in the
# prefix, finding the libraries through a RUNPATH relative to itself ($ORIGIN/../lib).
function(rtplan_executable target)
  set_target_properties(${target} PROPERTIES
    RUNTIME_OUTPUT_DIRECTORY "${RTPLAN_BUILD_BINDIR}"
    BUILD_WITH_INSTALL_RPATH ON  # bin/ and lib/ are siblings in the build tree too
    INSTALL_RPATH "$ORIGIN/${RTPLAN_BIN_TO_LIB}")
  install(TARGETS ${target} EXPORT rtplanTargets
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT rtplan_runtime)
endfunction()

# rtplan_default_plugin(<target>): a MODULE plugin that ships with rtplan, in the default
# plugin folder of the build tree and of the prefix; it finds rtplan's libraries two folders
# up (lib/rtplan/plugins -> lib).
function(rtplan_default_plugin target)
  file(RELATIVE_PATH pluginToLib "${CMAKE_INSTALL_PREFIX}/${RTPLAN_INSTALL_PLUGINDIR}"
       "${CMAKE_INSTALL_FULL_LIBDIR}")
  set_target_properties(${target} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${RTPLAN_BUILD_PLUGINDIR}"
    BUILD_WITH_INSTALL_RPATH ON
    INSTALL_RPATH "$ORIGIN/${pluginToLib}")
  install(TARGETS ${target} LIBRARY DESTINATION "${RTPLAN_INSTALL_PLUGINDIR}"
          COMPONENT rtplan_runtime)
endfunction()

# rtplan_data_files(<target> DESTINATION <subdir> FILES <file>...)
# installs data files under share/rtplan/<subdir> and copies them to the same place in the
# build tree whenever they change; <target> (the program that reads them) depends on the copy.
function(rtplan_data_files target)
  cmake_parse_arguments(ARG "" "DESTINATION" "FILES" ${ARGN})
  set(outputs "")
  foreach(file IN LISTS ARG_FILES)
    get_filename_component(name "${file}" NAME)
    set(output "${RTPLAN_BUILD_DATADIR}/${ARG_DESTINATION}/${name}")
    add_custom_command(OUTPUT "${output}"
      COMMAND "${CMAKE_COMMAND}" -E copy_if_different "${file}" "${output}"
      DEPENDS "${file}"
      COMMENT "share/rtplan/${ARG_DESTINATION}/${name}"
      VERBATIM)
    list(APPEND outputs "${output}")
  endforeach()
  string(MAKE_C_IDENTIFIER "rtplan_share_${ARG_DESTINATION}" copyTarget)  # one call per subdir
  add_custom_target(${copyTarget} DEPENDS ${outputs})
  add_dependencies(${target} ${copyTarget})
  install(FILES ${ARG_FILES} DESTINATION "${RTPLAN_INSTALL_DATADIR}/${ARG_DESTINATION}"
          COMPONENT rtplan_runtime)
endfunction()

# rtplan_install_package(): the export sets and rtplanConfig.cmake with its version file, for
# the install prefix (install(EXPORT)) and for the build tree (export(), rtplan_DIR=<build>).
# Called once, after every component.
function(rtplan_install_package)
  get_property(components GLOBAL PROPERTY RTPLAN_PACKAGE_COMPONENTS)
  string(REPLACE ";" " " RTPLAN_PACKAGE_COMPONENTS "${components}")  # for the template
  set(template "${PROJECT_SOURCE_DIR}/cmake/rtplanConfig.cmake.in")
  set(installConfigDir "${PROJECT_BINARY_DIR}/cmake/install")
  configure_package_config_file("${template}" "${installConfigDir}/rtplanConfig.cmake"
    INSTALL_DESTINATION "${RTPLAN_INSTALL_CMAKEDIR}")
  configure_package_config_file("${template}" "${PROJECT_BINARY_DIR}/rtplanConfig.cmake"
    INSTALL_DESTINATION "${PROJECT_BINARY_DIR}" INSTALL_PREFIX "${PROJECT_BINARY_DIR}")
  # 0.x: only the same minor version is compatible.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/rtplanConfigVersion.cmake"
    COMPATIBILITY SameMinorVersion)

  install(EXPORT rtplanTargets NAMESPACE rtplan:: FILE rtplanTargets.cmake
          DESTINATION "${RTPLAN_INSTALL_CMAKEDIR}" COMPONENT rtplan_development)
  install(FILES "${installConfigDir}/rtplanConfig.cmake"
                "${PROJECT_BINARY_DIR}/rtplanConfigVersion.cmake"
          DESTINATION "${RTPLAN_INSTALL_CMAKEDIR}" COMPONENT rtplan_development)
  export(EXPORT rtplanTargets NAMESPACE rtplan::
         FILE "${PROJECT_BINARY_DIR}/rtplanTargets.cmake")
  get_property(extraExports GLOBAL PROPERTY RTPLAN_EXTRA_EXPORTS)
  foreach(set IN LISTS extraExports)
    install(EXPORT ${set} NAMESPACE rtplan:: FILE ${set}.cmake
            DESTINATION "${RTPLAN_INSTALL_CMAKEDIR}" COMPONENT rtplan_development)
    export(EXPORT ${set} NAMESPACE rtplan:: FILE "${PROJECT_BINARY_DIR}/${set}.cmake")
  endforeach()
endfunction()
