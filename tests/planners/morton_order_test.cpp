// planner_kit::sortAlongMortonCurve: a permutation, stable on equal codes, and local (the
// points of one quadrant of the bounding box form one run of the order).
#include "rtplan/planner_kit/morton_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"

namespace rtplan {
namespace {

TEST(MortonOrder, IsAPermutationThatVisitsTheQuadrantsOneAfterTheOther) {
  Rng rng(7);
  std::vector<Vec2> points;
  points.reserve(1000);
  for (int i = 0; i < 1000; ++i) {
    const double x = rng.uniform(-15.0, 15.0);  // x first: argument order is unspecified
    points.emplace_back(x, rng.uniform(-15.0, 15.0));
  }
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0U);
  planner_kit::sortAlongMortonCurve(points, order);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < sorted.size(); ++i) {
    ASSERT_EQ(sorted[i], i);
  }
  // The Z curve runs through the quadrants of the points' bounding box (split where the top
  // bit of the 16-bit grid coordinate changes) in the order bottom left, bottom right, top
  // left, top right: the quadrant never decreases along the order.
  Vec2 lo = points[0];
  Vec2 hi = points[0];
  for (const Vec2& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const auto upperHalf = [](double v, double low, double high) {
    return static_cast<std::uint32_t>((v - low) / (high - low) * 65535.0) >= 32768U;
  };
  const auto quadrant = [&](std::uint32_t i) {
    return (upperHalf(points[i].x(), lo.x(), hi.x()) ? 1 : 0) +
           (upperHalf(points[i].y(), lo.y(), hi.y()) ? 2 : 0);
  };
  for (std::size_t k = 1; k < order.size(); ++k) {
    ASSERT_LE(quadrant(order[k - 1]), quadrant(order[k])) << "at " << k;
  }
  // Neighbours in the order are near in space: far nearer than two random points.
  double step = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    step += (points[order[k]] - points[order[k - 1]]).norm();
  }
  EXPECT_LT(step / static_cast<double>(order.size() - 1), 2.0);  // random pairs: about 15 m
}

TEST(MortonOrder, KeepsTheOrderOfEqualPoints) {
  const std::vector<Vec2> points{{1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}, {0.0, 0.0}, {1.0, 1.0}};
  std::vector<std::uint32_t> order{4, 3, 2, 1, 0};
  planner_kit::sortAlongMortonCurve(points, order);
  EXPECT_EQ(order, (std::vector<std::uint32_t>{3, 1, 4, 2, 0}));
}

}  // namespace
}  // namespace rtplan
