#pragma once

// Typed, validated access to the fields of a JSON document. Every failure is a ConfigError
// "<source>: <path>: <problem>", where the path is a JSON pointer such as /robot/radius.
// Private to environments/: the scenario loader is its only user.

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/geometry.hpp"

namespace rtplan::environments::detail {

using Json = nlohmann::json;

/// The format tag of a scenario file: what the loader accepts and the writer writes.
inline constexpr std::string_view kScenarioFormat = "rtplan-scenario/1";

/// A JSON pointer to one field, built as the loader descends.
inline std::string childPath(const std::string& parent, std::string_view key) {
  return fmt::format("{}/{}", parent, key);
}
inline std::string childPath(const std::string& parent, std::size_t index) {
  return fmt::format("{}/{}", parent, index);
}

/// "a string \"abc\"", "an array", ...: what a wrong-type message says was found.
inline std::string describeValue(const Json& value) {
  constexpr std::size_t kMaxShown = 40;
  auto shown = [&] {
    std::string text = value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (text.size() > kMaxShown) {
      text = text.substr(0, kMaxShown) + "...";
    }
    return text;
  };
  switch (value.type()) {
    case Json::value_t::null:
      return "null";
    case Json::value_t::boolean:
      return "a boolean " + shown();
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
      return "an integer " + shown();
    case Json::value_t::number_float:
      return "a number " + shown();
    case Json::value_t::string:
      return "a string " + shown();
    case Json::value_t::array:
      return "an array";
    case Json::value_t::object:
      return "an object";
    default:
      return "an unsupported value";
  }
}

/// Reads fields of one document; knows its source for the messages.
class FieldReader {
 public:
  /// The largest magnitude of any number in a scenario [m, m/s, ...].
  static constexpr double kMaxMagnitude = 1e9;

  explicit FieldReader(std::string_view source) : source_(source) {}

  [[noreturn]] void fail(const std::string& path, std::string_view problem) const {
    throw ConfigError(fmt::format("{}: {}: {}", source_, path.empty() ? "/" : path, problem));
  }
  [[noreturn]] void wrongType(const std::string& path, std::string_view expected,
                              const Json& found) const {
    fail(path, fmt::format("expected {}, found {}", expected, describeValue(found)));
  }

  /// The value must be an object whose keys are all in `allowed`.
  const Json& object(const Json& value, const std::string& path,
                     std::initializer_list<std::string_view> allowed) const {
    if (!value.is_object()) {
      wrongType(path, "an object", value);
    }
    for (const auto& item : value.items()) {
      bool known = false;
      for (std::string_view key : allowed) {
        known = known || item.key() == key;
      }
      if (!known) {
        fail(childPath(path, item.key()), fmt::format("unknown key '{}'; allowed keys: {}",
                                                      item.key(), fmt::join(allowed, ", ")));
      }
    }
    return value;
  }

  const Json& array(const Json& value, const std::string& path) const {
    if (!value.is_array()) {
      wrongType(path, "an array", value);
    }
    return value;
  }

  const Json& required(const Json& object, const std::string& path, std::string_view key) const {
    auto it = object.find(key);
    if (it == object.end()) {
      fail(childPath(path, key), "missing required key");
    }
    return *it;
  }
  static const Json* optional(const Json& object, std::string_view key) {
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  double number(const Json& value, const std::string& path) const {
    if (!value.is_number()) {
      wrongType(path, "a number", value);
    }
    const double x = value.get<double>();
    if (!std::isfinite(x)) {
      fail(path, "non-finite number");
    }
    // Beyond this, sizes and distances computed from the numbers (a world of +-1e308 is
    // 2e308 wide) overflow to infinity and the failure would show up far from its cause.
    if (std::abs(x) > kMaxMagnitude) {
      fail(path, fmt::format("must be within +-{:g}, found {}", kMaxMagnitude, x));
    }
    return x;
  }
  double positive(const Json& value, const std::string& path) const {
    const double x = number(value, path);
    if (!(x > 0.0)) {
      fail(path, fmt::format("must be > 0, found {}", x));
    }
    return x;
  }
  double nonNegative(const Json& value, const std::string& path) const {
    const double x = number(value, path);
    if (!(x >= 0.0)) {
      fail(path, fmt::format("must be >= 0, found {}", x));
    }
    return x;
  }
  std::uint64_t unsignedInteger(const Json& value, const std::string& path) const {
    if (value.is_number_unsigned()) {
      return value.get<std::uint64_t>();
    }
    if (value.is_number_integer()) {
      fail(path, fmt::format("must be >= 0, found {}", value.get<std::int64_t>()));
    }
    wrongType(path, "a non-negative integer", value);
  }
  bool boolean(const Json& value, const std::string& path) const {
    if (!value.is_boolean()) {
      wrongType(path, "a boolean", value);
    }
    return value.get<bool>();
  }
  std::string string(const Json& value, const std::string& path) const {
    if (!value.is_string()) {
      wrongType(path, "a string", value);
    }
    return value.get<std::string>();
  }
  /// [x, y]
  Vec2 point(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 2) {
      wrongType(path, "an array of 2 numbers [x, y]", value);
    }
    return Vec2(number(value[0], childPath(path, std::size_t{0})),
                number(value[1], childPath(path, std::size_t{1})));
  }
  /// [width, height], both > 0.
  Vec2 size(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 2) {
      wrongType(path, "an array of 2 numbers [width, height]", value);
    }
    return Vec2(positive(value[0], childPath(path, std::size_t{0})),
                positive(value[1], childPath(path, std::size_t{1})));
  }
  /// [min, max] with min < max.
  std::pair<double, double> interval(const Json& value, const std::string& path) const {
    if (!value.is_array() || value.size() != 2) {
      wrongType(path, "an array of 2 numbers [min, max]", value);
    }
    const double lo = number(value[0], childPath(path, std::size_t{0}));
    const double hi = number(value[1], childPath(path, std::size_t{1}));
    if (!(lo < hi)) {
      fail(path, fmt::format("min must be below max, found [{}, {}]", lo, hi));
    }
    return {lo, hi};
  }

 private:
  std::string_view source_;
};

}  // namespace rtplan::environments::detail
