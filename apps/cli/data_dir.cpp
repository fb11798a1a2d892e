#include "data_dir.hpp"

#include <cstdlib>
#include <system_error>

#ifndef RTPLAN_BIN_TO_DATA
#error "RTPLAN_BIN_TO_DATA must be the relative path from bin/ to share/rtplan"
#endif

#ifndef RTPLAN_BIN_TO_PLUGINS
#error "RTPLAN_BIN_TO_PLUGINS must be the relative path from bin/ to lib/rtplan/plugins"
#endif

namespace rtplan::cli {
namespace {
std::filesystem::path besideExecutable(const char* relative) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {  // no /proc: nothing to find the folder by; the callers report what is missing
    return {};
  }
  return (self.parent_path() / relative).lexically_normal();
}
}  // namespace

std::filesystem::path dataDir() {
  const char* override = std::getenv("RTPLAN_DATA_DIR");
  if (override != nullptr && *override != '\0') {
    return override;
  }
  return besideExecutable(RTPLAN_BIN_TO_DATA);
}

std::filesystem::path defaultPluginDir() {
  const char* override = std::getenv("RTPLAN_DEFAULT_PLUGIN_DIR");
  if (override != nullptr) {
    return override;  // empty: no default plugins
  }
  return besideExecutable(RTPLAN_BIN_TO_PLUGINS);
}

}  // namespace rtplan::cli
