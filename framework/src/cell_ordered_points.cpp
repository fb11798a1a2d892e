#include "rtplan/framework/cell_ordered_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace rtplan {
namespace {
/// floor(v) as a cell index clamped to [0, n - 1]; monotone in v, so a point's own cell and
/// the cell range of any interval containing it agree.
std::int32_t clampedCell(double v, std::int32_t n) {
  // Truncation equals floor for v >= 0 (std::floor is a libm call on baseline x86-64).
  if (!(v >= 0.0)) {
    return 0;
  }
  return v >= static_cast<double>(n - 1) ? n - 1 : static_cast<std::int32_t>(v);
}
}  // namespace

CellOrderedPoints::CellOrderedPoints(const std::vector<Vec2>& points, double cellSize)
    : cellSize_(cellSize) {
  if (!(cellSize > 0.0) || !std::isfinite(cellSize)) {
    throw std::invalid_argument("CellOrderedPoints: the cell size must be positive and finite");
  }
  if (points.size() >= std::numeric_limits<Id>::max()) {
    throw std::invalid_argument("CellOrderedPoints: too many points for 32-bit ids");
  }
  double maxX = 0.0;
  double maxY = 0.0;
  if (!points.empty()) {
    minX_ = maxX = points.front().x();
    minY_ = maxY = points.front().y();
  }
  for (const Vec2& p : points) {
    minX_ = std::min(minX_, p.x());
    minY_ = std::min(minY_, p.y());
    maxX = std::max(maxX, p.x());
    maxY = std::max(maxY, p.y());
  }
  // Enough cells to cover the box; capped so that a tiny cell size cannot exhaust memory
  // (a coarser grid gives the same results, only slower).
  const auto count = [&](double extent) {
    return static_cast<std::int32_t>(std::clamp(std::floor(extent / cellSize_) + 1.0, 1.0, 4096.0));
  };
  columns_ = count(maxX - minX_);
  rows_ = count(maxY - minY_);
  const double needed = std::max((maxX - minX_) / columns_, (maxY - minY_) / rows_);
  cellSize_ = std::max(cellSize_, needed * (1.0 + 1e-12));

  // Counting sort by cell: stable, so a cell's points keep their original order.
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  std::vector<Id> cellOf(points.size());
  cellStart_.assign(cells + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto cell =
        static_cast<std::size_t>(rowOf(points[i].y())) * static_cast<std::size_t>(columns_) +
        static_cast<std::size_t>(columnOf(points[i].x()));
    cellOf[i] = static_cast<Id>(cell);
    ++cellStart_[cell + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) {
    cellStart_[c + 1] += cellStart_[c];
  }
  std::vector<Id> next(cellStart_.begin(), cellStart_.end() - 1);
  xs_.resize(points.size());
  ys_.resize(points.size());
  original_.resize(points.size());
  cellOrder_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Id id = next[cellOf[i]]++;
    xs_[id] = points[i].x();
    ys_[id] = points[i].y();
    original_[id] = static_cast<Id>(i);
    cellOrder_[i] = id;
  }
}

std::int32_t CellOrderedPoints::columnOf(double x) const {
  return clampedCell((x - minX_) / cellSize_, columns_);
}

std::int32_t CellOrderedPoints::rowOf(double y) const {
  return clampedCell((y - minY_) / cellSize_, rows_);
}

void CellOrderedPoints::appendWithinRadius(const Vec2& query, double radius, std::vector<Id>& out,
                                           Id exclude) const {
  append(query, radius, out, exclude);
}

void CellOrderedPoints::appendWithinRadius(const Vec2& query, double radius, ScratchVector<Id>& out,
                                           Id exclude) const {
  append(query, radius, out, exclude);
}

template <class Vector>
void CellOrderedPoints::append(const Vec2& query, double radius, Vector& out, Id exclude) const {
  if (xs_.empty() || !(radius > 0.0)) {
    return;
  }
  const double qx = query.x();
  const double qy = query.y();
  const double r2 = radius * radius;
  const std::int32_t rowLo = rowOf(qy - radius);
  const std::int32_t rowHi = rowOf(qy + radius);
  // A little slack on the geometric narrowing below: the exact test is the distance check.
  const double slack = 1e-9 * (cellSize_ + radius);
  for (std::int32_t row = rowLo; row <= rowHi; ++row) {
    // The row's vertical gap to the query narrows the columns that can hold a hit.
    const double rowMin = minY_ + cellSize_ * row;
    const double gap = std::max({0.0, rowMin - qy, qy - (rowMin + cellSize_)}) - slack;
    const double halfWidth = gap > 0.0 ? std::sqrt(std::max(0.0, r2 - gap * gap)) : radius;
    const std::int32_t colLo = columnOf(qx - halfWidth - slack);
    const std::int32_t colHi = columnOf(qx + halfWidth + slack);
    const auto rowBase = static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_);
    const Id begin = cellStart_[rowBase + static_cast<std::size_t>(colLo)];
    const Id end = cellStart_[rowBase + static_cast<std::size_t>(colHi) + 1];
    pointsScanned_ += end - begin;
    // Branch-free: write every candidate, advance only past hits (about half of them hit, so
    // a branch would mispredict often).
    const std::size_t first = out.size();
    out.resize(first + (end - begin));
    Id* write = out.data() + first;
    std::size_t hits = 0;
    for (Id id = begin; id < end; ++id) {
      const double dx = xs_[id] - qx;
      const double dy = ys_[id] - qy;
      write[hits] = id;
      hits += static_cast<std::size_t>((dx * dx + dy * dy < r2) & (id != exclude));
    }
    out.resize(first + hits);
  }
}

}  // namespace rtplan
