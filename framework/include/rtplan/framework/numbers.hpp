#pragma once

// Numeric constants with one definition for every translation unit (C++17 has no
// std::numbers).
#include <limits>

namespace rtplan {

/// π.
inline constexpr double kPi = 3.14159265358979323846;
/// +∞: the cost of a node that cannot be reached.
inline constexpr double kInf = std::numeric_limits<double>::infinity();
/// A quiet NaN: the value of a statistic that a sample does not define.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace rtplan
