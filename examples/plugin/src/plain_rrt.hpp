#pragma once

// Plain RRT (LaValle 1998) as an rtplan planner plugin: the example of
// docs/adding-a-planner.md. One iterate() is one sample: the nearest node, a step of at most
// `range` toward the sample, and the new node if the swept disc is free. A batch planner: it
// derives from planner_kit::BatchPlanner, which publishes the path and follows it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/planner_kit/batch_planner.hpp"

namespace example {

struct PlainRrtParams {
  double range = 2.0;      ///< steering distance [m]
  double goalBias = 0.05;  ///< probability of sampling the goal
};

class PlainRrt final : public rtplan::planner_kit::BatchPlanner {
 public:
  /// The registry entry: name, summary, capabilities, declared parameters and the factory.
  static rtplan::PlannerEntry entry();

  PlainRrt(const rtplan::PlanningProblem& problem, const PlainRrtParams& params, rtplan::Rng rng);

  rtplan::IterationResult iterate() override;
  std::vector<std::string> checkInvariants() const override;
  rtplan::TreeSnapshot tree() const override;
  std::size_t treeSize() const override { return positions_.size(); }
  rtplan::PlannerCounters counters() const override { return counters_; }

 private:
  rtplan::PlanningProblem problem_;
  PlainRrtParams params_;
  rtplan::Rng rng_;
  std::unique_ptr<rtplan::NeighborIndex> index_ = rtplan::makeKdTreeIndex();
  std::vector<rtplan::Vec2> positions_;
  std::vector<std::int32_t> parents_;
  std::uint64_t attempts_ = 0;
  rtplan::PlannerCounters counters_;
};

}  // namespace example
