#pragma once

// FMT* (Janson, Schmerling, Clark, Pavone, "Fast Marching Tree", IJRR 2015), run inside the
// tick loop: each iterate() processes one x of Near(z) ∩ V_unv, or closes z and selects the
// next one, so the work per iteration is one cached neighbour query and at most one swept-disc
// check. The radius is the RT-FMT paper's eq. (1) (PRM* constant, gamma_s).

#include <cstdint>
#include <memory>
#include <queue>
#include <unordered_set>
#include <vector>

#include "rtplan/framework/free_space.hpp"
#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/params.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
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

class FmtStar final : public planner_kit::BatchPlanner {
 public:
  static constexpr const char* kName = "fmt_star";
  static PlannerEntry entry();

  FmtStar(const PlanningProblem& problem, const FmtStarParams& params, Rng rng);

  IterationResult iterate() override;
  std::vector<std::string> checkInvariants() const override;
  TreeSnapshot tree() const override;
  std::size_t treeSize() const override { return treeSize_; }
  PlannerCounters counters() const override { return counters_; }

  double radius() const { return radius_; }
  double freeMeasure() const { return freeMeasure_; }

 private:
  using Id = NeighborIndex::Id;
  enum class State : std::uint8_t { kUnvisited, kOpen, kOpenNew, kClosed };
  struct OpenEntry {
    double cost;
    Id id;
    bool operator>(const OpenEntry& other) const {
      return cost > other.cost || (cost == other.cost && id > other.id);
    }
  };

  const std::vector<Id>& near(Id node);
  bool collisionFree(Id from, Id to);
  void expand(Id x);
  void closeZ();

  PlanningProblem problem_;
  FmtStarParams params_;
  std::unique_ptr<NeighborIndex> index_;
  std::vector<Vec2> positions_;
  std::vector<State> state_;
  std::vector<double> cost_;
  std::vector<std::int32_t> parent_;
  std::vector<std::vector<Id>> neighbors_;
  std::vector<bool> neighborsKnown_;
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
