#pragma once

// FMT* (Janson, Schmerling, Clark, Pavone, "Fast Marching Tree", IJRR 2015), run inside the
// tick loop: each iterate() processes one x of Near(z) ∩ V_unv, or closes z and selects the
// next one, so the work per iteration is one cached neighbour query and at most one swept-disc
// check. The radius is the RT-FMT paper's eq. (1) (PRM* constant, gamma_s).

#include <cstdint>
#include <memory>
#include <optional>
#include <queue>
#include <unordered_set>
#include <vector>

#include "rtplan/framework/cell_ordered_points.hpp"
#include "rtplan/framework/free_space.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scratch_vector.hpp"
#include "rtplan/framework/tree_observation.hpp"
#include "rtplan/planner_kit/batch_planner.hpp"

namespace rtplan::planners {

struct FmtStarParams {
  double gammaS = 1.1;
  RadiusLog radiusLog = RadiusLog::kNatural;
  FreeMeasureEstimate freeMeasure = FreeMeasureEstimate::kWaldUpper;
  bool cacheCollisionChecks = true;
  std::int64_t maxTrialsPerSample = 1000;

  static ParamSchema schema();
  static FmtStarParams fromParamSet(const ParamSet& set);
};

class FmtStar final : public planner_kit::BatchPlanner, public TreeObservable {
 public:
  static constexpr const char* kName = "fmt_star";
  static PlannerEntry entry();

  FmtStar(const PlanningProblem& problem, const FmtStarParams& params, Rng rng);

  IterationResult iterate() override;
  std::vector<std::string> checkInvariants() const override;
  TreeSnapshot tree() const override;
  void observeTree(std::vector<ObservedNode>& out) const override;
  std::size_t treeSize() const override { return treeSize_; }
  PlannerCounters counters() const override { return counters_; }

  double radius() const { return radius_; }
  double freeMeasure() const { return freeMeasure_; }
  /// Points whose distance the neighbour queries computed (the work measure of the grid).
  std::uint64_t pointsScanned() const { return grid_ ? grid_->pointsScanned() : 0; }

 private:
  // Nodes are numbered in the grid's cell order (spatial neighbours close in memory). Every
  // order that decides a result uses the draw-order id instead (`drawId_`: samples in draw
  // order, then start, goal), so the plans are those of a planner numbered in draw order.
  using Id = CellOrderedPoints::Id;
  enum class State : std::uint8_t { kUnvisited, kOpen, kOpenNew, kClosed };
  struct OpenEntry {
    double cost;
    Id drawId;  ///< the tie-break: lower draw-order id first
    Id id;
    bool operator>(const OpenEntry& other) const {
      return cost > other.cost || (cost == other.cost && drawId > other.drawId);
    }
  };
  struct NeighborRange {
    const Id* first;
    const Id* last;
    const Id* begin() const { return first; }
    const Id* end() const { return last; }
  };
  static constexpr std::uint32_t kUnknown = 0xFFFFFFFFU;

  NeighborRange near(Id node);
  bool collisionFree(Id from, Id to);
  void expand(Id x);
  void closeZ();

  PlanningProblem problem_;
  FmtStarParams params_;
  std::optional<CellOrderedPoints> grid_;
  std::vector<Vec2> positions_;  ///< by node id (cell order)
  std::vector<Id> drawId_;
  std::vector<State> state_;
  std::vector<double> cost_;
  std::vector<std::int32_t> parent_;
  // Near(v) of every queried node, packed: neighborStart_[v] into neighborArena_, and
  // neighborCount_[v] = kUnknown until queried (no per-node allocation).
  ScratchVector<Id> neighborArena_;  // on huge pages, grown without zero-filling (9 MB at 45k)
  std::vector<std::uint32_t> neighborStart_;
  std::vector<std::uint32_t> neighborCount_;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<>> open_;
  std::vector<Id> openNew_;
  std::vector<Id> xNear_;
  std::unordered_set<std::uint64_t> failedEdges_;
  Id start_ = 0;
  Id goal_ = 0;
  Id z_ = 0;
  bool zLoaded_ = false;
  double radius_ = 0.0;
  double freeMeasure_ = 0.0;
  std::size_t treeSize_ = 1;
  PlannerCounters counters_;
};

}  // namespace rtplan::planners
