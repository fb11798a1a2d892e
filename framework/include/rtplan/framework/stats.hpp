#pragma once

#include <vector>

namespace rtplan {

/// The q-quantile (0 <= q <= 1) by linear interpolation between order statistics (type 7,
/// as numpy's default); 0 for an empty sample. Takes a copy because it sorts.
double quantile(std::vector<double> values, double q);

}  // namespace rtplan
