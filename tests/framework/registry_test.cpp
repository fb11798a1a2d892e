#include "rtplan/framework/registry.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

// The completeness tests pin the registry keys: result files depend on them, so a forgotten
// registration or a renamed key must fail here.
TEST(Registry, BuiltinPlannersAreExactlyThese) {
  EXPECT_THAT(testing::builtins().planners.names(),
              ElementsAre("fmt_star", "rrt_star", "rt_fmt", "rt_rrt_star"));
}

TEST(Registry, BuiltinEnvironmentsAreExactlyThese) {
  EXPECT_THAT(testing::builtins().environments.names(),
              ElementsAre("dynamic", "maze", "mine", "random_boxes", "wall"));
}

TEST(Registry, UnknownNameListsTheKnownOnes) {
  try {
    testing::builtins().planners.get("rt_fmtt");
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("unknown planner 'rt_fmtt'"));
    EXPECT_THAT(e.what(), HasSubstr("fmt_star, rrt_star, rt_fmt, rt_rrt_star"));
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

TEST(Registry, EveryPlannerDeclaresDocumentedParameters) {
  for (const std::string& name : testing::builtins().planners.names()) {
    const PlannerEntry& entry = testing::builtins().planners.get(name);
    EXPECT_FALSE(entry.summary.empty()) << name;
    for (const ParamSpec& spec : entry.schema.specs()) {
      EXPECT_FALSE(spec.doc.empty()) << name << "." << spec.key;
    }
    // The defaults themselves must pass validation.
    EXPECT_NO_THROW(ParamSet::resolve(entry.schema, {}, name)) << name;
  }
}

}  // namespace
}  // namespace rtplan
