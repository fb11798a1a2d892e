#include "data_dir.hpp"

#include <cstdlib>
#include <system_error>

#ifndef RTPLAN_BIN_TO_DATA
#error "RTPLAN_BIN_TO_DATA must be the relative path from bin/ to share/rtplan"
#endif

namespace rtplan::cli {

std::filesystem::path dataDir() {
  const char* override = std::getenv("RTPLAN_DATA_DIR");
  if (override != nullptr && *override != '\0') {
    return override;
  }
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {  // no /proc: nothing to find the data by; the callers report what is missing
    return {};
  }
  return (self.parent_path() / RTPLAN_BIN_TO_DATA).lexically_normal();
}

}  // namespace rtplan::cli
