#include "rtplan/framework/planner.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rtplan {

std::vector<std::string> checkTreeSnapshot(const TreeSnapshot& tree, double tolerance,
                                           std::size_t maxMessages) {
  std::vector<std::string> errors;
  const auto report = [&](std::string message) {
    if (errors.size() < maxMessages) {
      errors.push_back(std::move(message));
    }
  };
  const std::size_t n = tree.positions.size();
  if (tree.parents.size() != n || tree.costs.size() != n) {
    report(fmt::format("tree snapshot: {} positions, {} parents, {} costs", n, tree.parents.size(),
                       tree.costs.size()));
    return errors;
  }
  if (n == 0) {
    return errors;
  }
  if (tree.root < 0 || static_cast<std::size_t>(tree.root) >= n) {
    report(fmt::format("tree snapshot: root {} is not a node", tree.root));
    return errors;
  }
  const auto root = static_cast<std::size_t>(tree.root);
  if (tree.parents[root] != TreeSnapshot::kNoParent) {
    report(fmt::format("tree snapshot: the root {} has parent {}", root, tree.parents[root]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t parent = tree.parents[i];
    if (i == root) {
      continue;
    }
    if (parent < 0 || static_cast<std::size_t>(parent) >= n) {
      report(fmt::format("tree snapshot: node {} has no valid parent ({})", i, parent));
      continue;
    }
    const double cost = tree.costs[i];
    const double parentCost = tree.costs[static_cast<std::size_t>(parent)];
    if (std::isnan(cost)) {
      report(fmt::format("tree snapshot: node {} has a NaN cost", i));
    } else if (std::isfinite(cost)) {
      const double edge =
          (tree.positions[i] - tree.positions[static_cast<std::size_t>(parent)]).norm();
      const double expected = parentCost + edge;
      if (!(std::abs(cost - expected) <= tolerance * (1.0 + std::abs(expected)))) {
        report(fmt::format("tree snapshot: node {} costs {} but its parent {} costs {} + edge {}",
                           i, cost, parent, parentCost, edge));
      }
    }
  }
  // No cycles: every node reaches the root within n parent steps.
  std::vector<std::uint8_t> state(n, 0);  // 0 unknown, 1 on the current walk, 2 reaches root
  state[root] = 2;
  std::vector<std::size_t> walk;
  for (std::size_t start = 0; start < n; ++start) {
    walk.clear();
    std::size_t x = start;
    while (state[x] == 0) {
      state[x] = 1;
      walk.push_back(x);
      const std::int32_t parent = tree.parents[x];
      if (parent < 0 || static_cast<std::size_t>(parent) >= n) {
        break;
      }
      x = static_cast<std::size_t>(parent);
    }
    if (state[x] == 1 && !walk.empty() && tree.parents[walk.back()] >= 0) {
      report(fmt::format("tree snapshot: node {} is on a parent cycle", x));
    }
    for (std::size_t y : walk) {
      state[y] = 2;
    }
  }
  return errors;
}

}  // namespace rtplan
