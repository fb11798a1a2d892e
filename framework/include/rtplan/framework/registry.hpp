#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/version.hpp"

namespace rtplan {

/// A string-keyed table of plugins, filled by explicit registration calls (never by static
/// initialisers; cpp-style.md 3.3 says why). `Entry` must have `name`.
template <typename Entry>
class Registry {
 public:
  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void add(Entry entry) {
    const std::string name = entry.name;
    if (!entries_.emplace(name, std::move(entry)).second) {
      throw ConfigError(fmt::format("{} '{}' is registered twice", kind_, name));
    }
  }

  const Entry& get(std::string_view name) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) {
      throw ConfigError(
          fmt::format("unknown {} '{}'; known: {}", kind_, name, fmt::join(names(), ", ")));
    }
    return it->second;
  }

  bool contains(std::string_view name) const { return entries_.find(name) != entries_.end(); }

  /// Sorted names.
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const auto& [name, entry] : entries_) {
      out.push_back(name);
    }
    return out;
  }

 private:
  std::string kind_;
  std::map<std::string, Entry, std::less<>> entries_;
};

/// Where a registry entry comes from. The plugin loader sets it on every entry a plugin
/// registers, whatever the plugin put there; built-in entries keep the default.
struct Provenance {
  std::string origin = "builtin";               ///< "builtin" or the plugin's name
  std::string version = RTPLAN_VERSION_STRING;  ///< the plugin's version; rtplan's for built-ins
  std::string library;                          ///< the plugin's shared library; "" for built-ins
};

/// Creates a planner for one trial. The Rng is the planner's own stream.
using PlannerFactory =
    std::function<std::unique_ptr<Planner>(const PlanningProblem&, const ParamSet&, Rng)>;

/// What a planner declares it can do. The conformance suite adapts its checks to these, and
/// `rtplan list` shows them; a wrong declaration fails the suite.
struct PlannerCapabilities {
  /// Keeps its tree rooted at the robot across ticks and gives local paths before a global
  /// one exists (RT-FMT, RT-RRT*); otherwise a batch planner that plans once, then is followed.
  bool realTime = false;
  /// A real-time planner whose local paths lead the robot away from the root before a global
  /// path exists (the paper's promise). RT-FMT's paper preset does not: eq. (4) is always
  /// minimised by the root itself (docs/rt-fmt.md).
  bool movesBeforeGlobalPath = false;
  /// Keeps improving its solution after the first one: in a static world with the robot
  /// waiting, the cost of its path to the goal never increases.
  bool anytime = false;
  /// Every iterate() and every tick does an amount of work bounded independently of the tree
  /// size (its counters grow like log n per tick, not like n).
  bool boundedIteration = false;
  /// The same seed gives the same record in iteration-budget mode.
  bool deterministic = true;
  /// A new goal in updateContext is served from the kept tree.
  bool supportsGoalChange = false;
};

struct PlannerEntry {
  std::string name;     ///< registry key, e.g. "fmt_star"
  std::string summary;  ///< one line: what it is and its paper
  PlannerCapabilities capabilities;
  ParamSchema schema;
  PlannerFactory factory;
  Provenance provenance;
};

/// Builds a scenario; generators may use the parameters.
using EnvironmentFactory = std::function<Scenario(const ParamSet&)>;

struct EnvironmentEntry {
  std::string name;
  std::string summary;
  ParamSchema schema;
  EnvironmentFactory factory;
  Provenance provenance;
};

using PlannerRegistry = Registry<PlannerEntry>;
using EnvironmentRegistry = Registry<EnvironmentEntry>;

struct Registries {
  PlannerRegistry planners{"planner"};
  EnvironmentRegistry environments{"scenario"};
};

}  // namespace rtplan
