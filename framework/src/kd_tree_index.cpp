// The only file that includes nanoflann. Debian 12 ships nanoflann 1.4 (the old API:
// SearchParams, results as std::vector<std::pair<Index, Dist>>, and a dynamic index with
// findNeighbors() only), so everything version-specific stays here.
// GCC 12 at -O2 reports -Wmaybe-uninitialized inside nanoflann 1.4's dynamic index, where
// std::vector copies a KDTreeBaseClass whose root_bbox is computed later, before any use.
// The warning fires at our instantiation, so it is silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#include <algorithm>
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

/// A nanoflann result set for the k nearest: a bounded max-heap on (squared distance, id),
/// so an insertion costs O(log k) instead of KNNResultSet's O(k) insertion sort (k is about
/// 385 for k-nearest RRT* at 45 000 nodes). worstDist() is the next double above the k-th
/// distance, so a point tied with the k-th is still offered and the tie goes to the lower id.
/// One set serves both trees (ids offset by `offset`), so the second search prunes with the
/// first one's bound.
class HeapKnnResultSet {
 public:
  using DistanceType = double;
  using IndexType = NeighborIndex::Id;
  struct Candidate {
    double distanceSquared;
    NeighborIndex::Id id;
    bool operator<(const Candidate& other) const {
      return distanceSquared < other.distanceSquared ||
             (distanceSquared == other.distanceSquared && id < other.id);
    }
  };

  HeapKnnResultSet(std::size_t k, std::vector<Candidate>& heap) : k_(k), heap_(heap) {
    heap_.clear();
  }

  void setOffset(NeighborIndex::Id offset) { offset_ = offset; }
  bool full() const { return heap_.size() == k_; }
  double worstDist() const { return worst_; }
  bool addPoint(double distanceSquared, NeighborIndex::Id index) {
    const Candidate candidate{distanceSquared, offset_ + index};
    if (heap_.size() < k_) {
      heap_.push_back(candidate);
      std::push_heap(heap_.begin(), heap_.end());
    } else if (candidate < heap_.front()) {
      std::pop_heap(heap_.begin(), heap_.end());
      heap_.back() = candidate;
      std::push_heap(heap_.begin(), heap_.end());
    } else {
      return true;
    }
    if (full()) {
      worst_ =
          std::nextafter(heap_.front().distanceSquared, std::numeric_limits<double>::infinity());
    }
    return true;  // keep searching
  }

 private:
  std::size_t k_;
  std::vector<Candidate>& heap_;
  NeighborIndex::Id offset_ = 0;
  double worst_ = std::numeric_limits<double>::infinity();
};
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
    searchK(query, 1);
    if (knnHeap_.empty()) {
      return std::nullopt;
    }
    return Neighbor{knnHeap_.front().id, std::sqrt(knnHeap_.front().distanceSquared)};
  }

  void nearestK(const Vec2& query, std::size_t k, std::vector<Neighbor>& out) const override {
    out.clear();
    if (k == 0 || size() == 0) {
      return;
    }
    using Candidate = HeapKnnResultSet::Candidate;
    const std::size_t want = std::min(k, size());
    if (want <= kHeapK || knnRadius_ <= 0.0) {
      searchK(query, want);  // small k, or no radius estimate yet: the bounded heap
    } else {
      // Large k: a radius search (appends only) grown until it holds k points, then a
      // selection. Any ball holding >= k points holds the k nearest and everything tied with
      // the k-th, so the result is exact; the radius only decides the speed. It starts from
      // the previous query's k-th distance (with a margin) and doubles when short.
      double radius = knnRadius_;
      while (true) {
        collectWithin(query, radius * radius);
        if (knnHeap_.size() >= want) {
          break;
        }
        radius *= 2.0;
      }
      std::nth_element(knnHeap_.begin(), knnHeap_.begin() + static_cast<std::ptrdiff_t>(want - 1),
                       knnHeap_.end());
      knnHeap_.resize(want);
    }
    double kth = 0.0;
    for (const Candidate& candidate : knnHeap_) {
      kth = std::max(kth, candidate.distanceSquared);
      out.push_back({candidate.id, std::sqrt(candidate.distanceSquared)});
    }
    knnRadius_ = want > kHeapK ? 1.2 * std::sqrt(kth) + 1e-12 : knnRadius_;
    detail::sortByDistance(out);
  }

  void withinRadius(const Vec2& query, double radius, std::vector<Neighbor>& out) const override {
    out.clear();
    const double radiusSquared = radius * radius;  // nanoflann's L2 works on squared distances
    const double q[2] = {query.x(), query.y()};
    if (staticTree_) {
      radiusHits_.clear();
      nanoflann::RadiusResultSet<double, Id> result(radiusSquared, radiusHits_);
      staticTree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0F, false));
      append(radiusHits_, 0, out);
    }
    if (!dynamicCloud_.points.empty()) {
      radiusHits_.clear();
      nanoflann::RadiusResultSet<double, Id> result(radiusSquared, radiusHits_);
      dynamicTree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0F, false));
      append(radiusHits_, staticOffset(), out);
    }
    detail::sortById(out);
  }

 private:
  Id staticOffset() const { return static_cast<Id>(staticCloud_.points.size()); }

  /// The k nearest of both trees into knnHeap_ (a heap, not sorted).
  void searchK(const Vec2& query, std::size_t k) const {
    HeapKnnResultSet result(k, knnHeap_);
    const double q[2] = {query.x(), query.y()};
    if (staticTree_) {
      staticTree_->findNeighbors(result, q, nanoflann::SearchParams());
    }
    if (!dynamicCloud_.points.empty()) {
      result.setOffset(staticOffset());
      dynamicTree_->findNeighbors(result, q, nanoflann::SearchParams());
    }
  }

  /// Every point with squared distance below `radiusSquared`, into knnHeap_ (unordered).
  void collectWithin(const Vec2& query, double radiusSquared) const {
    knnHeap_.clear();
    const double q[2] = {query.x(), query.y()};
    if (staticTree_) {
      radiusHits_.clear();
      nanoflann::RadiusResultSet<double, Id> result(radiusSquared, radiusHits_);
      staticTree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0F, false));
      for (const auto& [id, d2] : radiusHits_) {
        knnHeap_.push_back({d2, id});
      }
    }
    if (!dynamicCloud_.points.empty()) {
      radiusHits_.clear();
      nanoflann::RadiusResultSet<double, Id> result(radiusSquared, radiusHits_);
      dynamicTree_->findNeighbors(result, q, nanoflann::SearchParams(32, 0.0F, false));
      for (const auto& [id, d2] : radiusHits_) {
        knnHeap_.push_back({d2, staticOffset() + id});
      }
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
  // Query scratch, reused so that a query allocates nothing once warmed up (the index belongs
  // to one planner: queries are not meant to run concurrently).
  /// Up to this k the bounded heap is used; above it, the radius search and selection.
  static constexpr std::size_t kHeapK = 16;
  mutable std::vector<HeapKnnResultSet::Candidate> knnHeap_;
  mutable double knnRadius_ = 0.0;  ///< the last large-k query's k-th distance, with a margin
  mutable std::vector<std::pair<Id, double>> radiusHits_;
};

}  // namespace

std::unique_ptr<NeighborIndex> makeKdTreeIndex() { return std::make_unique<KdTreeIndex>(); }

}  // namespace rtplan
