#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan {

/// Nearest-neighbour queries over a set of points with dense ids 0, 1, 2, ... in insertion
/// order. The planners' neighbour sets come only from here, so every planner shares one
/// kd-tree implementation (nanoflann, hidden in the .cpp) and one brute-force oracle.
class NeighborIndex {
 public:
  using Id = std::uint32_t;
  struct Neighbor {
    Id id;
    double distance;
  };

  virtual ~NeighborIndex() = default;

  /// Replaces the contents with `points` (ids 0..n-1), built in one batch.
  virtual void build(const std::vector<Vec2>& points) = 0;
  /// Appends one point; returns its id (= the previous size()).
  virtual Id add(const Vec2& point) = 0;
  virtual std::size_t size() const = 0;
  virtual const Vec2& point(Id id) const = 0;

  /// The closest point, or nothing when the index is empty. Ties go to the lower id.
  virtual std::optional<Neighbor> nearest(const Vec2& query) const = 0;
  /// The k closest points, sorted by distance (ties by id).
  virtual void nearestK(const Vec2& query, std::size_t k, std::vector<Neighbor>& out) const = 0;
  /// Every point at distance strictly below `radius`, sorted by id so that results do not
  /// depend on the tree's internal order.
  virtual void withinRadius(const Vec2& query, double radius, std::vector<Neighbor>& out) const = 0;
};

/// The nanoflann kd-tree: a static tree for build() plus a dynamic one for add().
std::unique_ptr<NeighborIndex> makeKdTreeIndex();
/// Linear scans; the test oracle.
std::unique_ptr<NeighborIndex> makeBruteForceIndex();

}  // namespace rtplan
