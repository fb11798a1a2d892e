#pragma once

#include <filesystem>

namespace rtplan::cli {

/// The folder of rtplan's data (scripts/report.py, scenarios/, suites/): $RTPLAN_DATA_DIR when
/// it is set, otherwise share/rtplan found relative to the running executable (through
/// /proc/self/exe), which is the same in the build tree and in every install prefix. No
/// source or install path is compiled in.
std::filesystem::path dataDir();

/// The default plugin folder (docs/packaging.md, "Default plugins"): $RTPLAN_DEFAULT_PLUGIN_DIR
/// when it is set (empty: none), otherwise lib/rtplan/plugins found relative to the running
/// executable, as dataDir(). Every "*.so" in it is loaded at start-up, before
/// RTPLAN_PLUGIN_PATH and --plugin; a folder that does not exist is no error.
std::filesystem::path defaultPluginDir();

}  // namespace rtplan::cli
