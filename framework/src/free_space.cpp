#include "rtplan/framework/free_space.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "rtplan/framework/errors.hpp"

namespace rtplan {

double estimateFreeMeasure(std::uint64_t trials, std::uint64_t successes, double area,
                           FreeMeasureEstimate method) {
  if (trials == 0) {
    return area;
  }
  const double p = static_cast<double>(successes) / static_cast<double>(trials);
  if (method == FreeMeasureEstimate::kPoint) {
    return p * area;
  }
  const double halfWidth = 1.96 * std::sqrt(p * (1.0 - p) / static_cast<double>(trials));
  return (p + halfWidth) * area;
}

double freeMeasureOf(const StaticWorld& world, std::uint64_t trials, std::uint64_t successes,
                     FreeMeasureEstimate method) {
  if (world.freeArea()) {
    return *world.freeArea();
  }
  return estimateFreeMeasure(trials, successes, world.bounds().area(), method);
}

double prmStarRadius(std::uint64_t n, double freeMeasure, double gammaS, RadiusLog log) {
  constexpr double kDimension = 2.0;
  const double count = std::max(2.0, static_cast<double>(n));
  const double logN = log == RadiusLog::kNatural ? std::log(count) : std::log10(count);
  const double constant = 2.0 * std::pow(1.0 + 1.0 / kDimension, 1.0 / kDimension);
  return gammaS * constant * std::pow(freeMeasure / kPi, 1.0 / kDimension) *
         std::pow(logN / count, 1.0 / kDimension);
}

}  // namespace rtplan
