#pragma once

#include <cstdint>
#include <random>
#include <string_view>

namespace rtplan {

/// A seeded random stream. std::mt19937_64 is specified bit for bit by the standard, but the
/// standard distributions are not, so the conversions to numbers are our own: the same seed
/// gives the same numbers with any compiler and standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t nextBits() { return engine_(); }
  /// Uniform in [0, 1), 53 random bits.
  double uniform01();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Uniform integer in [lo, hi], without modulo bias.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi);
  /// Standard normal (Box-Muller on two uniform01() draws; one draw pair per call).
  double normal();

 private:
  std::mt19937_64 engine_;
};

/// Derives the seed of a named stream from a trial seed, e.g. deriveSeed(seed, "planner") or
/// deriveSeed(seed, "obstacle", 2). A stable FNV-1a hash of the name and splitmix64 mixing:
/// independent of the platform, and streams do not overlap for nearby trial seeds.
std::uint64_t deriveSeed(std::uint64_t trialSeed, std::string_view stream, std::uint64_t index = 0);

}  // namespace rtplan
