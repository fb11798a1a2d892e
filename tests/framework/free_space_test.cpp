#include "rtplan/framework/free_space.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace rtplan {
namespace {

/// r_n as the authors' code computes it for a scene with acceptance rate p, n free samples
/// drawn in round(n / p) trials: the values tabulated in rt-fmt.md 3.2.
double codeRadius(std::uint64_t n, double p, double area, RadiusLog log) {
  const auto trials = static_cast<std::uint64_t>(std::llround(static_cast<double>(n) / p));
  const double mu = estimateFreeMeasure(trials, n, area, FreeMeasureEstimate::kWaldUpper);
  return prmStarRadius(n, mu, 1.1, log);
}

TEST(FreeSpace, RadiusMatchesTheReferenceTables) {
  // Maze: A = 900 m^2, p = 0.783; mine with a 1.5 m disc: A = 13774 m^2, p = 0.420.
  EXPECT_NEAR(codeRadius(500, 0.783, 900, RadiusLog::kLog10), 3.02, 0.015);
  EXPECT_NEAR(codeRadius(1500, 0.783, 900, RadiusLog::kLog10), 1.88, 0.015);
  EXPECT_NEAR(codeRadius(4500, 0.783, 900, RadiusLog::kLog10), 1.16, 0.015);
  EXPECT_NEAR(codeRadius(500, 0.420, 13774, RadiusLog::kLog10), 8.77, 0.05);
  EXPECT_NEAR(codeRadius(4500, 0.420, 13774, RadiusLog::kLog10), 3.33, 0.02);
  EXPECT_NEAR(codeRadius(500, 0.783, 900, RadiusLog::kNatural), 4.59, 0.02);
  EXPECT_NEAR(codeRadius(4500, 0.783, 900, RadiusLog::kNatural), 1.76, 0.015);
}

TEST(FreeSpace, LnRadiusIsSqrtLn10TimesTheLog10Radius) {
  const double ratio = prmStarRadius(2500, 700, 1.1, RadiusLog::kNatural) /
                       prmStarRadius(2500, 700, 1.1, RadiusLog::kLog10);
  EXPECT_NEAR(ratio, std::sqrt(std::log(10.0)), 1e-12);
}

TEST(FreeSpace, WaldUpperBoundExceedsThePointEstimate) {
  const double point = estimateFreeMeasure(1000, 783, 900, FreeMeasureEstimate::kPoint);
  const double upper = estimateFreeMeasure(1000, 783, 900, FreeMeasureEstimate::kWaldUpper);
  EXPECT_DOUBLE_EQ(point, 0.783 * 900);
  EXPECT_NEAR(upper - point, 1.96 * std::sqrt(0.783 * 0.217 / 1000) * 900, 1e-9);
  EXPECT_DOUBLE_EQ(estimateFreeMeasure(0, 0, 900, FreeMeasureEstimate::kPoint), 900);
}

}  // namespace
}  // namespace rtplan
