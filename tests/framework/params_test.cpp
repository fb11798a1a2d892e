#include "rtplan/framework/params.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan {
namespace {

using ::testing::HasSubstr;

ParamSchema exampleSchema() {
  ParamSchema schema;
  schema.addReal("gamma_s", 1.1, 0.1, 50, "radius multiplier")
      .addInt("n_e", 32, 1, 4096, "iterations per tick")
      .addBool("guard", true, "reopen guard")
      .addChoice("radius_log", "ln", {"ln", "log10"}, "logarithm");
  return schema;
}

std::string errorOf(const ParamOverrides& overrides) {
  try {
    ParamSet::resolve(exampleSchema(), overrides, "planner 'x'");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Params, DefaultsApplyWhenNothingIsOverridden) {
  const ParamSet set = ParamSet::resolve(exampleSchema(), {}, "planner 'x'");
  EXPECT_DOUBLE_EQ(set.real("gamma_s"), 1.1);
  EXPECT_EQ(set.integer("n_e"), 32);
  EXPECT_TRUE(set.flag("guard"));
  EXPECT_EQ(set.choice("radius_log"), "ln");
  EXPECT_EQ(set.values().size(), 4U);
}

TEST(Params, OverridesAreParsedByType) {
  const ParamSet set = ParamSet::resolve(
      exampleSchema(),
      {{"gamma_s", "2.5"}, {"n_e", "8"}, {"guard", "false"}, {"radius_log", "log10"}},
      "planner 'x'");
  EXPECT_DOUBLE_EQ(set.real("gamma_s"), 2.5);
  EXPECT_EQ(set.integer("n_e"), 8);
  EXPECT_FALSE(set.flag("guard"));
  EXPECT_EQ(set.choice("radius_log"), "log10");
}

TEST(Params, UnknownKeyIsAnErrorListingTheKnownOnes) {
  const std::string message = errorOf({{"gama_s", "1"}});
  EXPECT_THAT(message, HasSubstr("planner 'x'"));
  EXPECT_THAT(message, HasSubstr("unknown parameter 'gama_s'"));
  EXPECT_THAT(message, HasSubstr("gamma_s, n_e, guard, radius_log"));
}

TEST(Params, BadValuesNameTheKeyAndTheProblem) {
  EXPECT_THAT(errorOf({{"gamma_s", "abc"}}), HasSubstr("'gamma_s': expected a number"));
  EXPECT_THAT(errorOf({{"gamma_s", "1.5x"}}), HasSubstr("expected a number"));
  EXPECT_THAT(errorOf({{"gamma_s", "nan"}}), HasSubstr("must be finite"));
  EXPECT_THAT(errorOf({{"gamma_s", "100"}}), HasSubstr("must be in [0.1, 50]"));
  EXPECT_THAT(errorOf({{"n_e", "2.5"}}), HasSubstr("expected an integer"));
  EXPECT_THAT(errorOf({{"n_e", "0"}}), HasSubstr("must be in [1, 4096]"));
  EXPECT_THAT(errorOf({{"guard", "yes"}}), HasSubstr("expected true or false"));
  EXPECT_THAT(errorOf({{"radius_log", "log2"}}), HasSubstr("expected one of ln, log10"));
}

TEST(Params, DuplicateDeclarationIsRejected) {
  ParamSchema schema;
  schema.addBool("a", true, "doc");
  EXPECT_THROW(schema.addReal("a", 1, 0, 2, "doc"), ConfigError);
}

TEST(Params, AssignmentParsing) {
  EXPECT_EQ(parseAssignment("gamma_s=1.5"),
            std::make_pair(std::string("gamma_s"), std::string("1.5")));
  EXPECT_EQ(parseAssignment("k=").second, "");
  EXPECT_THROW(parseAssignment("gamma_s"), ConfigError);
  EXPECT_THROW(parseAssignment("=3"), ConfigError);
}

}  // namespace
}  // namespace rtplan
