#include "rtplan/metrics/suite_trial.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"

namespace rtplan::metrics {
namespace {

using nlohmann::json;

constexpr std::string_view kErrorStatus = "error";

/// Field access with errors of the form "<source>: /<field>: <problem>", the same form
/// rtplan::fromJson uses for the record's own fields.
class FieldReader {
 public:
  FieldReader(const json& object, std::string_view source) : object_(object), source_(source) {}

  [[noreturn]] void fail(std::string_view field, std::string_view problem) const {
    throw ConfigError(fmt::format("{}: /{}: {}", source_, field, problem));
  }

  bool has(std::string_view field) const { return object_.contains(field); }

  const json& required(std::string_view field) const {
    const auto it = object_.find(field);
    if (it == object_.end()) {
      fail(field, "missing");
    }
    return *it;
  }

  std::string string(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_string()) {
      fail(field, fmt::format("expected a string, found {}", v.type_name()));
    }
    return v.get<std::string>();
  }

  std::int64_t integer(std::string_view field, std::int64_t min, std::int64_t max) const {
    const json& v = required(field);
    if (!v.is_number_integer() ||
        (v.is_number_unsigned() &&
         v.get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))) {
      fail(field, fmt::format("expected an integer, found {}",
                              v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
    }
    const auto x = v.get<std::int64_t>();
    if (x < min || x > max) {
      fail(field, fmt::format("must be in [{}, {}], got {}", min, max, x));
    }
    return x;
  }

  std::uint64_t unsignedInteger(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_number_integer() || (!v.is_number_unsigned() && v.get<std::int64_t>() < 0)) {
      fail(field, fmt::format("expected a non-negative integer, found {}",
                              v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
    }
    return v.get<std::uint64_t>();
  }

  std::vector<std::string> strings(std::string_view field) const {
    const json& v = required(field);
    if (!v.is_array()) {
      fail(field, fmt::format("expected an array of strings, found {}", v.type_name()));
    }
    std::vector<std::string> out;
    for (const json& item : v) {
      if (!item.is_string()) {
        fail(field,
             fmt::format("expected an array of strings, found an element {}",
                         item.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)));
      }
      out.push_back(item.get<std::string>());
    }
    return out;
  }

 private:
  const json& object_;
  std::string_view source_;
};

TrialIdentity readIdentity(const FieldReader& in) {
  TrialIdentity id;
  id.suite = in.string("suite");
  id.key = in.string("key");
  id.config = in.string("config");
  id.label = in.string("label");
  id.repetition = static_cast<int>(in.integer("repetition", 0, std::numeric_limits<int>::max()));
  // Optional: records written before claim sets existed have none.
  if (in.has("claims")) {
    id.claimSets = in.strings("claims");
  }
  return id;
}

}  // namespace

std::string_view SuiteTrial::status() const {
  return error ? kErrorStatus : toString(record.status);
}

const std::string& SuiteTrial::config() const {
  return identity ? identity->config : record.planner;
}

const std::string& SuiteTrial::label() const { return identity ? identity->label : config(); }

json toJson(const SuiteTrial& trial) {
  json out;
  if (trial.error) {
    const TrialRecord& r = trial.record;
    out = {{"scenario", r.scenario},
           {"planner", r.planner},
           {"experiment", r.experiment},
           {"samples", r.samples},
           {"seed", r.seed},
           {"status", kErrorStatus},
           {"error", toValidUtf8(*trial.error)}};
  } else {
    out = toJson(trial.record);
  }
  if (trial.identity) {
    const TrialIdentity& id = *trial.identity;
    out["suite"] = id.suite;
    out["key"] = id.key;
    out["config"] = id.config;
    out["label"] = id.label;
    out["repetition"] = id.repetition;
    out["claims"] = id.claimSets;
  }
  return out;
}

SuiteTrial suiteTrialFromJson(const json& object, std::string_view source) {
  if (!object.is_object()) {
    throw ConfigError(
        fmt::format("{}: expected a trial record object, found {}", source, object.type_name()));
  }
  const FieldReader in(object, source);
  SuiteTrial trial;
  if (object.contains("key")) {
    trial.identity = readIdentity(in);
  }
  const auto status = object.find("status");
  if (status != object.end() && *status == kErrorStatus) {
    trial.error = in.string("error");
    TrialRecord& r = trial.record;
    r.scenario = in.string("scenario");
    r.planner = in.string("planner");
    r.experiment = static_cast<int>(in.integer("experiment", 1, 3));
    r.samples = static_cast<std::size_t>(in.unsignedInteger("samples"));
    r.seed = in.unsignedInteger("seed");
  } else {
    trial.record = rtplan::fromJson(object, source);
  }
  return trial;
}

std::vector<std::size_t> canonicalOrder(const std::vector<SuiteTrial>& trials) {
  std::vector<std::pair<std::string, std::string>> sortKeys;
  sortKeys.reserve(trials.size());
  for (const SuiteTrial& t : trials) {
    sortKeys.emplace_back(t.identity ? t.identity->key : std::string(),
                          toJson(t).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  std::vector<std::size_t> order(trials.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return sortKeys[a] < sortKeys[b]; });
  return order;
}

void sortCanonically(std::vector<SuiteTrial>& trials) {
  std::vector<SuiteTrial> sorted;
  sorted.reserve(trials.size());
  for (const std::size_t i : canonicalOrder(trials)) {
    sorted.push_back(std::move(trials[i]));
  }
  trials = std::move(sorted);
}

}  // namespace rtplan::metrics
