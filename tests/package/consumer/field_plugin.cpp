// A scenario plugin built against the installed package: an empty 30 x 10 m field.
#include <memory>
#include <vector>

#include "rtplan/framework/plugin.hpp"

namespace {

void registerConsumerPlugin(rtplan::Registries& registries) {
  rtplan::EnvironmentEntry entry;
  entry.name = "consumer_field";
  entry.summary = "an empty 30 x 10 m field (the package consumer test)";
  entry.factory = [](const rtplan::ParamSet&) {
    rtplan::Scenario s;
    s.name = "consumer_field";
    s.description = "An empty 30 x 10 m field.";
    s.world = std::make_shared<const rtplan::StaticWorld>(
        rtplan::Box{rtplan::Vec2(0.0, 0.0), rtplan::Vec2(30.0, 10.0)}, std::vector<rtplan::Box>{},
        std::vector<rtplan::Circle>{});
    s.start = rtplan::Vec2(1.0, 5.0);
    s.goal = rtplan::Vec2(29.0, 5.0);
    return s;
  };
  registries.environments.add(entry);
}

}  // namespace

RTPLAN_PLUGIN("consumer_plugin", "0.0.1", registerConsumerPlugin);
