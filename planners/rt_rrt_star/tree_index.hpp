#pragma once

// The spatial index X_SI of RT-RRT* (Naderi et al. 2015, section 4.1): which tree nodes the
// planner looks at for x_closest, for the epsilon-ball X_near and for obstacle blocking.
//
// Two implementations:
//   - GridTreeIndex: the original's square cells, where a query sees only the nodes of its own
//     cell and of the nearest *populated* cell in each of 8 directions (the 3x3 "window"). This
//     truncates large neighbourhoods and blocking footprints, as the RT-FMT authors' baseline
//     does (rt-rrt-star.md 4.4, 4.5).
//   - KdTreeTreeIndex: the shared kd-tree; exact nearest node and exact balls.

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "rtplan/framework/geometry.hpp"
#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/scratch_vector.hpp"

namespace rtplan::planners {

/// The part of the tree an obstacle can block, captured once per tick: a list of grid cells
/// (the window of the obstacle's cell), or everything.
struct BlockRegion {
  bool everywhere = true;
  std::vector<std::int32_t> cells;  ///< sorted, when !everywhere
};

class TreeIndex {
 public:
  using Id = std::uint32_t;
  /// A query's output: its hits are compacted without a branch (every candidate written, the
  /// end advanced past the hits), so growing it must not zero-fill (scratch_vector.hpp).
  using IdList = ScratchVector<Id>;
  virtual ~TreeIndex() = default;

  /// Room for `n` nodes, so that no add() up to that count copies the per-node arrays: a copy
  /// is O(n) inside one iteration (about 500 us at 2048 nodes in the maze, a tick's worst case).
  virtual void reserve(std::size_t n) = 0;
  /// Appends node `id` (ids are dense and added in order).
  virtual void add(Id id, const Vec2& p) = 0;
  /// The closest node among those the index lets a query at q see.
  virtual std::optional<Id> closest(const Vec2& q) const = 0;
  /// The visible nodes at distance strictly below `radius`, in a deterministic order.
  virtual void near(const Vec2& q, double radius, IdList& out) const = 0;
  /// The region an obstacle centred at `center` may block.
  virtual BlockRegion blockRegion(const Vec2& center) const = 0;
  /// Whether node `id` lies in the region.
  virtual bool inRegion(const BlockRegion& region, Id id) const = 0;
  /// The nodes of the region at distance strictly below `radius` from `center`, in no
  /// particular order (the caller's blocking pass does not depend on it).
  virtual void nodesInRegion(const BlockRegion& region, const Vec2& center, double radius,
                             IdList& out) const = 0;
  /// Neighbour queries issued (closest, near and region scans), for the planner counters.
  std::uint64_t queries() const { return queries_; }

 protected:
  mutable std::uint64_t queries_ = 0;
};

/// The original's grid: `cellSize` squares covering `bounds` (ceil division, so 15 x 15 cells
/// of 2 m in the maze and 49 x 71 in the mine). Each cell keeps a link to the nearest populated
/// cell in each of 8 directions (same row or column for W/N/E/S, the open quadrant for the
/// diagonals, nearest by index distance, the first-populated cell winning ties), as [A]'s
/// regionManager does. [A] refreshes the links of every cell on every insertion; we do it only
/// when a cell becomes populated, which gives the same links: O(#cells) at most #cells times.
///
/// Inside each cell the nodes are also bucketed into `subdivisions` x `subdivisions` sub-cells,
/// so that a query visits only the sub-cells of its window cells that its ball (or, for
/// closest, the best distance so far) can reach. The results are exactly those of scanning
/// whole cells: the same nodes in the same order (window order, then id order in each cell)
/// and the same ties (the first in that order wins).
class GridTreeIndex final : public TreeIndex {
 public:
  GridTreeIndex(const Box& bounds, double cellSize, std::int32_t subdivisions = 4);

  void reserve(std::size_t n) override;
  void add(Id id, const Vec2& p) override;
  std::optional<Id> closest(const Vec2& q) const override;
  void near(const Vec2& q, double radius, IdList& out) const override;
  BlockRegion blockRegion(const Vec2& center) const override;
  bool inRegion(const BlockRegion& region, Id id) const override;
  void nodesInRegion(const BlockRegion& region, const Vec2& center, double radius,
                     IdList& out) const override;

  std::int32_t cellOf(const Vec2& p) const;
  /// The cell itself and its up to 8 linked cells.
  void window(std::int32_t cell, std::vector<std::int32_t>& out) const;
  std::int32_t columns() const { return columns_; }
  std::int32_t rows() const { return rows_; }
  /// Nodes whose distance the queries computed so far (the work measure of the sub-cells).
  std::uint64_t pointsScanned() const { return pointsScanned_; }

 private:
  static constexpr int kDirections = 8;
  /// Cells with at most this many nodes are scanned whole: sub-cells pay only when dense.
  static constexpr std::size_t kFewNodes = 48;
  void linkNewlyPopulated(std::int32_t cell);
  /// The sub-cell range of `cell` that can hold nodes within `radius` of q on each axis.
  struct SubRange {
    std::int32_t x0, x1, y0, y1;
  };
  SubRange subRange(std::int32_t cell, double qx, double qy, double radius) const;
  std::int32_t subIndex(double offset) const;
  /// Appends the nodes of `cell` within the open ball, in id order (or, with `idOrder` false,
  /// in the order of the cell's sub-cells, without sorting the hits).
  void appendInBall(std::int32_t cell, double qx, double qy, double radius, IdList& out,
                    bool idOrder = true) const;

  struct Point {  // plain doubles: the scans below are the hot loop, also in Debug builds
    double x;
    double y;
  };
  static double squaredDistance(const Point& a, const Point& b) {
    const double dx = a.x - b.x;
    const double dy = a.y - b.y;
    return dx * dx + dy * dy;
  }
  /// Appends the ids of `nodes` whose squared distance to `query` is below r2, in order.
  void appendHits(const std::vector<Id>& nodes, const Point& query, double r2, IdList& out) const;

  Box bounds_;
  double cellSize_;
  std::int32_t columns_ = 0;
  std::int32_t rows_ = 0;
  std::vector<Point> points_;
  std::vector<std::int32_t> nodeCell_;
  std::int32_t subdivisions_;
  double subSize_;
  double inverseSubSize_;
  struct Origin {
    double x, y;
  };
  std::vector<Origin> cellOrigin_;  ///< lower-left corner of each cell
  std::vector<std::size_t> cellCount_;
  std::vector<std::vector<Id>> cellNodes_;  ///< by cell, in id order
  std::vector<std::vector<Id>> subNodes_;   ///< cell * subdivisions^2 + sub-row * s + sub-column
  struct Bounds {  // of a sub-cell's nodes: the lower bound on their distance to a query
    double x0, y0, x1, y1;
  };
  std::vector<Bounds> subBounds_;
  std::vector<Bounds> cellBounds_;
  std::vector<std::array<std::int32_t, kDirections>> links_;
  /// The squared index distance of each link (the maximum for kNone).
  std::vector<std::array<std::int64_t, kDirections>> linkDistance_;
  mutable std::vector<std::int32_t> scratchCells_;
  mutable std::uint64_t pointsScanned_ = 0;
};

/// The shared kd-tree (rtplan::makeKdTreeIndex): exact queries; an obstacle may block any node.
class KdTreeTreeIndex final : public TreeIndex {
 public:
  KdTreeTreeIndex();

  void reserve(std::size_t /*n*/) override {}  // the shared index grows by its own rule
  void add(Id id, const Vec2& p) override;
  std::optional<Id> closest(const Vec2& q) const override;
  void near(const Vec2& q, double radius, IdList& out) const override;
  BlockRegion blockRegion(const Vec2& center) const override;
  bool inRegion(const BlockRegion& region, Id id) const override;
  void nodesInRegion(const BlockRegion& region, const Vec2& center, double radius,
                     IdList& out) const override;

 private:
  std::unique_ptr<NeighborIndex> index_;
  mutable std::vector<NeighborIndex::Neighbor> scratch_;
};

}  // namespace rtplan::planners
