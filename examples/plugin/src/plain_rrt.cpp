#include "plain_rrt.hpp"

#include <algorithm>
#include <utility>

#include "rtplan/planner_kit/paths.hpp"

namespace example {

using rtplan::IterationResult;
using rtplan::Vec2;

rtplan::PlannerEntry PlainRrt::entry() {
  rtplan::PlannerEntry e;
  e.name = "plain_rrt";  // stable snake_case key: records depend on it
  e.summary = "RRT (LaValle 1998): the example plugin of docs/adding-a-planner.md";
  // A batch planner, deterministic under its seed; one iteration is one nearest query and at
  // most one swept-disc check, whatever the tree size.
  e.capabilities.boundedIteration = true;
  e.schema.addReal("range", 2.0, 0.01, 1e6, "steering distance [m]")
      .addReal("goal_bias", 0.05, 0.0, 1.0, "probability of sampling the goal");
  e.factory = [](const rtplan::PlanningProblem& problem, const rtplan::ParamSet& set,
                 rtplan::Rng rng) {
    const PlainRrtParams params{set.real("range"), set.real("goal_bias")};
    return std::make_unique<PlainRrt>(problem, params, std::move(rng));
  };
  return e;
}

PlainRrt::PlainRrt(const rtplan::PlanningProblem& problem, const PlainRrtParams& params,
                   rtplan::Rng rng)
    : BatchPlanner(problem.robotRadius), problem_(problem), params_(params), rng_(std::move(rng)) {
  positions_.push_back(problem.start);
  parents_.push_back(rtplan::TreeSnapshot::kNoParent);
  index_->add(problem.start);
}

IterationResult PlainRrt::iterate() {
  if (finished()) {
    return IterationResult::kIdle;  // nothing left to do: the scheduler stops calling
  }
  if (attempts_ >= problem_.samples) {
    fail("sample budget spent without reaching the goal");
    return IterationResult::kIdle;
  }
  ++attempts_;
  ++counters_.iterations;
  const rtplan::Box& bounds = problem_.world->bounds();
  Vec2 sample = problem_.goal;
  if (!(rng_.uniform01() < params_.goalBias)) {
    // One draw per statement: a call's arguments are evaluated in an unspecified order (GCC
    // draws the second first, clang the first), and a trial must not depend on the compiler.
    const double x = rng_.uniform(bounds.min.x(), bounds.max.x());
    sample = Vec2(x, rng_.uniform(bounds.min.y(), bounds.max.y()));
  }
  const rtplan::NeighborIndex::Neighbor nearest = *index_->nearest(sample);
  ++counters_.neighborQueries;
  if (nearest.distance == 0.0) {
    return IterationResult::kWorked;
  }
  const Vec2& from = positions_[nearest.id];
  const double step = std::min(1.0, params_.range / nearest.distance);
  const Vec2 x = from + step * (sample - from);
  ++counters_.collisionChecks;
  if (!problem_.world->isSegmentFree(from, x, problem_.robotRadius)) {
    return IterationResult::kWorked;
  }
  index_->add(x);
  positions_.push_back(x);
  parents_.push_back(static_cast<std::int32_t>(nearest.id));
  if (x == problem_.goal) {  // reached by a goal-biased sample: done
    solve(rtplan::planner_kit::rootToNode(positions_, parents_, positions_.size() - 1));
  }
  return IterationResult::kWorked;
}

std::vector<std::string> PlainRrt::checkInvariants() const {
  // The generic checks of the snapshot: one root, valid parents, no cycles, costs that add up.
  return rtplan::checkTreeSnapshot(tree());
}

rtplan::TreeSnapshot PlainRrt::tree() const {
  rtplan::TreeSnapshot snapshot;
  snapshot.positions = positions_;
  snapshot.parents = parents_;
  snapshot.costs.assign(positions_.size(), 0.0);
  for (std::size_t i = 1; i < positions_.size(); ++i) {  // parents come before children
    const auto p = static_cast<std::size_t>(parents_[i]);
    snapshot.costs[i] = snapshot.costs[p] + (positions_[i] - positions_[p]).norm();
  }
  snapshot.root = 0;
  return snapshot;
}

}  // namespace example
