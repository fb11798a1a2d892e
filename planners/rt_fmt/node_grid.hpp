#pragma once

// A uniform grid over RT-FMT's nodes for the per-tick blocking query (all nodes closer than
// r_b to an obstacle's centre). At 45 000 samples a 2 m disc holds about 800 nodes; the
// shared index returns them sorted by id, which UpdateContext does not need (it only sorts
// the few newly obstructed ones). The distance test is the one nanoflann makes: squared
// distance, summed over x then y, strictly below r^2.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan::planners {

class NodeGrid {
 public:
  using Id = std::uint32_t;

  /// Points get the ids 0..n-1. The cell size is at least cellSize and large enough that the
  /// grid has no more than about 4 cells per point. Within a cell the ids are in the order
  /// of `fillOrder` (a permutation of 0..n-1), or ascending without it.
  void build(const std::vector<Vec2>& points, double cellSize,
             const std::vector<Id>* fillOrder = nullptr) {
    extra_.clear();
    if (points.empty()) {
      return;
    }
    Vec2 lo = points.front();
    Vec2 hi = points.front();
    for (const Vec2& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const double area = std::max((hi - lo).prod(), 1e-12);
    cell_ = std::max(cellSize, std::sqrt(area / (4.0 * static_cast<double>(points.size()))));
    origin_ = lo;
    nx_ = static_cast<std::int64_t>((hi.x() - lo.x()) / cell_) + 1;
    ny_ = static_cast<std::int64_t>((hi.y() - lo.y()) / cell_) + 1;
    // Counting sort of the ids by cell, ids ascending within a cell.
    start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
    std::vector<std::size_t> cellOf(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      cellOf[i] = cellIndex(cellX(points[i].x()), cellY(points[i].y()));
      ++start_[cellOf[i] + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) {
      start_[c] += start_[c - 1];
    }
    ids_.resize(points.size());
    positions_.resize(points.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t k = 0; k < points.size(); ++k) {
      const std::size_t i = fillOrder != nullptr ? (*fillOrder)[k] : k;
      const std::uint32_t slot = fill[cellOf[i]]++;
      ids_[slot] = static_cast<Id>(i);
      positions_[slot] = points[i];
    }
  }

  /// A point added after build (a new goal): kept aside and always tested.
  void add(Id id, const Vec2& point) { extra_.push_back({id, point}); }

  /// Appends the ids of every point p with |p - centre|^2 < r^2: row by row of cells, and
  /// the points added after build last. Branch-free: each scanned id is written and the count
  /// advances on a hit (a box of cells holds about twice the disc's points, a branch the predictor
  /// cannot learn).
  void appendWithin(const Vec2& centre, double r, std::vector<Id>& out) const {
    const double r2 = r * r;
    if (!start_.empty()) {
      const std::int64_t x0 = cellX(centre.x() - r);
      const std::int64_t x1 = cellX(centre.x() + r);
      const std::int64_t y0 = cellY(centre.y() - r);
      const std::int64_t y1 = cellY(centre.y() + r);
      for (std::int64_t y = y0; y <= y1; ++y) {
        const std::size_t rowBegin = start_[cellIndex(x0, y)];
        const std::size_t rowEnd = start_[cellIndex(x1, y) + 1];
        const std::size_t first = out.size();
        out.resize(first + (rowEnd - rowBegin));
        Id* const slot = out.data() + first;
        std::size_t hits = 0;
        for (std::size_t s = rowBegin; s < rowEnd; ++s) {
          slot[hits] = ids_[s];
          hits += within(centre, positions_[s], r2) ? 1U : 0U;
        }
        out.resize(first + hits);
      }
    }
    for (const Extra& e : extra_) {
      if (within(centre, e.point, r2)) {
        out.push_back(e.id);
      }
    }
  }

 private:
  struct Extra {
    Id id;
    Vec2 point;
  };
  static bool within(const Vec2& centre, const Vec2& p, double r2) {
    const double dx = centre.x() - p.x();
    const double dy = centre.y() - p.y();
    return dx * dx + dy * dy < r2;
  }
  std::int64_t cellX(double x) const { return clampTo(std::floor((x - origin_.x()) / cell_), nx_); }
  std::int64_t cellY(double y) const { return clampTo(std::floor((y - origin_.y()) / cell_), ny_); }
  static std::int64_t clampTo(double v, std::int64_t n) {
    return static_cast<std::int64_t>(std::clamp(v, 0.0, static_cast<double>(n - 1)));
  }
  std::size_t cellIndex(std::int64_t x, std::int64_t y) const {
    return static_cast<std::size_t>(y * nx_ + x);
  }

  Vec2 origin_{0.0, 0.0};
  double cell_ = 1.0;
  std::int64_t nx_ = 0;
  std::int64_t ny_ = 0;
  std::vector<std::uint32_t> start_;  ///< cell c holds slots start_[c] .. start_[c+1]-1
  std::vector<Id> ids_;
  std::vector<Vec2> positions_;
  std::vector<Extra> extra_;
};

}  // namespace rtplan::planners
