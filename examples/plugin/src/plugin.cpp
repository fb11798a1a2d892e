// The plugin's one entry point: `rtplan --plugin librtplan_example_plugin.so list` shows
// plain_rrt and slalom (docs/packaging.md).
#include "rtplan/framework/plugin.hpp"

#include "plain_rrt.hpp"
#include "slalom.hpp"

namespace {

void registerExample(rtplan::Registries& registries) {
  registries.planners.add(example::PlainRrt::entry());
  registries.environments.add(example::slalomEntry());
}

}  // namespace

RTPLAN_PLUGIN("rtplan_example", "1.0.0", registerExample);
