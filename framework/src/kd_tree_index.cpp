// The only file that includes nanoflann. Debian 12 ships nanoflann 1.4 (the old API:
// SearchParams, results as std::vector<std::pair<Index, Dist>>, and a dynamic index with
// findNeighbors() only), so everything version-specific stays here.
// GCC 12 at -O2 reports -Wmaybe-uninitialized inside nanoflann 1.4's dynamic index, where
// std::vector copies a KDTreeBaseClass whose root_bbox is computed later, before any use.
// The warning fires at our instantiation, so it is silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <cmath>
#include <limits>
#include <memory>

#include <nanoflann.hpp>

#include "neighbor_order.hpp"
#include "rtplan/framework/neighbor_index.hpp"

namespace rtplan {
namespace {

/// nanoflann's dataset adaptor over our point vector.
struct PointCloud {
  std::vector<Vec2> points;

  std::size_t kdtree_get_point_count() const { return points.size(); }  // NOLINT
  double kdtree_get_pt(std::size_t index, std::size_t dim) const {      // NOLINT
    return points[index][static_cast<Eigen::Index>(dim)];
  }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*box*/) const {  // NOLINT
    return false;
  }
};

using Metric = nanoflann::L2_Simple_Adaptor<double, PointCloud, double, NeighborIndex::Id>;
using StaticTree = nanoflann::KDTreeSingleIndexAdaptor<Metric, PointCloud, 2, NeighborIndex::Id>;
using DynamicTree =
    nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, PointCloud, 2, NeighborIndex::Id>;

constexpr std::size_t kLeafSize = 10;
constexpr std::size_t kMaxDynamicPoints = std::size_t{1} << 24U;

/// Points given to build() live in a static tree built in one batch; points added later live
/// in nanoflann's dynamic (logarithmic-method) tree, which needs its own 0-based ids, so it
/// indexes a second cloud and its ids are offset by the static count. Queries merge both.
class KdTreeIndex final : public NeighborIndex {
 public:
  KdTreeIndex() { build({}); }

  void build(const std::vector<Vec2>& points) override {
    staticCloud_.points = points;
    dynamicCloud_.points.clear();
    staticTree_.reset();
    if (!points.empty()) {
      staticTree_ = std::make_unique<StaticTree>(
          2, staticCloud_, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
    }
    dynamicTree_ = std::make_unique<DynamicTree>(
        2, dynamicCloud_, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize), kMaxDynamicPoints);
  }

  Id add(const Vec2& point) override {
    const auto local = static_cast<Id>(dynamicCloud_.points.size());
    dynamicCloud_.points.push_back(point);
    dynamicTree_->addPoints(local, local);
    return staticOffset() + local;
  }

  std::size_t size() const override {
    return staticCloud_.points.size() + dynamicCloud_.points.size();
  }

  const Vec2& point(Id id) const override {
    return id < staticOffset() ? staticCloud_.points.at(id)
                               : dynamicCloud_.points.at(id - staticOffset());
  }

  std::optional<Neighbor> nearest(const Vec2& query) const override {
    std::vector<Neighbor> one;
    nearestK(query, 1, one);
    if (one.empty()) {
      return std::nullopt;
    }
    return one.front();
  }

  void nearestK(const Vec2& query, std::size_t k, std::vector<Neighbor>& out) const override {
    out.clear();
    if (k == 0 || size() == 0) {
      return;
    }
    // The k best of the union of each tree's k best are the k best overall. One extra
    // candidate per tree lets a tie at the k-th place be broken by id.
    collectK(staticTree_.get(), 0, query, k + 1, out);
    if (!dynamicCloud_.points.empty()) {
      collectK(dynamicTree_.get(), staticOffset(), query, k + 1, out);
    }
    detail::sortByDistance(out);
    if (out.size() > k) {
      out.resize(k);
    }
  }

  void withinRadius(const Vec2& query, double radius, std::vector<Neighbor>& out) const override {
    out.clear();
    const double radiusSquared = radius * radius;  // nanoflann's L2 works on squared distances
    const double q[2] = {query.x(), query.y()};
    std::vector<std::pair<Id, double>> hits;
    if (staticTree_) {
      nanoflann::RadiusResultSet<double, Id> result(radiusSquared, hits);
      staticTree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0F, false));
      append(hits, 0, out);
    }
    if (!dynamicCloud_.points.empty()) {
      hits.clear();
      nanoflann::RadiusResultSet<double, Id> result(radiusSquared, hits);
      dynamicTree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0F, false));
      append(hits, staticOffset(), out);
    }
    detail::sortById(out);
  }

 private:
  Id staticOffset() const { return static_cast<Id>(staticCloud_.points.size()); }

  template <typename Tree>
  static void collectK(const Tree* tree, Id offset, const Vec2& query, std::size_t k,
                       std::vector<Neighbor>& out) {
    if (tree == nullptr) {
      return;
    }
    std::vector<Id> ids(k);
    std::vector<double> distancesSquared(k);
    nanoflann::KNNResultSet<double, Id> result(k);
    result.init(ids.data(), distancesSquared.data());
    const double q[2] = {query.x(), query.y()};
    tree->findNeighbors(result, q, nanoflann::SearchParams());
    for (std::size_t i = 0; i < result.size(); ++i) {
      out.push_back({offset + ids[i], std::sqrt(distancesSquared[i])});
    }
  }

  static void append(const std::vector<std::pair<Id, double>>& hits, Id offset,
                     std::vector<Neighbor>& out) {
    for (const auto& [id, distanceSquared] : hits) {
      out.push_back({offset + id, std::sqrt(distanceSquared)});
    }
  }

  PointCloud staticCloud_;
  PointCloud dynamicCloud_;
  std::unique_ptr<StaticTree> staticTree_;
  std::unique_ptr<DynamicTree> dynamicTree_;
};

}  // namespace

std::unique_ptr<NeighborIndex> makeKdTreeIndex() { return std::make_unique<KdTreeIndex>(); }

}  // namespace rtplan
