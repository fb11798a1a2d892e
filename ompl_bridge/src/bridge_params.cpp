#include "bridge_params.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <ompl/base/GenericParam.h>

#include "ompl_world.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/geometry.hpp"

namespace rtplan::ompl_bridge {
namespace ob = ompl::base;

namespace {
constexpr double kWide = 1e12;

std::optional<double> parseNumber(const std::string& text) {
  if (text.empty()) {
    return std::nullopt;
  }
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') {
    return std::nullopt;
  }
  return value;
}

/// OMPL's range suggestion: "first:step:last", "first:last" or "a,b,c". Returns [min, max].
std::pair<double, double> suggestedRange(const std::string& suggestion) {
  std::vector<double> values;
  std::string token;
  for (char c : suggestion + ":") {
    if (c == ':' || c == ',') {
      if (const auto v = parseNumber(token)) {
        values.push_back(*v);
      }
      token.clear();
    } else {
      token += c;
    }
  }
  if (values.empty()) {
    return {-kWide, kWide};
  }
  if (suggestion.find(':') != std::string::npos && values.size() == 3) {
    return {values[0], values[2]};
  }
  return {*std::min_element(values.begin(), values.end()),
          *std::max_element(values.begin(), values.end())};
}

template <typename T>
bool is(const ob::GenericParam& p) {
  return dynamic_cast<const ob::SpecificParam<T>*>(&p) != nullptr;
}

void declare(ParamSchema& schema, const ob::GenericParam& p) {
  const std::string doc =
      fmt::format("OMPL parameter{}", p.getRangeSuggestion().empty()
                                          ? std::string()
                                          : " (OMPL suggests " + p.getRangeSuggestion() + ")");
  const std::string value = p.getValue();
  auto [lo, hi] = suggestedRange(p.getRangeSuggestion());
  if (is<bool>(p)) {
    schema.addBool(p.getName(), value == "1", doc);
    return;
  }
  const std::optional<double> number = parseNumber(value);
  if (is<double>(p) || is<float>(p)) {
    const double def = number.value_or(0.0);
    if (!std::isfinite(def)) {  // e.g. BiTRRT's cost_threshold: rtplan's reals are finite
      schema.addChoice(p.getName(), value, {value}, doc + "; infinite by default, kept");
      return;
    }
    // OMPL's suggestions are hints: the range takes in the default and never forbids a wider
    // positive value than the hint's end by more than the hint's own scale.
    schema.addReal(p.getName(), def, std::min(lo, def), std::max(hi, def), doc);
    return;
  }
  if (is<int>(p) || is<unsigned int>(p) || is<long>(p) || is<unsigned long>(p) ||
      is<long long>(p) || is<unsigned long long>(p)) {
    const double def = number.value_or(0.0);
    const double floor =
        (is<unsigned int>(p) || is<unsigned long>(p) || is<unsigned long long>(p)) ? 0.0 : -kWide;
    schema.addInt(p.getName(), static_cast<std::int64_t>(def),
                  static_cast<std::int64_t>(std::max(floor, std::min(lo, def))),
                  static_cast<std::int64_t>(std::max(hi, def)), doc);
    return;
  }
  // Strings and anything else: the default value is the one choice offered.
  schema.addChoice(p.getName(), value, {value}, doc + "; not settable through rtplan");
}
}  // namespace

ParamSchema omplSchema(const OmplPlannerSpec& spec) {
  // A throwaway instance on a unit square: the declared parameters and their defaults.
  auto checks = std::make_shared<SceneChecks>(PlanningProblem{});
  const ob::SpaceInformationPtr si = makeSpaceInformation(Box{{0.0, 0.0}, {1.0, 1.0}}, 1, checks);
  const ob::PlannerPtr planner = spec.allocate(si, 1);
  ParamSchema schema;
  for (const auto& [name, param] : planner->params().getParams()) {
    declare(schema, *param);
  }
  schema.addInt(kIterationsKey, 0, 0, std::numeric_limits<std::int32_t>::max(),
                "iterations per solve (an iteration ends at the planner's next termination "
                "check); 0 = the sample budget (FMT, BFMT: 50 x samples + 1000)");
  if (spec.sampleBatch) {
    schema.addReal(kFreeSpaceVolumeKey, 0.0, 0.0, 1e12,
                   "mu(X_free) for the radius [m^2]; 0 = estimated as rtplan's fmt_star does "
                   "(rejection sampling, 95% Wald upper bound)");
  }
  schema.addBool(kReplanKey, true,
                 "new solve from the robot's position when a sensed obstacle blocks the path");
  return schema;
}

BridgeSettings bridgeSettings(const ParamSet& params) {
  BridgeSettings s;
  s.iterations = params.integer(kIterationsKey);
  s.replan = params.flag(kReplanKey);
  if (params.values().count(kFreeSpaceVolumeKey) != 0) {
    s.freeSpaceVolume = params.real(kFreeSpaceVolumeKey);
  }
  return s;
}

ParamOverrides omplOverrides(const ParamSet& params) {
  ParamOverrides out;
  for (const auto& [key, value] : params.values()) {
    if (key.rfind("rtplan_", 0) == 0 || params.source(key) == ParamSource::kDefault) {
      continue;
    }
    if (const auto* flag = std::get_if<bool>(&value)) {
      out[key] = *flag ? "1" : "0";
    } else {
      out[key] = ParamSet::toString(value);
    }
  }
  return out;
}

void applyOmplParams(ob::Planner& planner, const ParamOverrides& values, const std::string& owner) {
  for (const auto& [key, value] : values) {
    if (!planner.params().hasParam(key) || !planner.params().setParam(key, value)) {
      throw ConfigError(
          fmt::format("{}: parameter '{}': OMPL refused the value '{}'", owner, key, value));
    }
  }
}

}  // namespace rtplan::ompl_bridge
