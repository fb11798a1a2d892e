// StaticWorld's box grid against the linear scan it replaces: the same answers, bit for bit,
// on random worlds (including grid-aligned boxes that tie, as merged map cells do).
#include <algorithm>
#include <limits>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {
namespace {

/// The oracle: StaticWorld's queries as they were before the index, scanning every box.
class LinearWorld {
 public:
  LinearWorld(Box bounds, std::vector<Box> boxes, std::vector<Circle> circles)
      : bounds_(std::move(bounds)), boxes_(std::move(boxes)), circles_(std::move(circles)) {}

  double clearance(const Vec2& p) const {
    double best = std::numeric_limits<double>::infinity();
    for (const Box& box : boxes_) best = std::min(best, distance(p, box));
    for (const Circle& c : circles_) {
      best = std::min(best, std::max(0.0, (p - c.center).norm() - c.radius));
    }
    return best;
  }
  std::optional<Vec2> closestObstaclePoint(const Vec2& p) const {
    std::optional<Vec2> best;
    double bestDistance = std::numeric_limits<double>::infinity();
    const auto consider = [&](const Vec2& q) {
      const double d = (q - p).norm();
      if (d < bestDistance) {
        bestDistance = d;
        best = q;
      }
    };
    for (const Box& box : boxes_) consider(p.cwiseMax(box.min).cwiseMin(box.max));
    for (const Circle& c : circles_) {
      const Vec2 offset = p - c.center;
      const double d = offset.norm();
      consider(d <= c.radius ? p : Vec2(c.center + offset * (c.radius / d)));
    }
    return best;
  }
  bool isDiscFree(const Vec2& p, double r) const {
    if (!bounds_.contains(p)) return false;
    for (const Box& box : boxes_) {
      if (distance(p, box) <= r) return false;
    }
    for (const Circle& c : circles_) {
      if ((p - c.center).norm() <= r + c.radius) return false;
    }
    return true;
  }
  bool isSegmentFree(const Vec2& a, const Vec2& b, double r) const {
    if (!bounds_.contains(a) || !bounds_.contains(b)) return false;
    for (const Box& box : boxes_) {
      if (distanceSegmentToBox(a, b, box) <= r) return false;
    }
    for (const Circle& c : circles_) {
      if (distanceToSegment(c.center, a, b) <= r + c.radius) return false;
    }
    return true;
  }
  bool isBoxFree(const Box& box) const {
    for (const Box& other : boxes_) {
      if (distance(box, other) <= 0.0) return false;
    }
    for (const Circle& c : circles_) {
      if (distance(c.center, box) <= c.radius) return false;
    }
    return true;
  }

 private:
  Box bounds_;
  std::vector<Box> boxes_;
  std::vector<Circle> circles_;
};

struct RandomWorld {
  std::vector<Box> boxes;
  std::vector<Circle> circles;
};

/// `count` boxes in [-50, 50]^2: free-form sizes, or unit-grid cells and runs of cells (the
/// shapes merged map cells have, whose shared edges make distance ties).
RandomWorld randomWorld(Rng& rng, int count, bool gridAligned) {
  RandomWorld w;
  for (int i = 0; i < count; ++i) {
    if (gridAligned) {
      const auto x = static_cast<double>(rng.uniformInt(-50, 49));
      const auto y = static_cast<double>(rng.uniformInt(-50, 49));
      const auto wide = static_cast<double>(rng.uniformInt(1, 6));
      const auto tall = static_cast<double>(rng.uniformInt(1, 3));
      w.boxes.push_back(Box{Vec2(x, y), Vec2(x + wide, y + tall)});
    } else {
      const Vec2 c(rng.uniform(-50, 50), rng.uniform(-50, 50));
      // Mostly small boxes and a few long walls, so that boxes span many cells.
      const double side = rng.uniform01() < 0.05 ? rng.uniform(10, 60) : rng.uniform(0.05, 3);
      w.boxes.push_back(Box::fromCenter(c, Vec2(side, rng.uniform(0.05, 3))));
    }
  }
  for (int i = 0; i < 3; ++i) {
    w.circles.push_back(
        Circle{Vec2(rng.uniform(-40, 40), rng.uniform(-40, 40)), rng.uniform(0.5, 2.0)});
  }
  return w;
}

void expectSameAnswers(const RandomWorld& w, Rng& rng, int queries, bool gridPoints) {
  const Box bounds{Vec2(-60, -60), Vec2(60, 60)};
  const StaticWorld indexed(bounds, w.boxes, w.circles);
  const LinearWorld linear(bounds, w.boxes, w.circles);
  const auto point = [&] {
    // Integer and half-integer points land on shared edges and corners of aligned boxes.
    if (gridPoints && rng.uniform01() < 0.5) {
      return Vec2(0.5 * static_cast<double>(rng.uniformInt(-140, 140)),
                  0.5 * static_cast<double>(rng.uniformInt(-140, 140)));
    }
    return Vec2(rng.uniform(-70, 70), rng.uniform(-70, 70));  // some outside the boxes' extent
  };
  for (int q = 0; q < queries; ++q) {
    const Vec2 p = point();
    const double r = rng.uniform01() < 0.5 ? rng.uniform(0.0, 1.0) : rng.uniform(0.0, 8.0);
    ASSERT_EQ(indexed.clearance(p), linear.clearance(p)) << p.transpose();
    const auto a = indexed.closestObstaclePoint(p);
    const auto b = linear.closestObstaclePoint(p);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      ASSERT_EQ(a->x(), b->x()) << p.transpose();
      ASSERT_EQ(a->y(), b->y()) << p.transpose();
    }
    ASSERT_EQ(indexed.isDiscFree(p, r), linear.isDiscFree(p, r)) << p.transpose() << " r " << r;
    const Vec2 e =
        rng.uniform01() < 0.7 ? Vec2(p + Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5))) : point();
    ASSERT_EQ(indexed.isSegmentFree(p, e, r), linear.isSegmentFree(p, e, r))
        << p.transpose() << " -> " << e.transpose() << " r " << r;
    const Box box = Box::fromCenter(p, Vec2(rng.uniform(0.01, 4), rng.uniform(0.01, 4)));
    ASSERT_EQ(indexed.isBoxFree(box), linear.isBoxFree(box)) << p.transpose();
  }
}

TEST(WorldIndex, RandomBoxesGiveTheLinearScansAnswers) {
  Rng rng(11);
  for (const int count : {40, 300, 2000}) {
    expectSameAnswers(randomWorld(rng, count, false), rng, 3000, false);
  }
}

TEST(WorldIndex, GridAlignedBoxesTieAsTheLinearScanBreaksTies) {
  Rng rng(12);
  for (const int count : {64, 800}) {
    expectSameAnswers(randomWorld(rng, count, true), rng, 3000, true);
  }
}

TEST(WorldIndex, DegenerateLayoutsStillAnswerExactly) {
  Rng rng(13);
  RandomWorld line;  // every box on one horizontal line: a one-row grid
  for (int i = 0; i < 100; ++i) {
    const double x = rng.uniform(-50, 50);
    line.boxes.push_back(Box{Vec2(x, 0.0), Vec2(x + 0.5, 1.0)});
  }
  expectSameAnswers(line, rng, 1000, false);
  RandomWorld stacked;  // one box repeated: every cell lists the same boxes
  for (int i = 0; i < 50; ++i) {
    stacked.boxes.push_back(Box{Vec2(-1, -1), Vec2(1, 1)});
  }
  expectSameAnswers(stacked, rng, 1000, false);
}

}  // namespace
}  // namespace rtplan
