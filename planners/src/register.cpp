#include "rtplan/planners/register.hpp"

#include "fmt_star/fmt_star.hpp"
#include "rrt_star/rrt_star.hpp"
#include "rt_fmt/rt_fmt.hpp"
#include "rt_rrt_star/rt_rrt_star.hpp"

namespace rtplan::planners {

void registerAll(PlannerRegistry& registry) {
  registry.add(FmtStar::entry());
  registry.add(RrtStar::entry());
  registry.add(RtFmt::entry());
  registry.add(RtRrtStar::entry());
}

}  // namespace rtplan::planners
