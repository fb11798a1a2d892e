// The same seed gives the same trial with every compiler. A call's arguments are evaluated in
// an unspecified order (GCC draws the second first, clang the first), so two random draws in
// one argument list (Vec2(rng.uniform(...), rng.uniform(...))) made RRT*'s samples and the
// random_boxes scene depend on the compiler. These values come from the GCC build; the clang
// sanitizer preset runs the same test.
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/trial.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

std::string text(const Vec2& p) { return fmt::format("({:.17g}, {:.17g})", p.x(), p.y()); }

TEST(DrawOrder, RrtStarSamplesTheSamePointsWithEveryCompiler) {
  const Scenario maze = testing::scenario("maze");
  auto planner = makePlanner(testing::builtins().planners.get("rrt_star"), maze, 1500, 1);
  for (int i = 0; i < 40; ++i) {
    planner->iterate();
  }
  const TreeSnapshot tree = planner->tree();
  ASSERT_GE(tree.positions.size(), 4U);
  std::vector<std::string> got;
  for (std::size_t i = 1; i < 4; ++i) {
    got.push_back(text(tree.positions[i]));
  }
  const std::vector<std::string> want{"(9.0878557147358201, -4.0300931208825785)",
                                      "(12.183552975224934, -3.5909829674638196)",
                                      "(11.858995485430924, -4.8037817881541542)"};
  EXPECT_EQ(got, want);
}

TEST(DrawOrder, RandomBoxesBuildsTheSameSceneWithEveryCompiler) {
  const Scenario scene = testing::scenario("random_boxes");
  ASSERT_GE(scene.world->boxes().size(), 2U);
  std::vector<std::string> got;
  for (std::size_t i = 0; i < 2; ++i) {
    got.push_back(text(scene.world->boxes()[i].min) + " " + text(scene.world->boxes()[i].max));
  }
  const std::vector<std::string> want{
      "(7.4861909060104681, 5.3653062786328043) (8.4781459106311861, 5.9242935709003994)",
      "(-13.773230514163672, 13.025158319538299) (-12.083536530796891, 14.209519753822498)"};
  EXPECT_EQ(got, want);
}

}  // namespace
}  // namespace rtplan
