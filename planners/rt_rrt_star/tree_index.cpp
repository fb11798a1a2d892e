#include "rt_rrt_star/tree_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "rtplan/planner_kit/reserve.hpp"
#include "rtplan/planner_kit/small_sort.hpp"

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

GridTreeIndex::GridTreeIndex(const Box& bounds, double cellSize, std::int32_t subdivisions)
    : bounds_(bounds),
      cellSize_(cellSize),
      subdivisions_(std::max(1, subdivisions)),
      subSize_(cellSize / subdivisions_),
      inverseSubSize_(1.0 / subSize_) {
  columns_ = std::max(1, static_cast<std::int32_t>(std::ceil(bounds.size().x() / cellSize - 1e-9)));
  rows_ = std::max(1, static_cast<std::int32_t>(std::ceil(bounds.size().y() / cellSize - 1e-9)));
  const auto cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cellCount_.assign(cells, 0);
  cellOrigin_.resize(cells);
  for (std::size_t c = 0; c < cells; ++c) {
    const auto column = static_cast<std::int32_t>(c % static_cast<std::size_t>(columns_));
    const auto row = static_cast<std::int32_t>(c / static_cast<std::size_t>(columns_));
    cellOrigin_[c] = {bounds.min.x() + cellSize * column, bounds.min.y() + cellSize * row};
  }
  cellNodes_.resize(cells);
  const auto subs = cells * static_cast<std::size_t>(subdivisions_ * subdivisions_);
  subNodes_.resize(subs);
  const double inf = std::numeric_limits<double>::infinity();
  subBounds_.assign(subs, Bounds{inf, inf, -inf, -inf});
  cellBounds_.assign(cells, Bounds{inf, inf, -inf, -inf});
  std::array<std::int32_t, kDirections> none{};
  none.fill(kNone);
  links_.assign(cells, none);
  std::array<std::int64_t, kDirections> far{};
  far.fill(std::numeric_limits<std::int64_t>::max());
  linkDistance_.assign(cells, far);
}

std::int32_t GridTreeIndex::cellOf(const Vec2& p) const {
  const auto clampIndex = [](double v, std::int32_t n) {
    if (!(v >= 0.0)) {
      return 0;  // (truncation below equals floor for v >= 0; std::floor is a libm call)
    }
    return std::min(n - 1, static_cast<std::int32_t>(std::min(v, 1e9)));
  };
  const std::int32_t column = clampIndex((p.x() - bounds_.min.x()) / cellSize_, columns_);
  const std::int32_t row = clampIndex((p.y() - bounds_.min.y()) / cellSize_, rows_);
  return row * columns_ + column;
}

void GridTreeIndex::linkNewlyPopulated(std::int32_t cell) {
  // Every cell that sees `cell` in some direction takes it as that direction's link when it is
  // strictly nearer than the current link: the earlier-populated cell wins ties, as in [A].
  // Row by row, with each link's distance kept beside it: no division in the loop (it runs
  // over every cell, up to once per cell: 3479 cells in the mine).
  const std::int32_t row = cell / columns_;
  const std::int32_t column = cell % columns_;
  std::size_t j = 0;
  for (std::int32_t r = 0; r < rows_; ++r) {
    const std::int32_t dRow = row - r;
    for (std::int32_t c = 0; c < columns_; ++c, ++j) {
      const std::int32_t dColumn = column - c;
      if (dRow == 0 && dColumn == 0) {
        continue;
      }
      const auto direction = static_cast<std::size_t>(directionOf(dRow, dColumn));
      const std::int64_t distance = squaredIndexDistance(dRow, dColumn);
      if (distance < linkDistance_[j][direction]) {  // kNone links are infinitely far
        links_[j][direction] = cell;
        linkDistance_[j][direction] = distance;
      }
    }
  }
}

std::int32_t GridTreeIndex::subIndex(double offset) const {
  // floor(offset / sub-cell size), clamped into the cell: monotone in the offset, so the
  // sub-cell of a node and the sub-cell range of an interval around a query agree. (For the
  // values >= 0 that reach the cast, truncation is floor; std::floor is a libm call on
  // baseline x86-64, without SSE4.1.)
  const double f = offset * inverseSubSize_;  // the same product for nodes and queries
  if (!(f >= 0.0)) {
    return 0;
  }
  return f >= static_cast<double>(subdivisions_ - 1) ? subdivisions_ - 1
                                                     : static_cast<std::int32_t>(f);
}

GridTreeIndex::SubRange GridTreeIndex::subRange(std::int32_t cell, double qx, double qy,
                                                double radius) const {
  const Origin& o = cellOrigin_[static_cast<std::size_t>(cell)];
  return {subIndex(qx - radius - o.x), subIndex(qx + radius - o.x), subIndex(qy - radius - o.y),
          subIndex(qy + radius - o.y)};
}

void GridTreeIndex::reserve(std::size_t n) {
  planner_kit::reserveTouched(points_, n);
  planner_kit::reserveTouched(nodeCell_, n);
}

void GridTreeIndex::add(Id id, const Vec2& p) {
  (void)id;
  const std::int32_t cell = cellOf(p);
  points_.push_back({p.x(), p.y()});
  nodeCell_.push_back(cell);
  const double originX = cellOrigin_[static_cast<std::size_t>(cell)].x;
  const double originY = cellOrigin_[static_cast<std::size_t>(cell)].y;
  const auto sub =
      static_cast<std::size_t>(cell) * static_cast<std::size_t>(subdivisions_ * subdivisions_) +
      static_cast<std::size_t>(subIndex(p.y() - originY) * subdivisions_ +
                               subIndex(p.x() - originX));
  subNodes_[sub].push_back(static_cast<Id>(points_.size() - 1));
  for (Bounds* b : {&subBounds_[sub], &cellBounds_[static_cast<std::size_t>(cell)]}) {
    *b = {std::min(b->x0, p.x()), std::min(b->y0, p.y()), std::max(b->x1, p.x()),
          std::max(b->y1, p.y())};
  }
  cellNodes_[static_cast<std::size_t>(cell)].push_back(static_cast<Id>(points_.size() - 1));
  if (++cellCount_[static_cast<std::size_t>(cell)] == 1) {
    linkNewlyPopulated(cell);
  }
}

void GridTreeIndex::appendHits(const std::vector<Id>& nodes, const Point& query, double r2,
                               IdList& out) const {
  // Branch-free compaction: every id is written, the count advances on a hit. About a third of
  // a window's nodes are hits, a branch the predictor cannot learn. Same ids, same order.
  const std::size_t first = out.size();
  out.resize(first + nodes.size());
  Id* const slot = out.data() + first;
  std::size_t hits = 0;
  for (const Id id : nodes) {
    slot[hits] = id;
    hits += squaredDistance(points_[id], query) < r2 ? 1U : 0U;
  }
  out.resize(first + hits);
}

void GridTreeIndex::appendInBall(std::int32_t cell, double qx, double qy, double radius,
                                 IdList& out, bool idOrder) const {
  // A node in the ball has |x - qx| < radius and |y - qy| < radius, also in floating point
  // (squaring and adding are monotone), and a box of nodes lies no nearer than its sides: so
  // a box wholly at >= radius on one axis holds no hit (empty boxes are infinite: skipped).
  const auto outside = [&](const Bounds& b) {
    return b.x0 - qx >= radius || qx - b.x1 >= radius || b.y0 - qy >= radius || qy - b.y1 >= radius;
  };
  const Bounds& box = cellBounds_[static_cast<std::size_t>(cell)];
  if (outside(box)) {
    return;
  }
  const Point query{qx, qy};
  const double r2 = radius * radius;
  const bool wholeCell = cellCount_[static_cast<std::size_t>(cell)] <= kFewNodes ||
                         (qx - radius <= box.x0 && box.x1 <= qx + radius && qy - radius <= box.y0 &&
                          box.y1 <= qy + radius);
  if (wholeCell) {
    // Few nodes, or a ball over the whole cell (e.g. an obstacle's r_b): the cell in id
    // order, as without sub-cells, rather than paying for sub-cells or sorting many hits.
    const auto& nodes = cellNodes_[static_cast<std::size_t>(cell)];
    pointsScanned_ += nodes.size();
    appendHits(nodes, query, r2, out);
    return;
  }
  const SubRange range = subRange(cell, qx, qy, radius);
  const std::size_t first = out.size();
  const auto base =
      static_cast<std::size_t>(cell) * static_cast<std::size_t>(subdivisions_ * subdivisions_);
  std::int32_t runs = 0;
  for (std::int32_t sy = range.y0; sy <= range.y1; ++sy) {
    for (std::int32_t sx = range.x0; sx <= range.x1; ++sx) {
      const std::size_t sub = base + static_cast<std::size_t>(sy * subdivisions_ + sx);
      if (outside(subBounds_[sub])) {
        continue;
      }
      const auto& nodes = subNodes_[sub];
      pointsScanned_ += nodes.size();
      const std::size_t before = out.size();
      appendHits(nodes, query, r2, out);
      runs += out.size() > before ? 1 : 0;
    }
  }
  if (idOrder && runs > 1) {  // the whole cell scanned in id order would give the hits so
    planner_kit::sortIds(out.begin() + static_cast<std::ptrdiff_t>(first), out.end());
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
  // The winner of a scan of the window's cells in order, each in id order, keeping the first
  // strict minimum: the least (distance, window position, id). Sub-cells may then be visited
  // in any order, and skipped when even their bounding box is farther than the best so far.
  std::optional<Id> best;
  std::size_t bestPosition = 0;
  double bestDistance = std::numeric_limits<double>::infinity();
  const auto lowerBound = [&](const Bounds& b) {  // infinite for an empty box
    const double dx = std::max({0.0, b.x0 - query.x, query.x - b.x1});
    const double dy = std::max({0.0, b.y0 - query.y, query.y - b.y1});
    return dx * dx + dy * dy;
  };
  const auto consider = [&](std::size_t position, const std::vector<Id>& nodes) {
    pointsScanned_ += nodes.size();
    for (Id id : nodes) {
      const double d = squaredDistance(points_[id], query);
      if (d < bestDistance || (d == bestDistance && (position < bestPosition ||
                                                     (position == bestPosition && id < *best)))) {
        bestDistance = d;
        bestPosition = position;
        best = id;
      }
    }
  };
  const auto perCell =
      static_cast<std::size_t>(subdivisions_) * static_cast<std::size_t>(subdivisions_);
  // The query's own sub-cell first (q's cell is the window's first), for a tight bound.
  const std::int32_t own = scratchCells_.front();
  const SubRange home = subRange(own, q.x(), q.y(), 0.0);
  const std::size_t homeSub = static_cast<std::size_t>(own) * perCell +
                              static_cast<std::size_t>(home.y0 * subdivisions_ + home.x0);
  if (cellCount_[static_cast<std::size_t>(own)] > kFewNodes) {
    consider(0, subNodes_[homeSub]);
  }
  for (std::size_t position = 0; position < scratchCells_.size(); ++position) {
    const auto cell = static_cast<std::size_t>(scratchCells_[position]);
    if (lowerBound(cellBounds_[cell]) > bestDistance) {
      continue;  // the whole cell is farther than the best so far (or empty)
    }
    if (cellCount_[cell] <= kFewNodes) {
      consider(position, cellNodes_[cell]);  // few nodes: sub-cells would not pay
      continue;
    }
    for (std::size_t sub = cell * perCell; sub < (cell + 1) * perCell; ++sub) {
      if (sub != homeSub && lowerBound(subBounds_[sub]) <= bestDistance) {
        consider(position, subNodes_[sub]);
      }
    }
  }
  return best;
}

void GridTreeIndex::near(const Vec2& q, double radius, IdList& out) const {
  ++queries_;
  out.clear();
  window(cellOf(q), scratchCells_);
  for (std::int32_t cell : scratchCells_) {
    appendInBall(cell, q.x(), q.y(), radius, out);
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
                                  IdList& out) const {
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
    appendInBall(cell, c.x, c.y, radius, out, /*idOrder=*/false);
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

void KdTreeTreeIndex::near(const Vec2& q, double radius, IdList& out) const {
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
                                    double radius, IdList& out) const {
  near(center, radius, out);
}

}  // namespace rtplan::planners
