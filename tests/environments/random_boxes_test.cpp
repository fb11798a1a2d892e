#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::environments {
namespace {

using ::testing::HasSubstr;

class RandomBoxes : public ::testing::Test {
 protected:
  RandomBoxes() { registerAll(registry_); }
  Scenario make(const ParamOverrides& overrides = {}) const {
    return resolveScenario(registry_, "random_boxes", overrides);
  }
  std::string errorOf(const ParamOverrides& overrides) const {
    try {
      make(overrides);
    } catch (const ConfigError& e) {
      return e.what();
    }
    ADD_FAILURE() << "random_boxes accepted bad parameters";
    return {};
  }

 private:
  EnvironmentRegistry registry_{"scenario"};
};

bool sameBoxes(const Scenario& a, const Scenario& b) {
  const auto& x = a.world->boxes();
  const auto& y = b.world->boxes();
  if (x.size() != y.size()) {
    return false;
  }
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].min != y[i].min || x[i].max != y[i].max) {
      return false;
    }
  }
  return true;
}

TEST_F(RandomBoxes, SameParametersGiveTheSameWorld) {
  const Scenario a = make({{"seed", "3"}, {"count", "30"}});
  const Scenario b = make({{"seed", "3"}, {"count", "30"}});
  EXPECT_EQ(a.world->boxes().size(), 30U);
  EXPECT_TRUE(sameBoxes(a, b));
  EXPECT_EQ(a.start, b.start);
  EXPECT_EQ(a.goal, b.goal);
  EXPECT_FALSE(sameBoxes(a, make({{"seed", "4"}, {"count", "30"}})));
}

TEST_F(RandomBoxes, HonoursTheParameters) {
  const Scenario s = make({{"count", "12"},
                           {"min_size", "1"},
                           {"max_size", "2"},
                           {"width", "40"},
                           {"height", "20"},
                           {"robot_radius", "0.75"},
                           {"speed", "3"}});
  EXPECT_EQ(s.world->bounds().size(), Vec2(40, 20));
  EXPECT_EQ(s.world->boxes().size(), 12U);
  for (const Box& box : s.world->boxes()) {
    EXPECT_GE(box.size().minCoeff(), 1.0 - 1e-12);
    EXPECT_LE(box.size().maxCoeff(), 2.0 + 1e-12);
    EXPECT_TRUE(s.world->bounds().contains(box.center()));
  }
  EXPECT_EQ(s.robot.radius, 0.75);
  EXPECT_EQ(s.robot.speed, 3.0);
  EXPECT_EQ(s.goalTolerance, 0.75);
  // Opposite corners.
  EXPECT_LT(s.start.x(), 0);
  EXPECT_LT(s.start.y(), 0);
  EXPECT_GT(s.goal.x(), 0);
  EXPECT_GT(s.goal.y(), 0);
}

TEST_F(RandomBoxes, StartAndGoalAreAlwaysFree) {
  for (int seed = 0; seed < 50; ++seed) {
    const Scenario s = make({{"seed", std::to_string(seed)}, {"count", "60"}});
    EXPECT_TRUE(s.world->isDiscFree(s.start, s.robot.radius)) << "seed " << seed;
    EXPECT_TRUE(s.world->isDiscFree(s.goal, s.robot.radius)) << "seed " << seed;
  }
}

TEST_F(RandomBoxes, ACrowdedRequestTerminates) {
  // Boxes this big rarely fit beside the start and the goal; the attempt budget ends it.
  const Scenario s = make(
      {{"count", "2000"}, {"min_size", "5"}, {"max_size", "5"}, {"width", "6"}, {"height", "6"}});
  EXPECT_LE(s.world->boxes().size(), 2000U);
  EXPECT_TRUE(s.world->isDiscFree(s.start, s.robot.radius));
  EXPECT_TRUE(s.world->isDiscFree(s.goal, s.robot.radius));
}

TEST_F(RandomBoxes, BadParametersAreConfigErrors) {
  EXPECT_THAT(errorOf({{"count", "-1"}}), HasSubstr("count"));
  EXPECT_THAT(errorOf({{"count", "many"}}), HasSubstr("count"));
  EXPECT_THAT(errorOf({{"colour", "red"}}), HasSubstr("colour"));
  EXPECT_THAT(errorOf({{"min_size", "3"}, {"max_size", "2"}}),
              HasSubstr("min_size (3) must not exceed max_size (2)"));
  EXPECT_THAT(errorOf({{"width", "1"}, {"robot_radius", "0.5"}}),
              HasSubstr("must exceed 4 * robot_radius"));
}

}  // namespace
}  // namespace rtplan::environments
