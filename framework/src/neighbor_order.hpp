#pragma once

#include <algorithm>
#include <vector>

#include "rtplan/framework/neighbor_index.hpp"

namespace rtplan::detail {

inline void sortByDistance(std::vector<NeighborIndex::Neighbor>& neighbors) {
  std::sort(neighbors.begin(), neighbors.end(), [](const auto& a, const auto& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
  });
}

inline void sortById(std::vector<NeighborIndex::Neighbor>& neighbors) {
  std::sort(neighbors.begin(), neighbors.end(),
            [](const auto& a, const auto& b) { return a.id < b.id; });
}

}  // namespace rtplan::detail
