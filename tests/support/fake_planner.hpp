#pragma once

// The common part of the scheduler tests' planner doubles: no tree, no invariants to break,
// and a plan that the double fills in generatePath(). A double counts down scripted work with
// work(), which counts the iteration and says kIdle once none is left.

#include <cstdint>
#include <string>
#include <vector>

#include "rtplan/framework/planner.hpp"

namespace rtplan::testing {

class FakePlanner : public Planner {
 public:
  const Plan& currentPlan() const override { return plan_; }
  void handOverRoot(const Vec2& /*robot*/) override {}
  std::vector<std::string> checkInvariants() const override { return {}; }
  TreeSnapshot tree() const override { return {}; }
  std::size_t treeSize() const override { return 1; }
  PlannerCounters counters() const override { return counters_; }

 protected:
  /// One iteration of scripted work: `left` counts down to 0, then the planner is idle.
  IterationResult work(std::int64_t& left) {
    ++counters_.iterations;
    if (left == 0) {
      return IterationResult::kIdle;
    }
    --left;
    return IterationResult::kWorked;
  }

  PlannerCounters counters_;
  Plan plan_;
};

}  // namespace rtplan::testing
