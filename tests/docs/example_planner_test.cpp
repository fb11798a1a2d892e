// Builds and runs the example plugin of docs/adding-a-planner.md, registered next to the
// built-ins exactly as the document says, so the document cannot rot.
#include <gtest/gtest.h>

#include "plain_rrt.hpp"
#include "rtplan/framework/record_json.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

TEST(ExamplePlanner, RegistersNextToTheBuiltinsAndSolvesWall) {
  Registries registries = makeBuiltinRegistries();
  registries.planners.add(examples::PlainRrt::entry());
  ASSERT_TRUE(registries.planners.contains("plain_rrt"));

  TrialConfig config;
  config.samples = 5000;
  config.seed = 3;
  const Scenario wall = testing::scenario("wall");
  const TrialResult result = runTrial(wall, registries.planners.get("plain_rrt"), config);
  EXPECT_EQ(result.record.status, TrialStatus::kReachedGoal);
  EXPECT_GE(*result.record.plannedCost, *wall.optimalCost);
  for (std::size_t i = 1; i < result.plannedPath.size(); ++i) {
    EXPECT_TRUE(wall.world->isSegmentFree(result.plannedPath[i - 1], result.plannedPath[i],
                                          wall.robot.radius));
  }
  // Deterministic like every plugin: the same seed gives the same record.
  const TrialResult again = runTrial(wall, registries.planners.get("plain_rrt"), config);
  EXPECT_EQ(withoutCpuFields(toJson(result.record)), withoutCpuFields(toJson(again.record)));
}

TEST(ExamplePlanner, ItsParametersAreValidated) {
  TrialConfig config;
  config.plannerParams = {{"range", "-1"}};
  EXPECT_THROW(runTrial(testing::scenario("wall"), examples::PlainRrt::entry(), config),
               ConfigError);
}

}  // namespace
}  // namespace rtplan
