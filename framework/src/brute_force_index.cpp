#include <algorithm>
#include <limits>

#include "neighbor_order.hpp"
#include "rtplan/framework/neighbor_index.hpp"

namespace rtplan {
namespace {

/// The oracle: every query is a linear scan in id order.
class BruteForceIndex final : public NeighborIndex {
 public:
  void build(const std::vector<Vec2>& points) override { points_ = points; }
  Id add(const Vec2& point) override {
    points_.push_back(point);
    return static_cast<Id>(points_.size() - 1);
  }
  std::size_t size() const override { return points_.size(); }
  const Vec2& point(Id id) const override { return points_.at(id); }

  std::optional<Neighbor> nearest(const Vec2& query) const override {
    std::optional<Neighbor> best;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d = (points_[i] - query).norm();
      if (!best || d < best->distance) {
        best = Neighbor{static_cast<Id>(i), d};
      }
    }
    return best;
  }

  void nearestK(const Vec2& query, std::size_t k, std::vector<Neighbor>& out) const override {
    out.clear();
    for (std::size_t i = 0; i < points_.size(); ++i) {
      out.push_back({static_cast<Id>(i), (points_[i] - query).norm()});
    }
    detail::sortByDistance(out);
    out.resize(std::min(k, out.size()));
  }

  void withinRadius(const Vec2& query, double radius, std::vector<Neighbor>& out) const override {
    out.clear();
    const double radiusSquared = radius * radius;
    for (std::size_t i = 0; i < points_.size(); ++i) {
      const double d2 = (points_[i] - query).squaredNorm();
      if (d2 < radiusSquared) {
        out.push_back({static_cast<Id>(i), std::sqrt(d2)});
      }
    }
  }

 private:
  std::vector<Vec2> points_;
};

}  // namespace

std::unique_ptr<NeighborIndex> makeBruteForceIndex() { return std::make_unique<BruteForceIndex>(); }

}  // namespace rtplan
