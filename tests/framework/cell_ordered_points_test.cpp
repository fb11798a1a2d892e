#include "rtplan/framework/cell_ordered_points.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scratch_vector.hpp"

namespace rtplan {
namespace {

/// Random points, some on a lattice (exactly on cell boundaries and duplicated), some outside
/// the unit square's integer grid.
std::vector<Vec2> mixedPoints(Rng& rng, int n) {
  std::vector<Vec2> points;
  for (int i = 0; i < n; ++i) {
    if (i % 5 == 0) {
      points.emplace_back(0.25 * static_cast<double>(rng.uniformInt(0, 40)),
                          0.25 * static_cast<double>(rng.uniformInt(0, 40)));
    } else {
      points.emplace_back(rng.uniform(0, 10), rng.uniform(0, 10));
    }
  }
  return points;
}

TEST(CellOrderedPoints, RadiusQueriesMatchBruteForceInAscendingCellOrder) {
  Rng rng(7);
  const std::vector<Vec2> points = mixedPoints(rng, 3000);
  std::unique_ptr<NeighborIndex> oracle = makeBruteForceIndex();
  oracle->build(points);
  for (const double cellSize : {0.1, 0.25, 0.5, 3.0, 50.0}) {
    const CellOrderedPoints grid(points, cellSize);
    ASSERT_EQ(grid.size(), points.size());
    std::vector<CellOrderedPoints::Id> got;
    std::vector<NeighborIndex::Neighbor> expected;
    for (int q = 0; q < 300; ++q) {
      // Queries at points (as FMT* asks), on the lattice, and anywhere, outside too.
      const Vec2 query = q % 3 == 0   ? points[static_cast<std::size_t>(rng.uniformInt(0, 2999))]
                         : q % 3 == 1 ? Vec2(0.25 * static_cast<double>(rng.uniformInt(-4, 44)),
                                             0.25 * static_cast<double>(rng.uniformInt(-4, 44)))
                                      : Vec2(rng.uniform(-2, 12), rng.uniform(-2, 12));
      const double radius =
          q % 4 == 0 ? 0.25 * static_cast<double>(rng.uniformInt(1, 8)) : rng.uniform(0.0, 1.5);
      got.assign(1, 12345);  // appends: what was there stays
      grid.appendWithinRadius(query, radius, got);
      ASSERT_EQ(got.front(), 12345U);
      got.erase(got.begin());
      EXPECT_TRUE(std::is_sorted(got.begin(), got.end()));
      oracle->withinRadius(query, radius, expected);
      std::vector<CellOrderedPoints::Id> originals;
      for (CellOrderedPoints::Id id : got) {
        originals.push_back(grid.originalId(id));
        EXPECT_EQ(grid.cellOrderId(grid.originalId(id)), id);
        EXPECT_EQ(grid.point(id), points[grid.originalId(id)]);
      }
      std::sort(originals.begin(), originals.end());
      std::vector<CellOrderedPoints::Id> expectedIds;
      expectedIds.reserve(expected.size());
      for (const auto& n : expected) {
        expectedIds.push_back(n.id);
      }
      ASSERT_EQ(originals, expectedIds) << "cell " << cellSize << " query " << q;
    }
  }
}

TEST(CellOrderedPoints, HalfRadiusCellsScanAboutTwiceTheBallsPoints) {
  // Uniform points, cells of r/2: the rows of cells a query visits cover about 2 x the disc
  // (the work bound the FMT* neighbour store relies on), far below a whole-set scan.
  Rng rng(3);
  constexpr int kPoints = 20000;
  std::vector<Vec2> points;
  points.reserve(kPoints);
  for (int i = 0; i < kPoints; ++i) {
    points.emplace_back(rng.uniform(0, 100), rng.uniform(0, 100));
  }
  const double radius = 2.0;
  const CellOrderedPoints grid(points, 0.5 * radius);
  std::vector<CellOrderedPoints::Id> out;
  std::size_t found = 0;
  for (int q = 0; q < 500; ++q) {
    out.clear();
    grid.appendWithinRadius(points[static_cast<std::size_t>(q) * 37], radius, out);
    found += out.size();
  }
  ASSERT_GT(found, 0U);
  const double ratio = static_cast<double>(grid.pointsScanned()) / static_cast<double>(found);
  EXPECT_GT(ratio, 1.0);
  EXPECT_LT(ratio, 2.6);
}

TEST(CellOrderedPoints, AScratchVectorGetsTheSameHitsAsAStdVector) {
  // FMT*'s arena: one ScratchVector that every query appends to; a std::vector as the oracle.
  Rng rng(11);
  const std::vector<Vec2> points = mixedPoints(rng, 3000);
  const CellOrderedPoints grid(points, 0.25);
  ScratchVector<CellOrderedPoints::Id> arena;
  std::vector<CellOrderedPoints::Id> oracle;
  for (int q = 0; q < 2000; ++q) {
    const auto at = static_cast<CellOrderedPoints::Id>(rng.uniformInt(0, 2999));
    const double radius = rng.uniform(0.0, 1.5);
    grid.appendWithinRadius(grid.point(at), radius, arena, at);
    grid.appendWithinRadius(grid.point(at), radius, oracle, at);
  }
  ASSERT_GT(oracle.size(), 100000U);  // past the large-block size: huge-page blocks too
  ASSERT_TRUE(std::equal(arena.begin(), arena.end(), oracle.begin(), oracle.end()));
}

TEST(ScratchVector, KeepsItsContentsAcrossSmallAndLargeBlocks) {
  // Grown from operator new's blocks into huge-page blocks and shrunk back: every element
  // written stays, as in a std::vector. A large block starts on a huge-page boundary.
  ScratchVector<std::uint32_t> v;
  std::vector<std::uint32_t> oracle;
  for (std::uint32_t i = 0; i < 400000; ++i) {  // 1.6 MB: several reallocations
    v.push_back(i * 2654435761U);
    oracle.push_back(i * 2654435761U);
  }
  ASSERT_GE(v.capacity() * sizeof(std::uint32_t), detail::kLargeBlock);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % detail::kHugePage, 0U);
  EXPECT_EQ(v.size(), oracle.size());
  EXPECT_TRUE(std::equal(v.begin(), v.end(), oracle.begin()));
  v.resize(1000);
  v.shrink_to_fit();
  EXPECT_LT(v.capacity() * sizeof(std::uint32_t), detail::kLargeBlock);
  EXPECT_TRUE(std::equal(v.begin(), v.end(), oracle.begin()));
  ScratchVector<std::uint32_t> copy = v;
  EXPECT_EQ(copy, v);
}

TEST(CellOrderedPoints, RejectsABadCellSizeAndHandlesNoPoints) {
  EXPECT_THROW(CellOrderedPoints({Vec2(0, 0)}, 0.0), std::invalid_argument);
  EXPECT_THROW(CellOrderedPoints({Vec2(0, 0)}, std::nan("")), std::invalid_argument);
  const CellOrderedPoints empty({}, 1.0);
  std::vector<CellOrderedPoints::Id> out;
  empty.appendWithinRadius(Vec2(0, 0), 5.0, out);
  EXPECT_TRUE(out.empty());
}

TEST(NeighborIndex, KNearestBreaksTiesAtTheKthPlaceByIdAsTheOracle) {
  // Many exact ties: points on a coarse lattice, several copies of each, queried at lattice
  // points. The k nearest must be the oracle's (distance, then id) prefix, id for id.
  std::vector<Vec2> points;
  for (int copy = 0; copy < 3; ++copy) {
    for (int x = 0; x < 12; ++x) {
      for (int y = 0; y < 12; ++y) {
        points.emplace_back(x, y);
      }
    }
  }
  std::unique_ptr<NeighborIndex> batch = makeKdTreeIndex();
  std::unique_ptr<NeighborIndex> incremental = makeKdTreeIndex();
  std::unique_ptr<NeighborIndex> oracle = makeBruteForceIndex();
  batch->build(std::vector<Vec2>(points.begin(), points.begin() + 200));
  for (std::size_t i = 200; i < points.size(); ++i) {
    batch->add(points[i]);
  }
  for (const Vec2& p : points) {
    incremental->add(p);
  }
  oracle->build(points);
  std::vector<NeighborIndex::Neighbor> a;
  std::vector<NeighborIndex::Neighbor> b;
  for (int qx = 0; qx < 12; qx += 3) {
    for (int qy = 0; qy < 12; qy += 2) {
      for (const std::size_t k : {1U, 2U, 5U, 7U, 30U, 100U}) {
        oracle->nearestK(Vec2(qx, qy), k, b);
        for (const NeighborIndex* kd : {batch.get(), incremental.get()}) {
          kd->nearestK(Vec2(qx, qy), k, a);
          ASSERT_EQ(a.size(), b.size());
          for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].id, b[i].id) << "k " << k << " place " << i;
            EXPECT_EQ(a[i].distance, b[i].distance);
          }
          EXPECT_EQ(kd->nearest(Vec2(qx, qy))->id, b.front().id);
        }
      }
    }
  }
}

}  // namespace
}  // namespace rtplan
