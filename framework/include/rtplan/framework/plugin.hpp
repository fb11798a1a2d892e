#pragma once

// The entry point of an rtplan runtime plugin (docs/packaging.md). A plugin is a shared
// library (a CMake MODULE linking rtplan::framework) with one source line
//
//   RTPLAN_PLUGIN("my_planners", "1.2.0", registerMyPlanners);
//
// where `void registerMyPlanners(rtplan::Registries&)` adds its planners and scenarios. The
// host (rtplan --plugin, RTPLAN_PLUGIN_PATH, a suite's "plugins") finds the C symbol
// `rtplan_plugin_info`, reads its ABI number before anything else, and only then calls the
// registration function; it sets every entry's provenance itself.

#include <cstdint>
#include <type_traits>

#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/version.hpp"

namespace rtplan {

/// The plugin ABI this rtplan loads (RTPLAN_PLUGIN_ABI_VERSION; its history and when it changes:
/// docs/packaging.md).
inline constexpr std::uint32_t kPluginAbiVersion = RTPLAN_PLUGIN_ABI_VERSION;

/// What a plugin exports under the C name `rtplan_plugin_info`. `abiVersion` is the first
/// member in every ABI, so that any host can read it from any plugin; the other members are
/// read only when it matches.
struct PluginInfo {
  std::uint32_t abiVersion;
  const char* name;           ///< the plugin's name: the records' planner_origin
  const char* version;        ///< the plugin's own version: the records' planner_version
  const char* rtplanVersion;  ///< the rtplan release the plugin was built against
  void (*registerPlugin)(Registries& registries);
};
static_assert(std::is_standard_layout_v<PluginInfo> && std::is_trivial_v<PluginInfo>,
              "PluginInfo is read by address from a library built elsewhere");

}  // namespace rtplan

/// The exported symbol's name, for the host's dlsym.
#define RTPLAN_PLUGIN_SYMBOL_NAME "rtplan_plugin_info"

/// Defines the plugin's entry point. Use it once per plugin library, at namespace scope.
/// `name` and `version` are string literals; `registerFunction` names a function
/// `void (rtplan::Registries&)`. The object is constant-initialised, so the host can read it
/// without running any of the plugin's code.
#define RTPLAN_PLUGIN(name, version, registerFunction)                                         \
  extern "C" __attribute__((visibility("default")))                                            \
  const ::rtplan::PluginInfo rtplan_plugin_info = {::rtplan::kPluginAbiVersion, name, version, \
                                                   RTPLAN_VERSION_STRING, &(registerFunction)}
