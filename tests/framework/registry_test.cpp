#include "rtplan/framework/registry.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// The completeness tests pin the registry keys: result files depend on them, so a forgotten
// registration or a renamed key must fail here. A new built-in planner is one more name in
// this list (sorted), and nowhere else in the tests.
const std::vector<std::string> kBuiltinPlanners = {"fmt_star", "rrt_star", "rt_fmt", "rt_rrt_star"};

TEST(Registry, BuiltinPlannersAreExactlyThese) {
  EXPECT_EQ(testing::builtins().planners.names(), kBuiltinPlanners)
      << "planners/src/register.cpp and this list disagree";
}

TEST(Registry, BuiltinEnvironmentsAreExactlyThese) {
  EXPECT_THAT(testing::builtins().environments.names(),
              ElementsAre("crossing", "crowd", "dynamic", "maze", "maze_tour", "mine", "mine_tour",
                          "narrow_passage", "random_boxes", "wall"));
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
  try {
    testing::builtins().planners.get("rt_fmtt");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown planner 'rt_fmtt'"));
    EXPECT_THAT(e.what(), HasSubstr(fmt::format("{}", fmt::join(kBuiltinPlanners, ", "))));
  }
}

TEST(Registry, DuplicateRegistrationIsRejected) {
  PlannerRegistry registry("planner");
  PlannerEntry entry;
  entry.name = "p";
  registry.add(entry);
  EXPECT_THROW(registry.add(entry), ConfigError);
  EXPECT_TRUE(registry.contains("p"));
}

}  // namespace
}  // namespace rtplan
