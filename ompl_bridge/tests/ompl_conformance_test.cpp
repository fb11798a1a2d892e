// rtplan's planner conformance suite on a few OMPL planners, by their declared capabilities.
#include <gtest/gtest.h>

#include "register.hpp"
#include "rtplan/conformance/planner_contract.hpp"

namespace rtplan::ompl_bridge {
namespace {

std::vector<conformance::PlannerCase> omplCases() {
  std::vector<conformance::PlannerCase> cases;
  // Non-optimizing, optimizing, batch of samples, and threaded (declared non-deterministic).
  for (const char* name : {"RRTConnect", "RRTstar", "FMT", "PRMstar"}) {
    conformance::PlannerCase c;
    c.label = std::string("ompl_") + name;
    c.entry = plannerEntry(std::string("ompl.") + name);
    c.capabilities = c.entry.capabilities;
    cases.push_back(c);
  }
  return cases;
}

RTPLAN_PLANNER_CONFORMANCE_TESTS(Ompl, omplCases());

}  // namespace
}  // namespace rtplan::ompl_bridge
