#include "box_grid_index.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rtplan::detail {
namespace {

/// Registrations (box-in-cell entries) allowed per box before the cells are made coarser:
/// a world of large overlapping boxes would otherwise list every box in most cells.
constexpr std::size_t kMaxEntriesPerBox = 16;
/// At most this many cells per box (and per axis), so the grid stays about as big as the
/// list of boxes whatever their layout.
constexpr double kCellsPerBox = 1.0;
constexpr int kMaxCellsPerAxis = 1 << 14;

}  // namespace

BoxGridIndex::BoxGridIndex(const std::vector<Box>& boxes) : boxCount_(boxes.size()) {
  if (boxes.empty()) {
    return;
  }
  if (boxes.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw std::length_error("BoxGridIndex: too many boxes");
  }
  min_ = boxes.front().min;
  max_ = boxes.front().max;
  for (const Box& box : boxes) {
    min_ = min_.cwiseMin(box.min);
    max_ = max_.cwiseMax(box.max);
  }
  const Vec2 extent = max_ - min_;
  const double longest = std::max(extent.x(), extent.y());
  const auto n = static_cast<double>(boxes.size());
  // About kCellsPerBox cells per box over the extent; a long thin extent gets one row.
  double cellSize = std::sqrt(extent.x() * extent.y() / (n * kCellsPerBox));
  cellSize = std::max(
      {cellSize, longest / (n * kCellsPerBox), longest / static_cast<double>(kMaxCellsPerAxis)});
  if (!(cellSize > 0.0) || !std::isfinite(cellSize)) {
    cellSize = std::isfinite(longest) && longest > 0.0 ? longest : 1.0;
  }
  // Coarser cells until the box-in-cell entries fit, counted before anything is allocated.
  setCells(cellSize);
  while (entryCount(boxes) > static_cast<double>(kMaxEntriesPerBox * boxes.size() + 1024) &&
         cellSize < longest) {
    cellSize *= 2.0;
    setCells(cellSize);
  }
  fill(boxes);
}

void BoxGridIndex::setCells(double cellSize) {
  cellSize_ = cellSize;
  inverseCell_ = 1.0 / cellSize;
  const Vec2 extent = max_ - min_;
  const auto cellsAlong = [&](double length) {
    const double count = std::floor(length * inverseCell_) + 1.0;
    return static_cast<int>(std::min(count, static_cast<double>(kMaxCellsPerAxis)));
  };
  columns_ = cellsAlong(extent.x());
  rows_ = cellsAlong(extent.y());
  // A coordinate rounds to a cell with a relative error of a few ulps of its magnitude.
  margin_ = 1e-9 * (min_.cwiseAbs().maxCoeff() + max_.cwiseAbs().maxCoeff() + cellSize);
}

double BoxGridIndex::entryCount(const std::vector<Box>& boxes) const {
  double entries = 0.0;
  for (const Box& box : boxes) {
    entries += static_cast<double>(column(box.max.x()) - column(box.min.x()) + 1) *
               static_cast<double>(row(box.max.y()) - row(box.min.y()) + 1);
  }
  return entries;
}

void BoxGridIndex::fill(const std::vector<Box>& boxes) {
  const std::size_t cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  firstColumn_.assign(boxes.size(), 0);
  firstRow_.assign(boxes.size(), 0);
  std::vector<std::uint32_t> counts(cells + 1, 0);
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    firstColumn_[b] = column(boxes[b].min.x());
    firstRow_[b] = row(boxes[b].min.y());
    const int i1 = column(boxes[b].max.x());
    const int j1 = row(boxes[b].max.y());
    for (int j = firstRow_[b]; j <= j1; ++j) {
      for (int i = firstColumn_[b]; i <= i1; ++i) {
        ++counts[cellIndex(i, j) + 1];
      }
    }
  }
  for (std::size_t c = 0; c < cells; ++c) {
    counts[c + 1] += counts[c];
  }
  cellStart_ = counts;
  cellBoxes_.assign(cellStart_.back(), 0);
  // Boxes in increasing index order within every cell.
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const int i1 = column(boxes[b].max.x());
    const int j1 = row(boxes[b].max.y());
    for (int j = firstRow_[b]; j <= j1; ++j) {
      for (int i = firstColumn_[b]; i <= i1; ++i) {
        cellBoxes_[counts[cellIndex(i, j)]++] = static_cast<std::uint32_t>(b);
      }
    }
  }
}

double BoxGridIndex::gapOutside(const Vec2& p, int i0, int i1, int j0, int j1) const {
  double gap = std::numeric_limits<double>::infinity();
  if (i0 > 0) {
    gap = std::min(gap, p.x() - (min_.x() + static_cast<double>(i0) * cellSize_));
  }
  if (i1 < columns_ - 1) {
    gap = std::min(gap, min_.x() + static_cast<double>(i1 + 1) * cellSize_ - p.x());
  }
  if (j0 > 0) {
    gap = std::min(gap, p.y() - (min_.y() + static_cast<double>(j0) * cellSize_));
  }
  if (j1 < rows_ - 1) {
    gap = std::min(gap, min_.y() + static_cast<double>(j1 + 1) * cellSize_ - p.y());
  }
  return gap - margin_;
}

}  // namespace rtplan::detail
