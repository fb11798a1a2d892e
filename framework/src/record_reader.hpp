#pragma once

// Typed reads of one object of a trial record (the record itself, or a part of it such as
// /legs/1 or /collision), with errors that name the source, the path and the field:
// "<source>: <path>/<field>: <problem>" (the record's own fields have an empty path).
// Shared by record_json.cpp and record_json_parts.cpp; not a public header.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/geometry.hpp"

namespace rtplan::detail {

class RecordReader {
 public:
  using json = nlohmann::json;

  RecordReader(const json& object, std::string_view source, std::string path = "")
      : object_(object), source_(source), path_(std::move(path)) {}

  [[noreturn]] void fail(std::string_view field, std::string_view problem) const {
    throw ConfigError(fmt::format("{}: {}/{}: {}", source_, path_, field, problem));
  }

  const json* find(std::string_view field) const {
    const auto it = object_.find(field);
    return it == object_.end() ? nullptr : &*it;
  }

  const json& required(std::string_view field) const {
    const json* v = find(field);
    if (v == nullptr) {
      fail(field, "missing");
    }
    return *v;
  }

  std::string string(std::string_view field) const { return stringValue(field, required(field)); }

  std::string optionalString(std::string_view field, std::string fallback) const {
    const json* v = find(field);
    if (v == nullptr) {
      return fallback;  // moved, not copied (a ternary would copy it)
    }
    return stringValue(field, *v);
  }

  double number(std::string_view field) const { return numberValue(field, required(field)); }

  std::optional<double> numberOrNull(std::string_view field) const {
    const json& v = required(field);
    if (v.is_null()) {
      return std::nullopt;
    }
    if (!v.is_number()) {
      fail(field, fmt::format("expected a number or null, found {}", v.type_name()));
    }
    return v.get<double>();
  }

  std::int64_t integer(std::string_view field, std::int64_t min, std::int64_t max) const {
    const json& v = required(field);
    if (!v.is_number_integer() ||
        (v.is_number_unsigned() &&
         v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))) {
      fail(field, fmt::format("expected an integer, found {}", dumped(v)));
    }
    const auto x = v.get<std::int64_t>();
    if (x < min || x > max) {
      fail(field, fmt::format("must be in [{}, {}], got {}", min, max, x));
    }
    return x;
  }

  std::uint64_t unsignedInteger(std::string_view field) const {
    return unsignedValue(field, required(field));
  }

  std::optional<std::uint64_t> unsignedOrNull(std::string_view field) const {
    const json& v = required(field);
    return v.is_null() ? std::nullopt : std::optional<std::uint64_t>(unsignedValue(field, v));
  }

  std::vector<std::uint64_t> unsignedArray(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_array()) {
      fail(field,
           fmt::format("expected an array of non-negative integers, found {}", v.type_name()));
    }
    std::vector<std::uint64_t> out;
    for (const json& item : v) {
      out.push_back(unsignedValue(field, item));
    }
    return out;
  }

  bool boolean(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_boolean()) {
      fail(field, fmt::format("expected true or false, found {}", v.type_name()));
    }
    return v.get<bool>();
  }

  Vec2 point(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number()) {
      fail(field, "expected [x, y]");
    }
    return {v[0].get<double>(), v[1].get<double>()};
  }

  const json& object(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_object()) {
      fail(field, fmt::format("expected an object, found {}", v.type_name()));
    }
    return v;
  }

 private:
  static std::string dumped(const json& v) {
    return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  }

  std::string stringValue(std::string_view field, const json& v) const {
    if (!v.is_string()) {
      fail(field, fmt::format("expected a string, found {}", v.type_name()));
    }
    return v.get<std::string>();
  }

  double numberValue(std::string_view field, const json& v) const {
    if (!v.is_number()) {
      fail(field, fmt::format("expected a number, found {}", v.type_name()));
    }
    return v.get<double>();
  }

  std::uint64_t unsignedValue(std::string_view field, const json& v) const {
    // A parsed non-negative integer is unsigned; one built in memory from an int is not.
    if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0)) {
      fail(field, fmt::format("expected a non-negative integer, found {}", dumped(v)));
    }
    return v.get<std::uint64_t>();
  }

  const json& object_;
  std::string_view source_;
  std::string path_;
};

}  // namespace rtplan::detail
