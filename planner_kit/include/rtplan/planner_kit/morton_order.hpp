#pragma once

// Points in Morton (Z-curve) order: nearby points get nearby positions in the order, so that
// per-node arrays indexed in that order keep a neighbourhood in few cache lines.

#include <algorithm>
#include <cstdint>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan::planner_kit {

/// The bits of v spread to the even positions of a 32-bit word.
inline std::uint32_t spreadBits16(std::uint32_t v) {
  v &= 0xFFFFU;
  v = (v | (v << 8U)) & 0x00FF00FFU;
  v = (v | (v << 4U)) & 0x0F0F0F0FU;
  v = (v | (v << 2U)) & 0x33333333U;
  v = (v | (v << 1U)) & 0x55555555U;
  return v;
}

/// Sorts `order` (indices into points) by the Morton code of each point on a 2^16 x 2^16 grid
/// over the points' bounding box; equal codes keep their relative order (a stable sort).
inline void sortAlongMortonCurve(const std::vector<Vec2>& points,
                                 std::vector<std::uint32_t>& order) {
  if (order.size() < 2) {
    return;
  }
  Vec2 lo = points[order.front()];
  Vec2 hi = lo;
  for (const std::uint32_t i : order) {
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  const Vec2 extent = (hi - lo).cwiseMax(Vec2(1e-12, 1e-12));
  const auto quantise = [](double t) {
    return static_cast<std::uint32_t>(std::clamp(t, 0.0, 1.0) * 65535.0);
  };
  std::vector<std::uint32_t> code(points.size(), 0);
  for (const std::uint32_t i : order) {
    const Vec2 t = (points[i] - lo).cwiseQuotient(extent);
    code[i] = spreadBits16(quantise(t.x())) | (spreadBits16(quantise(t.y())) << 1U);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return code[a] < code[b]; });
}

}  // namespace rtplan::planner_kit
