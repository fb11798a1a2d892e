// Micro-benchmarks of the static collision tests on the built-in worlds: the swept-disc
// segment test (one per FMT* edge, several per RRT* iteration) and the point test. Also on
// synthetic occupancy maps of 600 x 300 and 2000 x 2000 cells (rooms, doors, clutter and scan
// noise at 5 cm), merged into boxes as a map_server scenario is, through StaticWorld's grid
// index and through a linear scan of the same boxes for comparison.
//
// Segments have a fixed length, roughly an FMT* edge at the sample counts we run (about 2 m in
// the maze, 5 m in the mine); they are drawn from a fixed seed before the timing loop, with
// both ends inside the bounds, so that the out-of-bounds early exit does not flatter the time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench_main.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/occupancy_map.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {
namespace {

constexpr std::size_t kCaseCount = 4096;  // cycled through, so the timing loop draws nothing

struct Segment {
  Vec2 a;
  Vec2 b;
};

Vec2 uniformIn(const Box& box, Rng& rng) {
  const double x = rng.uniform(box.min.x(), box.max.x());  // named: x is drawn before y
  const double y = rng.uniform(box.min.y(), box.max.y());
  return {x, y};
}

std::vector<Segment> randomSegments(const Box& bounds, double length, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Segment> segments;
  segments.reserve(kCaseCount);
  while (segments.size() < kCaseCount) {
    const Vec2 a = uniformIn(bounds, rng);
    const double angle = rng.uniform(0.0, 2.0 * kPi);
    const Vec2 b = a + length * Vec2(std::cos(angle), std::sin(angle));
    if (bounds.contains(b)) {
      segments.push_back({a, b});
    }
  }
  return segments;
}

void segmentBench(benchmark::State& state, const Scenario& scenario, double length) {
  const StaticWorld& world = *scenario.world;
  const double radius = scenario.robot.radius;
  const std::vector<Segment> segments = randomSegments(world.bounds(), length, 1);
  std::size_t next = 0;
  std::uint64_t free = 0;
  for (auto _ : state) {
    const Segment& s = segments[next];
    const bool ok = world.isSegmentFree(s.a, s.b, radius);
    benchmark::DoNotOptimize(ok);
    free += ok ? 1U : 0U;
    next = (next + 1) % segments.size();
  }
  state.counters["free_fraction"] =
      benchmark::Counter(static_cast<double>(free), benchmark::Counter::kAvgIterations);
  state.counters["obstacles"] = static_cast<double>(world.boxes().size() + world.circles().size());
}

void discBench(benchmark::State& state, const Scenario& scenario) {
  const StaticWorld& world = *scenario.world;
  const double radius = scenario.robot.radius;
  Rng rng(2);
  std::vector<Vec2> points;
  points.reserve(kCaseCount);
  for (std::size_t i = 0; i < kCaseCount; ++i) {
    points.push_back(uniformIn(world.bounds(), rng));
  }
  std::size_t next = 0;
  std::uint64_t free = 0;
  for (auto _ : state) {
    const bool ok = world.isDiscFree(points[next], radius);
    benchmark::DoNotOptimize(ok);
    free += ok ? 1U : 0U;
    next = (next + 1) % points.size();
  }
  state.counters["free_fraction"] =
      benchmark::Counter(static_cast<double>(free), benchmark::Counter::kAvgIterations);
}

/// An office-like map: rooms of 6 m with 15 cm walls and 1 m doors, furniture blocks, and
/// 0.02 % isolated noise cells (what a lidar map has, and what makes many boxes).
environments::OccupancyGrid syntheticMap(int width, int height, std::uint64_t seed) {
  using environments::CellState;
  environments::OccupancyGrid grid;
  grid.width = width;
  grid.height = height;
  grid.resolution = 0.05;
  grid.cells.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height),
                    CellState::kFree);
  const auto set = [&](int c, int r, CellState s) {
    if (c >= 0 && r >= 0 && c < width && r < height) {
      grid.cells[static_cast<std::size_t>(r) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(c)] = s;
    }
  };
  constexpr int kRoom = 120;
  constexpr int kWall = 3;
  constexpr int kDoor = 20;
  for (int r = 0; r < height; ++r) {
    for (int c = 0; c < width; ++c) {
      const bool wallColumn = c % kRoom < kWall && (r % kRoom) / kDoor != 3;
      const bool wallRow = r % kRoom < kWall && (c % kRoom) / kDoor != 2;
      if (wallColumn || wallRow || c < kWall || r < kWall || c >= width - kWall ||
          r >= height - kWall) {
        set(c, r, CellState::kOccupied);
      }
    }
  }
  Rng rng(seed);
  const auto cells = static_cast<double>(width) * static_cast<double>(height);
  const auto blocks = static_cast<int>(cells / 4000.0);
  for (int i = 0; i < blocks; ++i) {
    const auto c0 = static_cast<int>(rng.uniformInt(0, width - 1));
    const auto r0 = static_cast<int>(rng.uniformInt(0, height - 1));
    const auto w = static_cast<int>(rng.uniformInt(4, 24));
    const auto h = static_cast<int>(rng.uniformInt(4, 16));
    for (int r = r0; r < r0 + h; ++r) {
      for (int c = c0; c < c0 + w; ++c) {
        set(c, r, CellState::kOccupied);
      }
    }
  }
  const auto noise = static_cast<int>(cells / 5000.0);
  for (int i = 0; i < noise; ++i) {
    // Row first: the order in which a call's arguments are evaluated is unspecified, and
    // GCC (which measured the numbers in docs/benchmarks.md) draws the last first.
    const auto row = static_cast<int>(rng.uniformInt(0, height - 1));
    set(static_cast<int>(rng.uniformInt(0, width - 1)), row, CellState::kOccupied);
  }
  return grid;
}

/// The same boxes without the index: the loop StaticWorld ran before it had one.
bool linearSegmentFree(const std::vector<Box>& boxes, const Vec2& a, const Vec2& b, double r) {
  const Vec2 lo = a.cwiseMin(b).array() - r;
  const Vec2 hi = a.cwiseMax(b).array() + r;
  for (const Box& box : boxes) {
    if (box.max.x() < lo.x() || box.min.x() > hi.x() || box.max.y() < lo.y() ||
        box.min.y() > hi.y()) {
      continue;
    }
    if (distanceSegmentToBox(a, b, box) <= r) {
      return false;
    }
  }
  return true;
}

void mapSegmentBench(benchmark::State& state, const StaticWorld& world, bool indexed) {
  constexpr double kRadius = 0.3;
  constexpr double kLength = 1.0;
  const std::vector<Segment> segments = randomSegments(world.bounds(), kLength, 1);
  std::size_t next = 0;
  std::uint64_t free = 0;
  for (auto _ : state) {
    const Segment& s = segments[next];
    const bool ok = indexed ? world.isSegmentFree(s.a, s.b, kRadius)
                            : linearSegmentFree(world.boxes(), s.a, s.b, kRadius);
    benchmark::DoNotOptimize(ok);
    free += ok ? 1U : 0U;
    next = (next + 1) % segments.size();
  }
  state.counters["free_fraction"] =
      benchmark::Counter(static_cast<double>(free), benchmark::Counter::kAvgIterations);
  state.counters["boxes"] = static_cast<double>(world.boxes().size());
}

void registerMapBenchmarks() {
  for (const auto& [width, height] : {std::pair{600, 300}, std::pair{2000, 2000}}) {
    const environments::OccupancyGrid grid = syntheticMap(width, height, 7);
    auto world = std::make_shared<const StaticWorld>(environments::gridExtent(grid),
                                                     environments::mergeObstacleCells(grid, true),
                                                     std::vector<Circle>{});
    for (const bool indexed : {true, false}) {
      benchmark::RegisterBenchmark(
          fmt::format("collision/segment/map={}x{}/{}", width, height,
                      indexed ? "grid_index" : "linear_scan")
              .c_str(),
          [world, indexed](benchmark::State& state) { mapSegmentBench(state, *world, indexed); });
    }
  }
}

void registerBenchmarks(const Registries& registries) {
  registerMapBenchmarks();
  const std::vector<std::pair<std::string, double>> cases{{"maze", 2.0}, {"mine", 5.0}};
  for (const auto& [name, length] : cases) {
    const Scenario scenario = environments::resolveScenario(registries.environments, name);
    const double segmentLength = length;  // structured bindings cannot be captured in C++17
    benchmark::RegisterBenchmark(
        fmt::format("collision/segment/env={}/length={}", name, length).c_str(),
        [scenario, segmentLength](benchmark::State& state) {
          segmentBench(state, scenario, segmentLength);
        });
    benchmark::RegisterBenchmark(
        fmt::format("collision/disc/env={}", name).c_str(),
        [scenario](benchmark::State& state) { discBench(state, scenario); });
  }
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  const rtplan::Registries registries = rtplan::makeBuiltinRegistries();
  rtplan::registerBenchmarks(registries);
  return rtplan::bench::runRegisteredBenchmarks(argc, argv);
}
