// A plugin of another ABI (planner contract v1): the host must refuse it after reading the
// ABI number, before it calls anything, so its registration function aborts the process.
#include <cstdlib>

#include "rtplan/framework/plugin.hpp"

namespace {

void mustNotBeCalled(rtplan::Registries& /*registries*/) { std::abort(); }

}  // namespace

static_assert(rtplan::kPluginAbiVersion != 1, "the test needs another ABI number");

// NOLINTNEXTLINE(readability-identifier-naming): the symbol name is the plugin ABI (dlsym)
extern "C" __attribute__((visibility("default"))) const rtplan::PluginInfo rtplan_plugin_info = {
    1, "old_abi_plugin", "0.0.1", "0.0.0", &mustNotBeCalled};
