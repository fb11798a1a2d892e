#include "rtplan/experiments/outputs.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include <fmt/format.h>

#include "rtplan/framework/file_io.hpp"

namespace rtplan::experiments {
namespace fs = std::filesystem;
using Json = nlohmann::json;

namespace {

std::string scalarText(const Json& value) {
  if (value.is_null()) {
    return "";
  }
  if (value.is_string()) {
    return value.get<std::string>();
  }
  if (value.is_boolean()) {
    return value.get<bool>() ? "true" : "false";
  }
  if (value.is_array()) {
    std::string out;
    for (const Json& item : value) {
      out += (out.empty() ? "" : ";") + scalarText(item);
    }
    return out;
  }
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string csvCell(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) {
    return text;
  }
  std::string quoted = "\"";
  for (const char c : text) {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

/// The record flattened: params as param.<key>.
std::map<std::string, std::string> flatten(const Json& trial) {
  std::map<std::string, std::string> row;
  for (const auto& item : trial.items()) {
    if (item.key() == "fingerprint") {
      continue;  // its settings are columns already; the scenario hash is kept in the JSONL
    }
    if ((item.key() == "params" || item.key() == "resolved") && item.value().is_object()) {
      const std::string prefix = item.key() == "params" ? "param." : "resolved.";
      for (const auto& param : item.value().items()) {
        row[prefix + param.key()] = scalarText(param.value());
      }
    } else {
      row[item.key()] = scalarText(item.value());
    }
  }
  return row;
}

}  // namespace

void writeTrialsCsv(const std::string& path, const std::vector<Json>& trials) {
  const std::vector<std::string> leading = {"key",
                                            "suite",
                                            "config",
                                            "label",
                                            "scenario",
                                            "planner",
                                            "experiment",
                                            "samples",
                                            "repetition",
                                            "seed",
                                            "status",
                                            "planned_cost",
                                            "executed_cost",
                                            "planning_time_s",
                                            "planning_cpu_s",
                                            "arrival_time_s",
                                            "first_motion_s"};
  std::vector<std::map<std::string, std::string>> rows;
  std::set<std::string> others;
  for (const Json& trial : trials) {
    rows.push_back(flatten(trial));
    for (const auto& [key, value] : rows.back()) {
      if (std::find(leading.begin(), leading.end(), key) == leading.end()) {
        others.insert(key);
      }
    }
  }
  std::vector<std::string> columns = leading;
  columns.insert(columns.end(), others.begin(), others.end());
  std::ostringstream out;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    out << (i > 0 ? "," : "") << csvCell(columns[i]);
  }
  out << '\n';
  for (const auto& row : rows) {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      const auto it = row.find(columns[i]);
      out << (i > 0 ? "," : "") << (it == row.end() ? "" : csvCell(it->second));
    }
    out << '\n';
  }
  writeFileAtomically(path, out.str());
}

namespace {

const std::vector<std::string> kEndReasons = {"reached_goal", "collision", "planner_failed",
                                              "timeout", "error"};

/// One run property: its OMPL declaration and how to read it from a record.
struct RunProperty {
  std::string declaration;
  std::string (*value)(const Json&);
};

std::string field(const Json& t, const char* key) {
  return t.contains(key) && !t[key].is_null() ? scalarText(t[key]) : "";
}

std::string flag(bool b) { return b ? "1" : "0"; }

const std::vector<RunProperty>& runProperties() {
  static const std::vector<RunProperty> properties = {
      {"time REAL", [](const Json& t) { return field(t, "planning_time_s"); }},
      {"solved BOOLEAN",
       [](const Json& t) {
         return flag(t.contains("planning_time_s") && !t["planning_time_s"].is_null());
       }},
      {"solution length REAL", [](const Json& t) { return field(t, "planned_cost"); }},
      {"arrival time REAL", [](const Json& t) { return field(t, "arrival_time_s"); }},
      {"executed cost REAL", [](const Json& t) { return field(t, "executed_cost"); }},
      {"collision BOOLEAN",
       [](const Json& t) { return flag(t.value("status", "") == "collision"); }},
      {"end_reason ENUM",
       [](const Json& t) {
         const auto it = std::find(kEndReasons.begin(), kEndReasons.end(), t.value("status", ""));
         return std::to_string(it - kEndReasons.begin());
       }},
      {"graph states INTEGER", [](const Json& t) { return field(t, "tree_nodes"); }},
      {"planning cpu REAL", [](const Json& t) { return field(t, "planning_cpu_s"); }},
      {"first motion REAL", [](const Json& t) { return field(t, "first_motion_s"); }},
      {"tick cpu p99 REAL", [](const Json& t) { return field(t, "tick_cpu_p99_us"); }},
      {"tick cpu max REAL", [](const Json& t) { return field(t, "tick_cpu_max_us"); }},
      {"repetition INTEGER", [](const Json& t) { return field(t, "repetition"); }},
      // VARCHAR, not STRING: SQLite gives "STRING" numeric affinity, which would round the
      // 64-bit seed to a double in the Planner Arena database (scripts/ompl_log_db.py).
      {"planner seed VARCHAR(32)", [](const Json& t) { return field(t, "planner_seed"); }},
  };
  return properties;
}

}  // namespace

std::vector<std::string> writeOmplLogs(const std::string& dir, const std::vector<Json>& trials) {
  using GroupKey = std::tuple<std::string, int, std::int64_t>;  // scenario, experiment, samples
  std::map<GroupKey, std::map<std::string, std::vector<const Json*>>> groups;
  for (const Json& t : trials) {
    groups[{t.value("scenario", ""), t.value("experiment", 0), t.value("samples", std::int64_t{0})}]
          [t.value("config", t.value("planner", ""))]
              .push_back(&t);
  }
  fs::create_directories(dir);
  std::vector<std::string> paths;
  for (const auto& [key, configs] : groups) {
    const auto& [scenario, experiment, samples] = key;
    const std::string suite = configs.begin()->second.front()->value("suite", "rtplan");
    const std::string name = fmt::format("{}_{}_exp{}_n{}", suite, scenario, experiment, samples);
    const std::string path = (fs::path(dir) / (name + ".log")).string();
    std::ostringstream out;
    std::size_t runs = 0;
    double totalCpu = 0.0;
    for (const auto& [config, list] : configs) {
      runs = std::max(runs, list.size());
      for (const Json* t : list) {
        totalCpu += t->value("total_cpu_s", 0.0);
      }
    }
    out << "rtplan version 0.1.0\n"
        << "Experiment " << name << '\n'
        << "3 experiment properties\n"
        << "sample_count INTEGER = " << samples << '\n'
        << "experiment INTEGER = " << experiment << '\n'
        << "scenario VARCHAR(128) = " << scenario << '\n'
        << "Running on rtplan\n"
        << "Starting at unknown\n"
        << "<<<|\nrtplan experiment suite " << suite << ", scenario " << scenario << ", experiment "
        << experiment << ", " << samples << " samples; time = simulated time "
        << "to the first complete global path [s]\n|>>>\n"
        << "0 is the random seed\n"
        << configs.begin()->second.front()->value("time_limit_s", 0.0) << " seconds per run\n"
        << "0 MB per run\n"
        << runs << " runs per planner\n"
        << totalCpu << " seconds spent to collect the data\n"
        << "1 enum type\n"
        << "end_reason";
    for (const std::string& reason : kEndReasons) {
      out << '|' << reason;
    }
    out << '\n' << configs.size() << " planners\n";
    for (const auto& [config, list] : configs) {
      const Json& first = *list.front();
      out << config << '\n';
      std::vector<std::string> common = {"planner = " + first.value("planner", "")};
      if (first.contains("params") && first["params"].is_object()) {
        for (const auto& param : first["params"].items()) {
          common.push_back(param.key() + " = " + scalarText(param.value()));
        }
      }
      out << common.size() << " common properties\n";
      for (const std::string& line : common) {
        out << line << '\n';
      }
      out << runProperties().size() << " properties for each run\n";
      for (const RunProperty& p : runProperties()) {
        out << p.declaration << '\n';
      }
      out << list.size() << " runs\n";
      for (const Json* t : list) {
        for (const RunProperty& p : runProperties()) {
          out << p.value(*t) << "; ";
        }
        out << '\n';
      }
      out << ".\n";
    }
    writeFileAtomically(path, out.str());
    paths.push_back(path);
  }
  return paths;
}

}  // namespace rtplan::experiments
