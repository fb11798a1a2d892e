// Micro-benchmarks of the neighbour index: the radius query every FMT-family iteration makes,
// on the nanoflann kd-tree and (for contrast) the brute-force oracle, plus incremental add().
//
// The points are uniform in a square of side sqrt(n), i.e. one point per m^2, so the radius
// r = sqrt(20 / pi) gives 20 neighbours in expectation for any n. Queries are drawn at least r
// from the border so that the whole disc lies inside the square and the expectation holds.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include "bench_main.hpp"
#include "rtplan/framework/neighbor_index.hpp"
#include "rtplan/framework/rng.hpp"

namespace rtplan {
namespace {

constexpr double kMeanNeighbors = 20.0;
constexpr std::size_t kQueryCount = 4096;  // cycled through, so the timing loop draws nothing

double queryRadius() { return std::sqrt(kMeanNeighbors / kPi); }

double squareSide(std::size_t n) { return std::sqrt(static_cast<double>(n)); }

std::vector<Vec2> uniformPoints(std::size_t n, double lo, double hi, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Vec2> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = rng.uniform(lo, hi);  // named, so the draw order is fixed (x before y)
    const double y = rng.uniform(lo, hi);
    points.emplace_back(x, y);
  }
  return points;
}

/// The n data points; cached because Google Benchmark calls each benchmark function several
/// times while it sizes the iteration count, and 100k points are not free to draw.
const std::vector<Vec2>& dataPoints(std::size_t n) {
  static std::map<std::size_t, std::vector<Vec2>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    it = cache.emplace(n, uniformPoints(n, 0.0, squareSide(n), 1)).first;
  }
  return it->second;
}

const std::vector<Vec2>& queryPoints(std::size_t n) {
  static std::map<std::size_t, std::vector<Vec2>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    const double r = queryRadius();
    it = cache.emplace(n, uniformPoints(kQueryCount, r, squareSide(n) - r, 2)).first;
  }
  return it->second;
}

using IndexFactory = std::unique_ptr<NeighborIndex> (*)();

/// The timing loop of the radius-query cases: the query points of n cycled through, with the
/// mean result size as the counter "neighbors".
void timeRadiusQueries(benchmark::State& state, const NeighborIndex& index, std::size_t n) {
  const std::vector<Vec2>& queries = queryPoints(n);
  const double radius = queryRadius();
  std::vector<NeighborIndex::Neighbor> found;
  std::size_t next = 0;
  std::uint64_t neighbors = 0;
  for (auto _ : state) {
    index.withinRadius(queries[next], radius, found);
    benchmark::DoNotOptimize(found.data());
    neighbors += found.size();
    next = (next + 1) % queries.size();
  }
  state.counters["neighbors"] =
      benchmark::Counter(static_cast<double>(neighbors), benchmark::Counter::kAvgIterations);
}

void withinRadiusBench(benchmark::State& state, IndexFactory factory, std::size_t n) {
  const std::unique_ptr<NeighborIndex> index = factory();
  index->build(dataPoints(n));
  timeRadiusQueries(state, *index, n);
  state.counters["points"] = static_cast<double>(n);
}

void buildBench(benchmark::State& state, std::size_t n) {
  const std::vector<Vec2>& points = dataPoints(n);
  const std::unique_ptr<NeighborIndex> index = makeKdTreeIndex();
  for (auto _ : state) {
    index->build(points);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

/// Cost of growing an index by add() alone, from empty to n points (what RRT* does): the
/// average over all n adds, so it includes the dynamic tree's periodic rebuilds.
void addBench(benchmark::State& state, std::size_t n) {
  const std::vector<Vec2>& points = dataPoints(n);
  for (auto _ : state) {
    state.PauseTiming();
    std::unique_ptr<NeighborIndex> index = makeKdTreeIndex();
    state.ResumeTiming();
    for (const Vec2& p : points) {
      benchmark::DoNotOptimize(index->add(p));
    }
    state.PauseTiming();
    index.reset();  // the destructor is not part of add()'s cost
    state.ResumeTiming();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
  // A rate over the adds, inverted: seconds per add (the console prints e.g. "80ns").
  state.counters["time_per_add"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(n),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

/// A radius query on an index grown by add() alone: the dynamic tree's query cost, which
/// merges several sub-trees, against the batch-built static tree above.
void withinRadiusAfterAddBench(benchmark::State& state, std::size_t n) {
  const std::unique_ptr<NeighborIndex> index = makeKdTreeIndex();
  for (const Vec2& p : dataPoints(n)) {
    index->add(p);
  }
  timeRadiusQueries(state, *index, n);
}

void registerBenchmarks() {
  for (const std::size_t n : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}}) {
    benchmark::RegisterBenchmark(
        fmt::format("neighbor_index/kd_tree/within_radius/n={}", n).c_str(),
        [n](benchmark::State& state) { withinRadiusBench(state, makeKdTreeIndex, n); });
  }
  for (const std::size_t n : {std::size_t{1000}, std::size_t{10000}}) {
    benchmark::RegisterBenchmark(
        fmt::format("neighbor_index/brute_force/within_radius/n={}", n).c_str(),
        [n](benchmark::State& state) { withinRadiusBench(state, makeBruteForceIndex, n); });
  }
  for (const std::size_t n : {std::size_t{1000}, std::size_t{10000}, std::size_t{100000}}) {
    benchmark::RegisterBenchmark(fmt::format("neighbor_index/kd_tree/build/n={}", n).c_str(),
                                 [n](benchmark::State& state) { buildBench(state, n); })
        ->Unit(benchmark::kMicrosecond);
  }
  for (const std::size_t n : {std::size_t{1000}, std::size_t{10000}}) {
    benchmark::RegisterBenchmark(fmt::format("neighbor_index/kd_tree/add/n={}", n).c_str(),
                                 [n](benchmark::State& state) { addBench(state, n); })
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(
        fmt::format("neighbor_index/kd_tree/within_radius_after_add/n={}", n).c_str(),
        [n](benchmark::State& state) { withinRadiusAfterAddBench(state, n); });
  }
}

}  // namespace
}  // namespace rtplan

int main(int argc, char** argv) {
  rtplan::registerBenchmarks();
  return rtplan::bench::runRegisteredBenchmarks(argc, argv);
}
