// The suite loader (experiments/src/suite.cpp) on arbitrary bytes, against the built-in
// registries. Property: any input either loads or is rejected with a ConfigError; nothing else
// escapes and no sanitizer report.
//
// A suite names scenario files, resolved against its folder (here an empty temporary folder).
// An input whose strings name an existing file that is neither a regular file nor a folder
// (/dev/zero, /dev/stdin, a FIFO) is skipped: reading one blocks or never ends, which is a
// limit of file input the robustness tests cover, not something to rediscover every run.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/experiments/suite.hpp"
#include "rtplan/framework/errors.hpp"

namespace {

namespace fs = std::filesystem;

const std::string& emptyBaseDir() {
  static const std::string dir = [] {
    std::string pattern = (fs::temp_directory_path() / "rtplan-fuzz-suite-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::abort();
    }
    return pattern;
  }();
  return dir;
}

bool namesSpecialFile(const nlohmann::json& value, const fs::path& baseDir) {
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    if (text.empty()) {
      return false;
    }
    std::error_code ec;
    const fs::path path = baseDir / text;
    const fs::file_status status = fs::status(path, ec);
    return !ec && fs::exists(status) && !fs::is_regular_file(status) && !fs::is_directory(status);
  }
  if (value.is_structured()) {
    for (const nlohmann::json& item : value) {
      if (namesSpecialFile(item, baseDir)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  const std::string_view text = rtplan::fuzz::asText(data, size);
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (!doc.is_discarded() && namesSpecialFile(doc, emptyBaseDir())) {
    return 0;
  }
  try {
    rtplan::experiments::parseSuite(text, "fuzz", registries, emptyBaseDir());
  } catch (const rtplan::ConfigError&) {
    return 0;
  }
  return 0;
}
