// `rtplan diff`: two sets of trial records compared trial by trial, measurements aside.
#include "rtplan/experiments/records_diff.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"

namespace rtplan::experiments {
using Json = nlohmann::json;

namespace {

/// The configuration that names a trial run outside a suite (docs/trial-record.md).
constexpr const char* kConfigurationFields[] = {
    "scenario", "planner",     "experiment",     "samples",      "seed",       "dt",
    "n_e",      "budget_mode", "tick_budget_us", "time_limit_s", "tick_clock", "params"};

/// The record without its measurements (withoutCpuFields: the "_cpu_" fields at any depth)
/// and without the ignored top-level fields.
Json comparable(const Json& record, const std::vector<std::string>& ignored) {
  Json out = withoutCpuFields(record);
  for (const std::string& field : ignored) {
    out.erase(field);
  }
  return out;
}

struct Entry {
  Json record;        ///< as compared
  std::string label;  ///< what the output calls the trial
  std::size_t line;
};

struct Keyed {
  std::vector<std::string> order;  ///< trial keys in file order
  std::map<std::string, Entry> entries;
};

/// A suite record's key, or scenario/planner/experiment/samples/seed and the line (the
/// parameters, part of the key, are too long to print).
std::string labelOf(const Json& record, const std::string& key, std::size_t line) {
  if (record.contains("key") && record["key"].is_string()) {
    return key;
  }
  return fmt::format("{}/{}/exp{}/n{}/seed{} (line {})", record.value("scenario", "?"),
                     record.value("planner", "?"), record.value("experiment", 0),
                     record.value("samples", std::uint64_t{0}),
                     record.value("seed", std::uint64_t{0}), line);
}

Keyed readRecords(const std::string& path, const RecordsDiffOptions& options) {
  // A regular file or a pipe (`<(...)`); a directory or a device (/dev/zero: one endless
  // line) is refused before it is read.
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!error && std::filesystem::is_directory(status)) {
    throw ConfigError(fmt::format("{}: a directory, not a file of trial records", path));
  }
  if (!error && !std::filesystem::is_regular_file(status) && !std::filesystem::is_fifo(status)) {
    throw ConfigError(fmt::format("{}: not a regular file or a pipe", path));
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw ConfigError(fmt::format("{}: cannot open the file", path));
  }
  Keyed keyed;
  std::string line;
  std::size_t number = 0;
  while (std::getline(file, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) {
      continue;
    }
    const std::string source = fmt::format("{}:{}", path, number);
    Json record = Json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.is_object()) {
      throw ConfigError(fmt::format(
          "{}: not a JSON object (a trial record per line; a run that was killed may have left "
          "a truncated last line)",
          source));
    }
    (void)fromJson(record, source);  // a trial record, every field of the right type
    const std::string key = recordKey(record);
    const auto [it, fresh] = keyed.entries.emplace(
        key,
        Entry{comparable(record, options.ignoredFields), labelOf(record, key, number), number});
    if (!fresh) {
      throw ConfigError(fmt::format("{}: the trial of line {} again ({})", source, it->second.line,
                                    it->second.label));
    }
    keyed.order.push_back(key);
  }
  if (file.bad()) {
    throw ConfigError(fmt::format("{}: read error", path));
  }
  return keyed;
}

std::string valueAt(const Json& record, const std::string& pointer) {
  const Json::json_pointer at(pointer);
  return record.contains(at) ? record.at(at).dump() : std::string("(absent)");
}

}  // namespace

std::string recordKey(const Json& record) {
  if (record.contains("key") && record["key"].is_string()) {
    return record["key"].get<std::string>();
  }
  Json configuration = Json::object();
  for (const char* field : kConfigurationFields) {
    if (record.contains(field)) {
      configuration[field] = record[field];
    }
  }
  return configuration.dump();
}

RecordsDiff diffRecords(const std::string& beforePath, const std::string& afterPath,
                        const RecordsDiffOptions& options) {
  const Keyed before = readRecords(beforePath, options);
  const Keyed after = readRecords(afterPath, options);
  RecordsDiff diff;
  diff.before = before.order.size();
  diff.after = after.order.size();
  for (const std::string& key : before.order) {
    const Entry& mine = before.entries.at(key);
    const auto other = after.entries.find(key);
    if (other == after.entries.end()) {
      diff.onlyBefore.push_back(mine.label);
      continue;
    }
    const Json& a = mine.record;
    const Json& b = other->second.record;
    if (a == b) {
      ++diff.identical;
      continue;
    }
    ++diff.differing;
    if (diff.shown.size() < options.maxTrialsShown) {
      const Json patch = Json::diff(a, b);
      TrialDifference trial{mine.label, patch.size(), {}};
      for (const Json& op : patch) {
        if (trial.fields.size() == options.maxFieldsShown) {
          break;
        }
        const std::string pointer = op.at("path").get<std::string>();
        trial.fields.push_back({pointer, valueAt(a, pointer), valueAt(b, pointer)});
      }
      diff.shown.push_back(std::move(trial));
    }
  }
  for (const std::string& key : after.order) {
    if (before.entries.count(key) == 0) {
      diff.onlyAfter.push_back(after.entries.at(key).label);
    }
  }
  return diff;
}

}  // namespace rtplan::experiments
