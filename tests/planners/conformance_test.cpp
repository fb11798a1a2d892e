// The planner contract (rtplan::conformance) for every built-in planner with its defaults,
// plus the paper presets of the real-time planners, RT-FMT's safe preset and its density
// cap. A newly registered planner gets these tests without any change here.
#include "rtplan/conformance/planner_contract.hpp"
#include "test_support.hpp"

namespace rtplan {
namespace {

std::vector<conformance::PlannerCase> builtinCases() {
  std::vector<conformance::PlannerCase> cases = conformance::casesFor(testing::builtins().planners);
  const PlannerRegistry& planners = testing::builtins().planners;
  cases.push_back(conformance::withParams(planners.get("rt_rrt_star"), "rt_rrt_star_paper",
                                          {{"preset", "paper"}}));
  // The paper's eq. (4) local path, argmin over the tree of c(x) + ||x - x_g||, is minimised
  // by the root itself (c(x) >= ||x - x_root||): this preset waits for the global path.
  conformance::PlannerCase rtFmtPaper =
      conformance::withParams(planners.get("rt_fmt"), "rt_fmt_paper", {{"preset", "paper"}});
  rtFmtPaper.capabilities.movesBeforeGlobalPath = false;
  cases.push_back(rtFmtPaper);
  // Our safe real-time planner (docs/rt-fmt.md, "Safe preset").
  cases.push_back(
      conformance::withParams(planners.get("rt_fmt"), "rt_fmt_safe", {{"preset", "safe"}}));
  // RT-FMT with its density cap (docs/rt-fmt.md, "The density cap"). It declares no bound on
  // the work per iteration either: the contract's check runs 500 and 4500 samples, below the
  // density where the cap binds (it keeps 3870 of 4500), and reads 289 and 1265 node updates.
  cases.push_back(conformance::withParams(planners.get("rt_fmt"), "rt_fmt_density_cap",
                                          {{"density_cap", "5"}}));
  return cases;
}

RTPLAN_PLANNER_CONFORMANCE_TESTS(Builtins, builtinCases());

}  // namespace
}  // namespace rtplan
