#pragma once

#include <filesystem>

namespace rtplan::cli {

/// The folder of rtplan's data (scripts/report.py, scenarios/, suites/): $RTPLAN_DATA_DIR when
/// it is set, otherwise share/rtplan found relative to the running executable (through
/// /proc/self/exe), which is the same in the build tree and in every install prefix. No
/// source or install path is compiled in.
std::filesystem::path dataDir();

}  // namespace rtplan::cli
