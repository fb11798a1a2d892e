#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace rtplan {

enum class ParamType { kBool, kInt, kReal, kChoice };

/// One declared parameter: stable snake_case key, type, default, inclusive range (numbers) or
/// allowed values (choices), and a one-line doc. `rtplan describe` prints these.
struct ParamSpec {
  std::string key;
  ParamType type = ParamType::kReal;
  std::string defaultValue;
  double min = 0.0;
  double max = 0.0;
  std::vector<std::string> choices;
  std::string doc;
};

/// The declared parameters of one plugin, in declaration order.
class ParamSchema {
 public:
  ParamSchema& addBool(std::string key, bool defaultValue, std::string doc);
  ParamSchema& addInt(std::string key, std::int64_t defaultValue, std::int64_t min,
                      std::int64_t max, std::string doc);
  ParamSchema& addReal(std::string key, double defaultValue, double min, double max,
                       std::string doc);
  ParamSchema& addChoice(std::string key, std::string defaultValue,
                         std::vector<std::string> choices, std::string doc);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(std::string_view key) const;
  std::vector<std::string> keys() const;

 private:
  ParamSchema& add(ParamSpec spec);
  std::vector<ParamSpec> specs_;
};

using ParamValue = std::variant<bool, std::int64_t, double, std::string>;
/// Raw key=value overrides as they come from the command line or a suite file.
using ParamOverrides = std::map<std::string, std::string>;

/// Every declared parameter with its validated value: the defaults with the overrides
/// applied. Built once per trial; unknown keys and out-of-range values are ConfigErrors.
class ParamSet {
 public:
  ParamSet() = default;
  /// `owner` names the plugin in error messages, e.g. "planner 'fmt_star'".
  static ParamSet resolve(const ParamSchema& schema, const ParamOverrides& overrides,
                          std::string_view owner);

  bool flag(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  double real(std::string_view key) const;
  const std::string& choice(std::string_view key) const;

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }
  /// The value as it would be written on the command line.
  static std::string toString(const ParamValue& value);

 private:
  const ParamValue& at(std::string_view key) const;
  std::map<std::string, ParamValue, std::less<>> values_;
};

/// Parses "key=value" (one --set argument); throws ConfigError naming the text.
std::pair<std::string, std::string> parseAssignment(std::string_view text);

}  // namespace rtplan
