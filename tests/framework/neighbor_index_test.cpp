#include "rtplan/framework/neighbor_index.hpp"

#include <algorithm>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"

namespace rtplan {
namespace {

std::vector<double> distances(const std::vector<NeighborIndex::Neighbor>& neighbors) {
  std::vector<double> out;
  out.reserve(neighbors.size());
  for (const auto& n : neighbors) {
    out.push_back(n.distance);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<Vec2> randomPoints(Rng& rng, int n) {
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    points.emplace_back(rng.uniform(0, 10), rng.uniform(0, 10));
  }
  return points;
}

/// Compares every query of the kd-tree with the brute-force oracle: distances, not ids,
/// because ties make id comparisons flaky.
void expectSameAnswers(const NeighborIndex& kd, const NeighborIndex& oracle, Rng& rng) {
  std::vector<NeighborIndex::Neighbor> a;
  std::vector<NeighborIndex::Neighbor> b;
  for (int q = 0; q < 200; ++q) {
    const Vec2 query(rng.uniform(-1, 11), rng.uniform(-1, 11));
    const double radius = rng.uniform(0.0, 2.0);
    kd.withinRadius(query, radius, a);
    oracle.withinRadius(query, radius, b);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(distances(a), distances(b));
    EXPECT_TRUE(std::is_sorted(a.begin(), a.end(),
                               [](const auto& x, const auto& y) { return x.id < y.id; }));
    for (const auto& n : a) {
      EXPECT_DOUBLE_EQ((kd.point(n.id) - query).norm(), n.distance);
    }
    const auto k = static_cast<std::size_t>(rng.uniformInt(1, 12));
    kd.nearestK(query, k, a);
    oracle.nearestK(query, k, b);
    EXPECT_EQ(distances(a), distances(b));
    ASSERT_TRUE(kd.nearest(query).has_value());
    EXPECT_DOUBLE_EQ(kd.nearest(query)->distance, oracle.nearest(query)->distance);
  }
}

TEST(NeighborIndex, BatchBuiltKdTreeMatchesBruteForce) {
  Rng rng(3);
  const std::vector<Vec2> points = randomPoints(rng, 2000);
  auto kd = makeKdTreeIndex();
  auto oracle = makeBruteForceIndex();
  kd->build(points);
  oracle->build(points);
  EXPECT_EQ(kd->size(), 2000U);
  expectSameAnswers(*kd, *oracle, rng);
}

TEST(NeighborIndex, IncrementalKdTreeMatchesBruteForce) {
  Rng rng(4);
  auto kd = makeKdTreeIndex();
  auto oracle = makeBruteForceIndex();
  for (const Vec2& p : randomPoints(rng, 1500)) {
    EXPECT_EQ(kd->add(p), oracle->add(p));
  }
  expectSameAnswers(*kd, *oracle, rng);
}

TEST(NeighborIndex, BatchThenIncrementalKeepsDenseIds) {
  Rng rng(5);
  auto kd = makeKdTreeIndex();
  auto oracle = makeBruteForceIndex();
  const std::vector<Vec2> points = randomPoints(rng, 700);
  kd->build(points);
  oracle->build(points);
  for (const Vec2& p : randomPoints(rng, 300)) {
    const auto id = kd->add(p);
    EXPECT_EQ(id, oracle->add(p));
    EXPECT_EQ(kd->point(id), p);
  }
  EXPECT_EQ(kd->size(), 1000U);
  expectSameAnswers(*kd, *oracle, rng);
}

TEST(NeighborIndex, RadiusIsStrictAndEmptyIndexAnswersNothing) {
  auto kd = makeKdTreeIndex();
  std::vector<NeighborIndex::Neighbor> out;
  kd->withinRadius({0, 0}, 1.0, out);
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(kd->nearest({0, 0}).has_value());
  kd->build({{0, 0}, {1, 0}, {0.5, 0}});
  kd->withinRadius({0, 0}, 1.0, out);  // the point at exactly 1.0 is excluded
  EXPECT_THAT(distances(out), ::testing::ElementsAre(0.0, 0.5));
}

}  // namespace
}  // namespace rtplan
