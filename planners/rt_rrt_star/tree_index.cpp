#include "rt_rrt_star/tree_index.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rtplan::planners {
namespace {
constexpr std::int32_t kNone = -1;

/// The direction (0..7: W, NW, N, NE, E, SE, S, SW) in which a cell at offset (dRow, dColumn)
/// lies; rows grow with y ("up").
int directionOf(std::int32_t dRow, std::int32_t dColumn) {
  if (dRow == 0) {
    return dColumn < 0 ? 0 : 4;
  }
  if (dRow > 0) {
    return dColumn < 0 ? 1 : (dColumn == 0 ? 2 : 3);
  }
  return dColumn > 0 ? 5 : (dColumn == 0 ? 6 : 7);
}

std::int64_t squaredIndexDistance(std::int32_t dRow, std::int32_t dColumn) {
  return static_cast<std::int64_t>(dRow) * dRow + static_cast<std::int64_t>(dColumn) * dColumn;
}
}  // namespace

GridTreeIndex::GridTreeIndex(const Box& bounds, double cellSize)
    : bounds_(bounds), cellSize_(cellSize) {
  columns_ = std::max(1, static_cast<std::int32_t>(std::ceil(bounds.size().x() / cellSize - 1e-9)));
  rows_ = std::max(1, static_cast<std::int32_t>(std::ceil(bounds.size().y() / cellSize - 1e-9)));
  const auto cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cellNodes_.resize(cells);
  std::array<std::int32_t, kDirections> none{};
  none.fill(kNone);
  links_.assign(cells, none);
}

std::int32_t GridTreeIndex::cellOf(const Vec2& p) const {
  const auto clampIndex = [](double v, std::int32_t n) {
    const double f = std::floor(v);
    if (!(f >= 0.0)) {
      return 0;
    }
    return std::min(n - 1, static_cast<std::int32_t>(std::min(f, 1e9)));
  };
  const std::int32_t column = clampIndex((p.x() - bounds_.min.x()) / cellSize_, columns_);
  const std::int32_t row = clampIndex((p.y() - bounds_.min.y()) / cellSize_, rows_);
  return row * columns_ + column;
}

void GridTreeIndex::linkNewlyPopulated(std::int32_t cell) {
  // Every cell that sees `cell` in some direction takes it as that direction's link when it is
  // strictly nearer than the current link: the earlier-populated cell wins ties, as in [A].
  const std::int32_t row = cell / columns_;
  const std::int32_t column = cell % columns_;
  for (std::int32_t j = 0; j < rows_ * columns_; ++j) {
    if (j == cell) {
      continue;
    }
    const std::int32_t dRow = row - j / columns_;
    const std::int32_t dColumn = column - j % columns_;
    std::int32_t& link =
        links_[static_cast<std::size_t>(j)][static_cast<std::size_t>(directionOf(dRow, dColumn))];
    if (link == kNone ||
        squaredIndexDistance(dRow, dColumn) <
            squaredIndexDistance(link / columns_ - j / columns_, link % columns_ - j % columns_)) {
      link = cell;
    }
  }
}

void GridTreeIndex::add(Id id, const Vec2& p) {
  (void)id;
  const std::int32_t cell = cellOf(p);
  points_.push_back({p.x(), p.y()});
  nodeCell_.push_back(cell);
  auto& nodes = cellNodes_[static_cast<std::size_t>(cell)];
  nodes.push_back(static_cast<Id>(points_.size() - 1));
  if (nodes.size() == 1) {
    linkNewlyPopulated(cell);
  }
}

void GridTreeIndex::window(std::int32_t cell, std::vector<std::int32_t>& out) const {
  out.clear();
  out.push_back(cell);
  for (std::int32_t link : links_[static_cast<std::size_t>(cell)]) {
    if (link != kNone) {
      out.push_back(link);  // the 8 directions partition the other cells: no duplicates
    }
  }
}

std::optional<TreeIndex::Id> GridTreeIndex::closest(const Vec2& q) const {
  ++queries_;
  window(cellOf(q), scratchCells_);
  const Point query{q.x(), q.y()};
  std::optional<Id> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (std::int32_t cell : scratchCells_) {
    for (Id id : cellNodes_[static_cast<std::size_t>(cell)]) {
      const double d = squaredDistance(points_[id], query);
      if (d < bestDistance) {
        bestDistance = d;
        best = id;
      }
    }
  }
  return best;
}

void GridTreeIndex::near(const Vec2& q, double radius, std::vector<Id>& out) const {
  ++queries_;
  out.clear();
  window(cellOf(q), scratchCells_);
  const Point query{q.x(), q.y()};
  const double r2 = radius * radius;
  for (std::int32_t cell : scratchCells_) {
    for (Id id : cellNodes_[static_cast<std::size_t>(cell)]) {
      if (squaredDistance(points_[id], query) < r2) {
        out.push_back(id);
      }
    }
  }
}

BlockRegion GridTreeIndex::blockRegion(const Vec2& center) const {
  BlockRegion region;
  region.everywhere = false;
  window(cellOf(center), region.cells);
  std::sort(region.cells.begin(), region.cells.end());
  return region;
}

bool GridTreeIndex::inRegion(const BlockRegion& region, Id id) const {
  return region.everywhere ||
         std::binary_search(region.cells.begin(), region.cells.end(), nodeCell_[id]);
}

void GridTreeIndex::nodesInRegion(const BlockRegion& region, const Vec2& center, double radius,
                                  std::vector<Id>& out) const {
  ++queries_;
  out.clear();
  const Point c{center.x(), center.y()};
  const double r2 = radius * radius;
  if (region.everywhere) {
    for (Id id = 0; id < points_.size(); ++id) {
      if (squaredDistance(points_[id], c) < r2) {
        out.push_back(id);
      }
    }
    return;
  }
  for (std::int32_t cell : region.cells) {
    for (Id id : cellNodes_[static_cast<std::size_t>(cell)]) {
      if (squaredDistance(points_[id], c) < r2) {
        out.push_back(id);
      }
    }
  }
}

KdTreeTreeIndex::KdTreeTreeIndex() : index_(makeKdTreeIndex()) {}

void KdTreeTreeIndex::add(Id id, const Vec2& p) {
  const Id added = index_->add(p);
  (void)added;
  (void)id;
}

std::optional<TreeIndex::Id> KdTreeTreeIndex::closest(const Vec2& q) const {
  ++queries_;
  const auto nearest = index_->nearest(q);
  if (!nearest) {
    return std::nullopt;
  }
  return nearest->id;
}

void KdTreeTreeIndex::near(const Vec2& q, double radius, std::vector<Id>& out) const {
  ++queries_;
  index_->withinRadius(q, radius, scratch_);
  out.clear();
  for (const auto& n : scratch_) {
    out.push_back(n.id);
  }
}

BlockRegion KdTreeTreeIndex::blockRegion(const Vec2& /*center*/) const { return BlockRegion{}; }

bool KdTreeTreeIndex::inRegion(const BlockRegion& /*region*/, Id /*id*/) const { return true; }

void KdTreeTreeIndex::nodesInRegion(const BlockRegion& /*region*/, const Vec2& center,
                                    double radius, std::vector<Id>& out) const {
  near(center, radius, out);
}

}  // namespace rtplan::planners
