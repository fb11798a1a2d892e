// Micro-benchmarks of the static collision tests on the built-in worlds: the swept-disc
// segment test (one per FMT* edge, several per RRT* iteration) and the point test.
//
// Segments have a fixed length, roughly an FMT* edge at the sample counts we run (about 2 m in
// the maze, 5 m in the mine); they are drawn from a fixed seed before the timing loop, with
// both ends inside the bounds, so that the out-of-bounds early exit does not flatter the time.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench_main.hpp"
#include "rtplan/builtin.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/scenario.hpp"
#include "rtplan/framework/world.hpp"

namespace rtplan {
namespace {

constexpr std::size_t kCaseCount = 4096;  // cycled through, so the timing loop draws nothing
constexpr double kPi = 3.14159265358979323846;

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

void registerBenchmarks(const Registries& registries) {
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
