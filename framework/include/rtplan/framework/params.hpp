#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"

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

/// One named value of an enumerated parameter.
template <typename E>
struct EnumName {
  E value;
  std::string_view name;
};

/// The one table of an enumerated parameter: its values and their stable names. The schema's
/// choices, the parsing and the printing all come from it, so they cannot disagree.
template <typename E, std::size_t N>
using EnumTable = std::array<EnumName<E>, N>;

/// "on" / "off" switches whose `auto` value a preset decides.
inline constexpr EnumTable<bool, 2> kOnOffNames{{{true, "on"}, {false, "off"}}};

template <typename E, std::size_t N>
std::optional<E> findEnum(const EnumTable<E, N>& table, std::string_view name) {
  for (const EnumName<E>& entry : table) {
    if (entry.name == name) {
      return entry.value;
    }
  }
  return std::nullopt;
}

template <typename E, std::size_t N>
std::string_view enumName(const EnumTable<E, N>& table, E value) {
  for (const EnumName<E>& entry : table) {
    if (entry.value == value) {
      return entry.name;
    }
  }
  RTPLAN_ASSERT(false, "enum value missing from its table");
  return "?";
}

template <typename E, std::size_t N>
std::vector<std::string> enumChoices(const EnumTable<E, N>& table) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const EnumName<E>& entry : table) {
    names.emplace_back(entry.name);
  }
  return names;
}

/// The declared parameters of one plugin, in declaration order.
class ParamSchema {
 public:
  /// The word that lets a preset (or the planner) choose an enumerated value.
  static constexpr std::string_view kAuto = "auto";

  ParamSchema& addBool(std::string key, bool defaultValue, std::string doc);
  ParamSchema& addInt(std::string key, std::int64_t defaultValue, std::int64_t min,
                      std::int64_t max, std::string doc);
  ParamSchema& addReal(std::string key, double defaultValue, double min, double max,
                       std::string doc);
  ParamSchema& addChoice(std::string key, std::string defaultValue,
                         std::vector<std::string> choices, std::string doc);
  /// An enumerated parameter whose choices are the table's names.
  template <typename E, std::size_t N>
  ParamSchema& addEnum(std::string key, const EnumTable<E, N>& table, E defaultValue,
                       std::string doc) {
    // Named values keep the addChoice call independent of E and N: in a dependent call
    // clang-tidy 14 does not see the moves and asks for const references.
    std::string defaultName(enumName(table, defaultValue));
    std::vector<std::string> choices = enumChoices(table);
    return addChoice(std::move(key), std::move(defaultName), std::move(choices), std::move(doc));
  }
  /// As addEnum, with the extra choice `auto` as the default: the value a preset says.
  template <typename E, std::size_t N>
  ParamSchema& addEnumOrAuto(std::string key, const EnumTable<E, N>& table, std::string doc) {
    std::vector<std::string> choices{std::string(kAuto)};
    for (std::string& name : enumChoices(table)) {
      choices.push_back(std::move(name));
    }
    return addChoice(std::move(key), std::string(kAuto), std::move(choices), std::move(doc));
  }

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

/// Where a parameter's value came from.
enum class ParamSource : std::uint8_t {
  kDefault,  ///< the schema's default
  kScene,    ///< the scenario's suggestion (Scenario::plannerDefaults, e.g. the scene's r_b)
  kUser,     ///< an explicit override (--set, a suite's parameters)
};

/// Every declared parameter with its validated value: the defaults, then the scene's
/// suggestions for the keys the schema declares, then the overrides. Built once per trial;
/// unknown override keys and out-of-range values are ConfigErrors.
class ParamSet {
 public:
  ParamSet() = default;
  /// `owner` names the plugin in error messages, e.g. "planner 'fmt_star'". `sceneDefaults`
  /// are applied only to keys the schema declares (a scene suggests r_b to the planners that
  /// have one) and never over an override.
  static ParamSet resolve(const ParamSchema& schema, const ParamOverrides& overrides,
                          std::string_view owner, const ParamOverrides& sceneDefaults = {});

  bool flag(std::string_view key) const;
  std::int64_t integer(std::string_view key) const;
  double real(std::string_view key) const;
  const std::string& choice(std::string_view key) const;
  ParamSource source(std::string_view key) const;

  /// An enumerated parameter declared with addEnum.
  template <typename E, std::size_t N>
  E enumeration(std::string_view key, const EnumTable<E, N>& table) const {
    const std::optional<E> value = findEnum(table, choice(key));
    if (!value) {
      throw ConfigError(
          fmt::format("parameter '{}': '{}' is not one of its values", key, choice(key)));
    }
    return *value;
  }
  /// An enumerated parameter declared with addEnumOrAuto; `auto` gives `autoValue`.
  template <typename E, std::size_t N>
  E enumerationOr(std::string_view key, const EnumTable<E, N>& table, E autoValue) const {
    return choice(key) == ParamSchema::kAuto ? autoValue : enumeration(key, table);
  }

  const std::map<std::string, ParamValue, std::less<>>& values() const { return values_; }
  /// The value as it would be written on the command line.
  static std::string toString(const ParamValue& value);

 private:
  const ParamValue& at(std::string_view key) const;
  std::map<std::string, ParamValue, std::less<>> values_;
  std::map<std::string, ParamSource, std::less<>> sources_;
};

/// Parses "key=value" (one --set argument); throws ConfigError naming the text.
std::pair<std::string, std::string> parseAssignment(std::string_view text);

}  // namespace rtplan
