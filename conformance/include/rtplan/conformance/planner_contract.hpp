#pragma once

// The planner conformance suite, reusable by any planner in this tree or out of it. One
// macro instantiates the contract tests for a list of cases; the checks adapt to the
// capabilities each planner declares (PlannerEntry::capabilities):
//
//   #include "rtplan/conformance/planner_contract.hpp"
//   RTPLAN_PLANNER_CONFORMANCE_TESTS(MyPlanners,
//       rtplan::conformance::casesFor({my::Planner::entry()}));
//
// Link the test with rtplan::conformance (it brings GoogleTest; link GTest::gtest_main too,
// or write your own main). docs/adding-a-planner.md lists what each test checks.

#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/params.hpp"
#include "rtplan/framework/registry.hpp"

namespace rtplan::conformance {

/// One planner configuration under test.
struct PlannerCase {
  std::string label;  ///< part of the test name: letters, digits and '_'
  PlannerEntry entry;
  ParamOverrides params;
  /// What the tests expect: the entry's declaration, or less where a configuration (a
  /// preset) gives something up; say why where you narrow it.
  PlannerCapabilities capabilities;
};

/// One case per entry, with its default parameters, labelled by the entry's name.
std::vector<PlannerCase> casesFor(const std::vector<PlannerEntry>& entries);
/// One case per planner of a registry.
std::vector<PlannerCase> casesFor(const PlannerRegistry& registry);
/// A further case of `entry` with `params` (e.g. another preset), labelled `label`, expected
/// to have the entry's capabilities.
PlannerCase withParams(const PlannerEntry& entry, std::string label, ParamOverrides params);

/// How GoogleTest prints a case: its label.
void PrintTo(const PlannerCase& c, std::ostream* out);

/// The test fixture; instantiate it with RTPLAN_PLANNER_CONFORMANCE_TESTS.
class PlannerContract : public ::testing::TestWithParam<PlannerCase> {};

/// The test-name suffix of a case (its label).
std::string caseName(const ::testing::TestParamInfo<PlannerCase>& info);

}  // namespace rtplan::conformance

/// Instantiates every contract test for `cases` (a std::vector<PlannerCase> expression), at
/// namespace scope of one test source.
#define RTPLAN_PLANNER_CONFORMANCE_TESTS(instantiation, cases)                         \
  using ::rtplan::conformance::PlannerContract;                                        \
  INSTANTIATE_TEST_SUITE_P(instantiation, PlannerContract, ::testing::ValuesIn(cases), \
                           ::rtplan::conformance::caseName)
