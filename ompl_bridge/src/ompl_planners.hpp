#pragma once

// The table of OMPL 1.5 geometric planners the bridge offers (as `ompl.<Name>`), with what
// each one needs from the harness and what it can promise, and the planners it does not
// offer with the reason (docs/ompl.md has the same table).

#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

namespace rtplan::ompl_bridge {

struct OmplPlannerSpec {
  std::string name;  ///< OMPL's class name; the registry name is "ompl." + name
  std::string summary;
  /// Allocates the planner and gives its own ompl::RNG (where OMPL lets a subclass reach
  /// it) the local seed `seed`.
  ompl::base::PlannerPtr (*allocate)(const ompl::base::SpaceInformationPtr& si,
                                     std::uint32_t seed) = nullptr;
  /// FMT* and BFMT*: a batch of `num_samples` samples (the trial's sample budget), and the
  /// planner runs to its own end; the others get the sample budget as iterations.
  bool sampleBatch = false;
  /// It runs a thread of its own during solve() (PRM's solution checker): the work of that
  /// thread is not in the thread-CPU time, and its timing decides the result.
  bool threaded = false;
  /// The same seed gives the same record, also with other trials running in the process
  /// (ompl_bridge/tests/ompl_determinism_test.cpp checks every planner that declares it).
  bool deterministic = true;
};

/// The planners offered, in alphabetical order.
const std::vector<OmplPlannerSpec>& omplPlannerSpecs();

struct UnusedOmplPlanner {
  std::string name;
  std::string reason;
};
/// OMPL 1.5 geometric planners that are not offered, and why.
const std::vector<UnusedOmplPlanner>& unusedOmplPlanners();

}  // namespace rtplan::ompl_bridge
