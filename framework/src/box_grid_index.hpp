#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan::detail {

/// A uniform grid over the boxes' bounding box: each cell lists the boxes that overlap it
/// (closed intervals, so a box touching a cell's edge is listed there too). The queries of
/// StaticWorld visit only the cells a query's bounding box covers and run the same exact
/// per-box tests as a linear scan, so they give identical answers; the grid only skips boxes
/// that cannot matter. Cell indices come from one monotone function for boxes and queries,
/// so a box that overlaps a query range always shares a cell with it.
class BoxGridIndex {
 public:
  explicit BoxGridIndex(const std::vector<Box>& boxes);

  /// Calls visit(i) once for every box i whose cells meet the range [lo, hi], until visit
  /// returns true; returns whether one did. Boxes that do not overlap the range may be
  /// visited too (callers run exact tests).
  template <typename Visit>
  bool anyInRange(const Vec2& lo, const Vec2& hi, Visit&& visit) const {
    if (boxCount_ == 0 || hi.x() < min_.x() || hi.y() < min_.y() || lo.x() > max_.x() ||
        lo.y() > max_.y()) {
      return false;
    }
    const int i0 = column(lo.x());
    const int i1 = column(hi.x());
    const int j0 = row(lo.y());
    const int j1 = row(hi.y());
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const std::size_t cell = cellIndex(i, j);
        for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
          const std::uint32_t box = cellBoxes_[k];
          // A box spanning several visited cells is handled in one: the first cell of the
          // overlap of its cell range with the query's.
          if (std::max(firstColumn_[box], i0) != i || std::max(firstRow_[box], j0) != j) {
            continue;
          }
          if (visit(box)) {
            return true;
          }
        }
      }
    }
    return false;
  }

  /// Visits boxes in rings of cells around p, nearest rings first: visit(i) gets each box
  /// of a ring (possibly more than once) and updates `best`, the caller's best distance so
  /// far; the search stops once `best` is strictly below the distance from p to every
  /// unvisited cell, so no unvisited box can be as near as (or tie with) the best one.
  template <typename Visit>
  void nearestRings(const Vec2& p, const double& best, Visit&& visit) const {
    if (boxCount_ == 0) {
      return;
    }
    const int ci = column(p.x());
    const int cj = row(p.y());
    visitCell(ci, cj, visit);
    for (int k = 1;; ++k) {
      const int i0 = std::max(0, ci - k + 1);
      const int i1 = std::min(columns_ - 1, ci + k - 1);
      const int j0 = std::max(0, cj - k + 1);
      const int j1 = std::min(rows_ - 1, cj + k - 1);
      if (i0 == 0 && j0 == 0 && i1 == columns_ - 1 && j1 == rows_ - 1) {
        return;  // every cell visited
      }
      if (best < gapOutside(p, i0, i1, j0, j1)) {
        return;
      }
      for (int j = std::max(0, cj - k); j <= std::min(rows_ - 1, cj + k); ++j) {
        if (j == cj - k || j == cj + k) {
          for (int i = std::max(0, ci - k); i <= std::min(columns_ - 1, ci + k); ++i) {
            visitCell(i, j, visit);
          }
          continue;
        }
        if (ci - k >= 0) {
          visitCell(ci - k, j, visit);
        }
        if (ci + k < columns_) {
          visitCell(ci + k, j, visit);
        }
      }
    }
  }

  int columns() const { return columns_; }
  int rows() const { return rows_; }

 private:
  int column(double x) const { return clampedCell((x - min_.x()) * inverseCell_, columns_); }
  int row(double y) const { return clampedCell((y - min_.y()) * inverseCell_, rows_); }
  static int clampedCell(double t, int count) {
    if (!(t >= 0.0)) {
      return 0;
    }
    if (t >= static_cast<double>(count)) {
      return count - 1;
    }
    return static_cast<int>(t);
  }
  std::size_t cellIndex(int i, int j) const {
    return static_cast<std::size_t>(j) * static_cast<std::size_t>(columns_) +
           static_cast<std::size_t>(i);
  }
  template <typename Visit>
  void visitCell(int i, int j, Visit& visit) const {
    const std::size_t cell = cellIndex(i, j);
    for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k) {
      visit(cellBoxes_[k]);
    }
  }
  /// A lower bound on the distance from p to any box listed only outside the cells
  /// [i0, i1] x [j0, j1] (infinite on the sides where the grid ends), less a margin for the
  /// rounding of the cell function.
  double gapOutside(const Vec2& p, int i0, int i1, int j0, int j1) const;
  void setCells(double cellSize);
  double entryCount(const std::vector<Box>& boxes) const;
  void fill(const std::vector<Box>& boxes);

  std::size_t boxCount_ = 0;
  Vec2 min_{0.0, 0.0};
  Vec2 max_{0.0, 0.0};
  double cellSize_ = 1.0;
  double inverseCell_ = 1.0;
  double margin_ = 0.0;
  int columns_ = 1;
  int rows_ = 1;
  std::vector<std::uint32_t> cellStart_;  ///< CSR: cell c lists cellBoxes_[start[c], start[c+1])
  std::vector<std::uint32_t> cellBoxes_;
  std::vector<int> firstColumn_;  ///< per box: its first cell
  std::vector<int> firstRow_;
};

}  // namespace rtplan::detail
