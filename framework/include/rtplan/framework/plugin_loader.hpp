#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rtplan/framework/registry.hpp"

namespace rtplan {

/// A plugin library that was loaded, and what it added to the registries.
struct LoadedPlugin {
  std::string name;
  std::string version;
  std::string rtplanVersion;  ///< the rtplan release it was built against
  std::string library;        ///< canonical path of the shared library
  std::vector<std::string> planners;
  std::vector<std::string> scenarios;
};

/// Loads runtime plugins (rtplan/framework/plugin.hpp) into a set of registries. Every problem
/// (no such file, not a shared library, no entry point, another plugin ABI, a malformed entry
/// point, a name that is already taken, a registration that throws) is a one-line ConfigError
/// "plugin '<path>': <problem>", and leaves the registries as they were. Libraries stay loaded
/// for the life of the process: the entries' factories, and every planner they make, point
/// into them.
class PluginLoader {
 public:
  explicit PluginLoader(Registries& registries) : registries_(registries) {}

  /// Loads one library (a path, relative to the working directory or absolute). Loading the
  /// same file again, under any spelling of its path, does nothing and returns it again.
  LoadedPlugin load(const std::string& path);

  /// Loads every entry of a colon-separated list (the RTPLAN_PLUGIN_PATH grammar): a file is
  /// loaded; a directory's "*.so" files are loaded in sorted order; empty entries are skipped;
  /// an entry that does not exist is an error.
  void loadSearchPath(std::string_view searchPath);

  /// In load order.
  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

 private:
  Registries& registries_;
  std::vector<LoadedPlugin> plugins_;
};

}  // namespace rtplan
