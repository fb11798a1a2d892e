#pragma once

#include <string_view>
#include <vector>

namespace rtplan::environments::detail {

struct BuiltinScenarioText {
  std::string_view name;
  std::string_view json;
};

/// The contents of scenarios/<name>.json for every built-in scene, compiled in.
const std::vector<BuiltinScenarioText>& builtinScenarioTexts();

}  // namespace rtplan::environments::detail
