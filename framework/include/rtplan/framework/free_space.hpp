#pragma once

#include <cstdint>
#include <string_view>

#include "rtplan/framework/params.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {

/// How the measure of the free space, mu(X_free), is estimated from rejection sampling.
enum class FreeMeasureEstimate {
  kWaldUpper,  ///< authors' code: (p + 1.96 sqrt(p (1 - p) / trials)) * area (rt-fmt.md 3.3)
  kPoint,      ///< p * area
};

inline constexpr EnumTable<FreeMeasureEstimate, 2> kFreeMeasureEstimateNames{
    {{FreeMeasureEstimate::kWaldUpper, "wald_upper"}, {FreeMeasureEstimate::kPoint, "point"}}};

/// mu(X_free) from `successes` accepted out of `trials` samples drawn in a region of `area`.
double estimateFreeMeasure(std::uint64_t trials, std::uint64_t successes, double area,
                           FreeMeasureEstimate method);

/// mu(X_free) for a planner that drew `successes` free samples in `trials` over the world's
/// bounds: the world's known free area when it has one (an occupancy map's free cells inside
/// the bounds, docs/ros-maps.md), otherwise estimateFreeMeasure over the bounds' area.
double freeMeasureOf(const StaticWorld& world, std::uint64_t trials, std::uint64_t successes,
                     FreeMeasureEstimate method);

enum class RadiusLog { kNatural, kLog10 };
inline constexpr EnumTable<RadiusLog, 2> kRadiusLogNames{
    {{RadiusLog::kNatural, "ln"}, {RadiusLog::kLog10, "log10"}}};

/// The RT-FMT paper's eq. (1) in 2-D with the PRM* constant:
///   r_n = gamma_s * 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d) (log(n) / n)^(1/d), d = 2.
double prmStarRadius(std::uint64_t n, double freeMeasure, double gammaS, RadiusLog log);

}  // namespace rtplan
