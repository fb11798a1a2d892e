#pragma once

// The example of docs/adding-a-planner.md: plain RRT (LaValle 1998) as an rtplan plugin.
// One iterate() = one sample: nearest node, steer by at most `range`, add the node if the
// edge is free. The tests build this file and run it through the same checks as the
// built-in planners (tests/docs/example_planner_test.cpp).

#include <memory>
#include <vector>

#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/planner.hpp"
#include "rtplan/framework/registry.hpp"
#include "rtplan/planner_kit/batch_planner.hpp"

namespace rtplan::examples {

struct PlainRrtParams {
  double range = 2.0;
  double goalBias = 0.05;
};

class PlainRrt final : public planner_kit::BatchPlanner {
 public:
  /// The registry entry: name, one-line summary, declared parameters and the factory.
  static PlannerEntry entry();

  PlainRrt(const PlanningProblem& problem, const PlainRrtParams& params, Rng rng);

  IterationResult iterate() override;
  std::vector<std::string> checkInvariants() const override;
  TreeSnapshot tree() const override;
  std::size_t treeSize() const override { return positions_.size(); }
  PlannerCounters counters() const override { return counters_; }

 private:
  PlanningProblem problem_;
  PlainRrtParams params_;
  Rng rng_;
  std::unique_ptr<NeighborIndex> index_ = makeKdTreeIndex();
  std::vector<Vec2> positions_;
  std::vector<std::int32_t> parents_;
  std::uint64_t attempts_ = 0;
  PlannerCounters counters_;
};

}  // namespace rtplan::examples
