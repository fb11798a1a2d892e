// RT-FMT's density cap (ours, `density_cap`): planner_kit::thinToDensity keeps exactly what
// RT-RRT*'s density rule keeps, in draw order; the planner with the cap keeps the density of
// its tree bounded at any sample budget, so UpdateContext and the cost bookkeeping do about
// as much work per tick at 45 000 samples as at 4500. Without the cap they grow with n.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rt_fmt/rt_fmt.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/trial.hpp"
#include "rtplan/planner_kit/sampling.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

/// The rule written out directly: each point against every point kept before it.
std::vector<Vec2> thinByBruteForce(const std::vector<Vec2>& points, double radius,
                                   std::size_t kMax) {
  std::vector<Vec2> kept;
  for (const Vec2& p : points) {
    std::size_t close = 0;
    for (const Vec2& q : kept) {
      close += (q - p).squaredNorm() < radius * radius ? 1U : 0U;
    }
    if (close < kMax) {
      kept.push_back(p);
    }
  }
  return kept;
}

TEST(DensityCap, ThinningKeepsWhatTheRuleKeepsInDrawOrder) {
  Rng rng(11);
  std::vector<Vec2> points;
  for (int i = 0; i < 3000; ++i) {
    const double x = rng.uniform(-12.0, 7.0);  // x first: argument order is unspecified
    points.emplace_back(x, rng.uniform(-3.0, 4.0));
  }
  for (int i = 0; i < 200; ++i) {  // a dense cluster that straddles cell borders at 0
    const double x = rng.uniform(-0.3, 0.3);
    points.emplace_back(x, rng.uniform(-0.3, 0.3));
  }
  points.emplace_back(points[5] + Vec2(0.5, 0.0));  // exactly at the radius: not within it
  for (const std::size_t kMax : {1U, 3U, 5U, 12U}) {
    const std::vector<Vec2> kept = planner_kit::thinToDensity(points, 0.5, kMax);
    const std::vector<Vec2> expected = thinByBruteForce(points, 0.5, kMax);
    ASSERT_EQ(kept.size(), expected.size()) << "k_max " << kMax;
    for (std::size_t i = 0; i < kept.size(); ++i) {
      ASSERT_EQ(kept[i], expected[i]) << "k_max " << kMax << ", kept point " << i;
    }
    EXPECT_LT(kept.size(), points.size()) << "k_max " << kMax;
  }
}

TEST(DensityCap, ATinyRadiusKeepsAllButExactDuplicates) {
  // Cells of the radius's size would be far too many: the shared grid coarsens instead.
  const std::vector<Vec2> points = {Vec2(10.0, -10.0), Vec2(10.0, -10.0), Vec2(10.0, -9.0),
                                    Vec2(-3.0, 4.0)};
  EXPECT_EQ(planner_kit::thinToDensity(points, 1e-150, 1).size(), 3U);
}

TEST(DensityCap, ZeroOrNoRadiusKeepsEveryPoint) {
  const std::vector<Vec2> points = {Vec2(0.0, 0.0), Vec2(0.0, 0.0), Vec2(0.1, 0.0)};
  EXPECT_EQ(planner_kit::thinToDensity(points, 1.0, 0).size(), 3U);
  EXPECT_EQ(planner_kit::thinToDensity(points, 0.0, 1).size(), 3U);
  EXPECT_EQ(planner_kit::thinToDensity(points, 1.0, 1).size(), 1U);
}

/// Per-tick work of one maze Experiment 3 trial (seed 2): tree nodes found within r_b per
/// context, and cost-bookkeeping node updates per tick.
struct TickWork {
  double sensedPerTick = 0.0;
  double updatesPerTick = 0.0;
  std::size_t samplesKept = 0;
};

TickWork tickWork(std::size_t samples, const std::string& densityCap) {
  TrialConfig config = testing::trialConfig(Experiment::kDynamic, samples, 2);
  config.plannerParams["density_cap"] = densityCap;
  TickWork work;
  std::int64_t ticks = 0;
  testing::runTicked(testing::scenario("maze"), testing::builtins().planners.get("rt_fmt"), config,
                     [&](const Planner& planner, std::int64_t tick) {
                       const auto& rtFmt = dynamic_cast<const planners::RtFmt&>(planner);
                       ticks = tick + 1;
                       work.sensedPerTick = static_cast<double>(rtFmt.sensedNodes());
                       work.updatesPerTick = static_cast<double>(rtFmt.counters().nodeUpdates);
                       work.samplesKept = rtFmt.samplesKept();
                     });
  work.sensedPerTick /= static_cast<double>(ticks);
  work.updatesPerTick /= static_cast<double>(ticks);
  return work;
}

TEST(DensityCap, KeepsTheTreesDensityAndTheTicksWorkNearlyFlatFrom4500To45000Samples) {
  const TickWork small = tickWork(4500, "5");
  const TickWork large = tickWork(45000, "5");
  // The cap thins 4500 samples a little and 45 000 a lot (3878 and 7049 here).
  EXPECT_GT(small.samplesKept, 3000U);
  EXPECT_LT(small.samplesKept, 4500U);
  EXPECT_LT(large.samplesKept, 2 * small.samplesKept);
  EXPECT_LT(large.sensedPerTick, 2.0 * small.sensedPerTick);
  EXPECT_LT(large.updatesPerTick, 2.0 * small.updatesPerTick);
  // Without the cap the nodes within r_b grow with the density (about tenfold).
  const TickWork uncapped = tickWork(45000, "0");
  EXPECT_EQ(uncapped.samplesKept, 45000U);
  EXPECT_GT(uncapped.sensedPerTick, 4.0 * large.sensedPerTick);
  EXPECT_GT(uncapped.updatesPerTick, 4.0 * large.updatesPerTick);
}

TEST(DensityCap, NoOpenDiscOfHalfTheDistanceHoldsMoreThanKMaxPoints) {
  // If one did, the last of its k_max + 1 points to be kept had k_max kept points closer
  // than the distance: the rule would have dropped it.
  Rng rng(5);
  std::vector<Vec2> points;
  for (int i = 0; i < 20000; ++i) {
    const double x = rng.uniform(0.0, 20.0);
    points.emplace_back(x, rng.uniform(0.0, 10.0));
  }
  constexpr std::size_t kMax = 4;
  constexpr double kDistance = 0.8;
  const std::vector<Vec2> kept = planner_kit::thinToDensity(points, kDistance, kMax);
  ASSERT_LT(kept.size(), 2000U);
  std::size_t fullest = 0;
  for (const Vec2& centre : kept) {
    std::size_t inside = 0;
    for (const Vec2& q : kept) {
      inside += (q - centre).norm() < kDistance / 2.0 ? 1U : 0U;
    }
    fullest = std::max(fullest, inside);
  }
  EXPECT_LE(fullest, kMax);
  EXPECT_GE(fullest, 2U) << "the discs are not trivially empty";
}

TEST(DensityCap, ThePlannerKeepsTheThinnedSamplesAndSizesRnForThem) {
  const Scenario maze = testing::scenario("maze");
  const PlanningProblem problem = planningProblem(maze, 20000);
  Rng rng(3);
  const std::vector<Vec2> drawn =
      planner_kit::sampleFree(*problem.world, problem.robotRadius, 20000, 20000000, rng).points;
  ASSERT_EQ(drawn.size(), 20000U);
  planners::RtFmtParams capped;
  capped.densityCap = 5;
  const planners::RtFmt all(problem, planners::RtFmtParams{}, drawn);
  const planners::RtFmt thinned(problem, capped, drawn);
  const std::size_t expected = planner_kit::thinToDensity(drawn, problem.robotRadius, 5).size();
  EXPECT_EQ(thinned.samplesKept(), expected);
  EXPECT_EQ(thinned.nodeCount(), expected + 2) << "the samples, x_s and x_g";
  EXPECT_EQ(all.samplesKept(), 20000U);
  EXPECT_GT(thinned.radius(), 1.5 * all.radius()) << "eq. (1) for the kept samples";
  const auto settingOf = [](const planners::RtFmt& planner) {
    std::string value;
    for (const auto& [key, v] : planner.resolvedSettings()) {
      value = key == "samples_kept" ? v : value;
    }
    return value;
  };
  EXPECT_EQ(settingOf(thinned), std::to_string(expected));
  EXPECT_EQ(settingOf(all), "") << "records without the cap keep their fields";
}

}  // namespace
}  // namespace rtplan
