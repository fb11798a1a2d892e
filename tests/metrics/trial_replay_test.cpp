// The replay recorder: observing a trial changes nothing in it, the frames are one per tick,
// and the tree rebuilt from the stored changes is the planner's final tree.
#include "rtplan/metrics/trial_replay.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/record_json.hpp"
#include "test_support.hpp"

namespace rtplan::metrics {
namespace {

using Json = nlohmann::json;
using Edge = std::tuple<std::int64_t, std::int64_t, std::int64_t, std::int64_t>;

TrialConfig shortDynamicTrial() {
  TrialConfig config;
  config.experiment = Experiment::kDynamic;
  config.samples = 400;
  config.seed = 3;
  config.timeLimitS = 6.0;
  return config;
}

std::int64_t fixedCm(double metres) { return std::llround(metres * kReplayScale); }

/// Applies the tree changes of every frame; returns the edges (child, parent positions in cm)
/// of the nodes present at the end, sorted.
std::vector<Edge> rebuildTree(const Json& frames, std::size_t& present, std::size_t& blocked) {
  std::vector<std::int64_t> x, y, parent;
  std::vector<int> isBlocked, isPresent;
  for (const Json& events : frames["tree"]) {
    if (events.contains("a")) {
      const Json& a = events["a"];
      for (std::size_t i = 0; i < a.size(); i += 4) {
        x.push_back(a[i].get<std::int64_t>());
        y.push_back(a[i + 1].get<std::int64_t>());
        parent.push_back(a[i + 2].get<std::int64_t>());
        isBlocked.push_back(a[i + 3].get<int>());
        isPresent.push_back(1);
      }
    }
    if (events.contains("p")) {
      const Json& p = events["p"];
      for (std::size_t i = 0; i < p.size(); i += 2) {
        parent[p[i].get<std::size_t>()] = p[i + 1].get<std::int64_t>();
      }
    }
    std::size_t id = 0;  // b and r are gap-coded
    for (const Json& gap : events.value("b", Json::array())) {
      id += gap.get<std::size_t>();
      isBlocked[id] ^= 1;
    }
    id = 0;
    for (const Json& gap : events.value("r", Json::array())) {
      id += gap.get<std::size_t>();
      isPresent[id] = 0;
    }
  }
  std::vector<Edge> edges;
  present = 0;
  blocked = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (isPresent[i] == 0) {
      continue;
    }
    ++present;
    blocked += static_cast<std::size_t>(isBlocked[i]);
    if (parent[i] >= 0) {
      const auto p = static_cast<std::size_t>(parent[i]);
      EXPECT_EQ(isPresent[p], 1) << "node " << i << " has a parent that left the tree";
      edges.emplace_back(x[i], y[i], x[p], y[p]);
    }
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

class TrialReplayTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TrialReplayTest, ObservingChangesNothingAndTheStoredChangesRebuildTheFinalTree) {
  const Scenario scene = testing::scenario("maze");
  const PlannerEntry& planner = testing::builtins().planners.get(GetParam());
  const TrialConfig config = shortDynamicTrial();
  const TrialResult plain = runTrial(scene, planner, config);

  TrialSimulation simulation(scene, planner, config);
  ReplayRecorder recorder(scene);
  while (!simulation.finished()) {
    simulation.step();
    recorder.observe(simulation);
  }
  const TrialResult observed = simulation.result();
  EXPECT_EQ(withoutCpuFields(toJson(observed.record)), withoutCpuFields(toJson(plain.record)));

  const Json data = recorder.data(observed);
  EXPECT_EQ(data["format"], "rtplan-replay/1");
  EXPECT_TRUE(data["has_tree"].get<bool>());
  const Json& frames = data["frames"];
  const auto ticks = static_cast<std::size_t>(observed.record.ticks);
  ASSERT_GT(ticks, 10U);
  for (const char* key : {"cpu_us", "status", "tree_size", "obstacles", "sensed", "path", "tree"}) {
    EXPECT_EQ(frames[key].size(), ticks) << key;
  }
  EXPECT_EQ(frames["robot"].size(), 2 * ticks);
  const Json& robot = frames["robot"];
  EXPECT_EQ(robot[2 * ticks - 2].get<std::int64_t>(),
            std::llround(observed.executedPath.back().x() * kReplayRobotScale));
  EXPECT_EQ(robot[2 * ticks - 1].get<std::int64_t>(),
            std::llround(observed.executedPath.back().y() * kReplayRobotScale));

  std::size_t present = 0;
  std::size_t blocked = 0;
  const std::vector<Edge> edges = rebuildTree(frames, present, blocked);
  const TreeSnapshot& tree = observed.finalTree;
  std::vector<Edge> expected;
  for (std::size_t i = 0; i < tree.positions.size(); ++i) {
    if (tree.parents[i] != TreeSnapshot::kNoParent) {
      const Vec2& p = tree.positions[static_cast<std::size_t>(tree.parents[i])];
      expected.emplace_back(fixedCm(tree.positions[i].x()), fixedCm(tree.positions[i].y()),
                            fixedCm(p.x()), fixedCm(p.y()));
    }
  }
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(present, tree.positions.size());
  EXPECT_EQ(edges, expected);
  EXPECT_EQ(frames["tree_size"].back().get<std::size_t>(), observed.record.treeNodes);
}

INSTANTIATE_TEST_SUITE_P(BuiltinPlanners, TrialReplayTest,
                         ::testing::Values("rt_fmt", "rt_rrt_star", "fmt_star", "rrt_star"));

TEST(TrialReplayPage, InlinesTheDataSoThatNoScriptEndsEarly) {
  Json data = {{"format", "rtplan-replay/1"},
               {"record", {{"planner", "p</script><b>"}, {"scenario", "s"}}},
               {"seeds", {{"seed", "1"}}}};
  const std::string page = renderReplayPage(data);
  EXPECT_EQ(page.find("@DATA@"), std::string::npos);
  EXPECT_EQ(page.find("@SCRIPT@"), std::string::npos);
  EXPECT_EQ(page.find("@TITLE@"), std::string::npos);
  EXPECT_EQ(page.find("p</script>"), std::string::npos);
  EXPECT_NE(page.find("p<\\/script>"), std::string::npos);
  EXPECT_EQ(page.find("http://"), std::string::npos) << "the page loads nothing from a network";
  EXPECT_EQ(page.find("https://"), std::string::npos);
}

}  // namespace
}  // namespace rtplan::metrics
