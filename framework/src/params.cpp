#include "rtplan/framework/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan {

ParamSchema& ParamSchema::add(ParamSpec spec) {
  if (find(spec.key) != nullptr) {
    throw ConfigError(fmt::format("parameter '{}' is declared twice", spec.key));
  }
  specs_.push_back(std::move(spec));
  return *this;
}

ParamSchema& ParamSchema::addBool(std::string key, bool defaultValue, std::string doc) {
  return add({std::move(key),
              ParamType::kBool,
              defaultValue ? "true" : "false",
              0,
              1,
              {},
              std::move(doc)});
}

ParamSchema& ParamSchema::addInt(std::string key, std::int64_t defaultValue, std::int64_t min,
                                 std::int64_t max, std::string doc) {
  return add({std::move(key),
              ParamType::kInt,
              std::to_string(defaultValue),
              static_cast<double>(min),
              static_cast<double>(max),
              {},
              std::move(doc)});
}

ParamSchema& ParamSchema::addReal(std::string key, double defaultValue, double min, double max,
                                  std::string doc) {
  return add({std::move(key),
              ParamType::kReal,
              fmt::format("{}", defaultValue),
              min,
              max,
              {},
              std::move(doc)});
}

ParamSchema& ParamSchema::addChoice(std::string key, std::string defaultValue,
                                    std::vector<std::string> choices, std::string doc) {
  return add({std::move(key), ParamType::kChoice, std::move(defaultValue), 0, 0, std::move(choices),
              std::move(doc)});
}

const ParamSpec* ParamSchema::find(std::string_view key) const {
  auto it = std::find_if(specs_.begin(), specs_.end(),
                         [&](const ParamSpec& spec) { return spec.key == key; });
  return it == specs_.end() ? nullptr : &*it;
}

std::vector<std::string> ParamSchema::keys() const {
  std::vector<std::string> out;
  for (const ParamSpec& spec : specs_) {
    out.push_back(spec.key);
  }
  return out;
}

namespace {

ParamValue parseValue(const ParamSpec& spec, const std::string& text, std::string_view owner) {
  const auto fail = [&](std::string_view problem) {
    return ConfigError(
        fmt::format("{}: parameter '{}': {} (got '{}')", owner, spec.key, problem, text));
  };
  switch (spec.type) {
    case ParamType::kBool:
      if (text == "true" || text == "1") {
        return true;
      }
      if (text == "false" || text == "0") {
        return false;
      }
      throw fail("expected true or false");
    case ParamType::kInt: {
      std::int64_t value = 0;
      const char* end = text.data() + text.size();
      auto [ptr, ec] = std::from_chars(text.data(), end, value);
      if (ec != std::errc() || ptr != end) {
        throw fail("expected an integer");
      }
      if (static_cast<double>(value) < spec.min || static_cast<double>(value) > spec.max) {
        throw fail(fmt::format("must be in [{}, {}]", static_cast<std::int64_t>(spec.min),
                               static_cast<std::int64_t>(spec.max)));
      }
      return value;
    }
    case ParamType::kReal: {
      // strtod rather than from_chars: GCC 12 has the double overload, but this stays
      // portable; we still demand that the whole text is consumed.
      char* end = nullptr;
      const double value = std::strtod(text.c_str(), &end);
      if (text.empty() || end != text.c_str() + text.size()) {
        throw fail("expected a number");
      }
      if (!std::isfinite(value)) {
        throw fail("must be finite");
      }
      if (value < spec.min || value > spec.max) {
        throw fail(fmt::format("must be in [{}, {}]", spec.min, spec.max));
      }
      return value;
    }
    case ParamType::kChoice:
      if (std::find(spec.choices.begin(), spec.choices.end(), text) == spec.choices.end()) {
        throw fail(fmt::format("expected one of {}", fmt::join(spec.choices, ", ")));
      }
      return text;
  }
  throw fail("unsupported parameter type");
}

}  // namespace

ParamSet ParamSet::resolve(const ParamSchema& schema, const ParamOverrides& overrides,
                           std::string_view owner, const ParamOverrides& sceneDefaults) {
  for (const auto& [key, value] : overrides) {
    if (schema.find(key) == nullptr) {
      const std::vector<std::string> known = schema.keys();
      throw ConfigError(
          fmt::format("{}: unknown parameter '{}'; known: {}", owner, key,
                      known.empty() ? "(none)" : fmt::format("{}", fmt::join(known, ", "))));
    }
  }
  ParamSet set;
  for (const ParamSpec& spec : schema.specs()) {
    ParamSource source = ParamSource::kDefault;
    const std::string* text = &spec.defaultValue;
    if (auto it = overrides.find(spec.key); it != overrides.end()) {
      source = ParamSource::kUser;
      text = &it->second;
    } else if (auto scene = sceneDefaults.find(spec.key); scene != sceneDefaults.end()) {
      source = ParamSource::kScene;
      text = &scene->second;
    }
    const std::string where = source == ParamSource::kScene
                                  ? fmt::format("{} (the scene's default)", owner)
                                  : std::string(owner);
    set.values_.emplace(spec.key, parseValue(spec, *text, where));
    set.sources_.emplace(spec.key, source);
  }
  return set;
}

const ParamValue& ParamSet::at(std::string_view key) const {
  auto it = values_.find(key);
  if (it == values_.end()) {
    throw ConfigError(fmt::format("parameter '{}' is not declared", key));
  }
  return it->second;
}

ParamSource ParamSet::source(std::string_view key) const {
  at(key);  // the same error for an undeclared key
  return sources_.find(key)->second;
}

bool ParamSet::flag(std::string_view key) const { return std::get<bool>(at(key)); }
std::int64_t ParamSet::integer(std::string_view key) const {
  return std::get<std::int64_t>(at(key));
}
double ParamSet::real(std::string_view key) const { return std::get<double>(at(key)); }
const std::string& ParamSet::choice(std::string_view key) const {
  return std::get<std::string>(at(key));
}

std::string ParamSet::toString(const ParamValue& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) {
          return v ? "true" : "false";
        } else if constexpr (std::is_same_v<T, std::string>) {
          return v;
        } else {
          return fmt::format("{}", v);
        }
      },
      value);
}

std::pair<std::string, std::string> parseAssignment(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw ConfigError(fmt::format("expected key=value, got '{}'", text));
  }
  return {std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
}

}  // namespace rtplan
