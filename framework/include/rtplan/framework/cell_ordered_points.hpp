#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/scratch_vector.hpp"

namespace rtplan {

/// A fixed point set bucketed into a uniform grid of square cells and renumbered in cell order
/// (row-major cells, points of a cell in their original order). A row of cells is then one
/// contiguous id range, so a radius query scans a few contiguous stretches of plain coordinate
/// arrays and produces ids in ascending order without a sort, and a planner that numbers its
/// nodes by these ids keeps spatial neighbours close in memory.
///
/// Same result set as NeighborIndex::withinRadius (distance strictly below the radius, with
/// the same squared-distance arithmetic), but ids are cell-order ids: use originalId() to map
/// back. Queries write into the caller's buffer and allocate nothing once it has capacity.
class CellOrderedPoints {
 public:
  using Id = std::uint32_t;

  /// Buckets `points` into cells of side `cellSize` (> 0) over their bounding box.
  CellOrderedPoints(const std::vector<Vec2>& points, double cellSize);

  std::size_t size() const { return xs_.size(); }
  /// The position in the constructor's `points` of the point with cell-order id `id`.
  Id originalId(Id id) const { return original_[id]; }
  /// The cell-order id of the constructor's `points[original]`.
  Id cellOrderId(Id original) const { return cellOrder_[original]; }
  Vec2 point(Id id) const { return {xs_[id], ys_[id]}; }

  static constexpr Id kNoId = 0xFFFFFFFFU;

  /// Appends to `out` the ids of the points at distance strictly below `radius` from `query`,
  /// in ascending id order, leaving out `exclude` (e.g. the query point's own id). Reserve
  /// `out` to keep it from reallocating.
  void appendWithinRadius(const Vec2& query, double radius, std::vector<Id>& out,
                          Id exclude = kNoId) const;
  /// The same into a scratch buffer (scratch_vector.hpp), which grows without zero-filling
  /// the candidates' slots.
  void appendWithinRadius(const Vec2& query, double radius, ScratchVector<Id>& out,
                          Id exclude = kNoId) const;

  /// Points whose distance was computed by the queries so far (the work measure).
  std::uint64_t pointsScanned() const { return pointsScanned_; }
  std::int32_t columns() const { return columns_; }
  std::int32_t rows() const { return rows_; }

 private:
  template <class Vector>
  void append(const Vec2& query, double radius, Vector& out, Id exclude) const;
  std::int32_t columnOf(double x) const;
  std::int32_t rowOf(double y) const;

  double minX_ = 0.0;
  double minY_ = 0.0;
  double cellSize_ = 1.0;
  std::int32_t columns_ = 1;
  std::int32_t rows_ = 1;
  std::vector<double> xs_;  ///< by cell-order id
  std::vector<double> ys_;
  std::vector<Id> original_;
  std::vector<Id> cellOrder_;
  std::vector<Id> cellStart_;  ///< cell c holds ids [cellStart_[c], cellStart_[c + 1])
  mutable std::uint64_t pointsScanned_ = 0;
};

}  // namespace rtplan
