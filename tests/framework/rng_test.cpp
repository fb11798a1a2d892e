#include "rtplan/framework/rng.hpp"

#include <set>

#include <gtest/gtest.h>

namespace rtplan {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 100; ++i) {
    EXPECT_EQ(a.nextBits(), b.nextBits());
  }
}

TEST(Rng, MatchesTheStandardMersenneTwister) {
  // std::mt19937_64 is specified exactly: its 10000th output for the default seed is fixed by
  // the C++ standard ([rand.predef]). Our conversions build on these bits alone.
  Rng rng(5489U);
  std::uint64_t value = 0;
  for (int i = 0; i < 10000; ++i) {
    value = rng.nextBits();
  }
  EXPECT_EQ(value, 9981545732273789042ULL);
}

TEST(Rng, UniformStaysInRange) {
  Rng rng(1);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform(-2.0, 3.0);
    EXPECT_GE(u, -2.0);
    EXPECT_LT(u, 3.0);
  }
}

TEST(Rng, UniformIntCoversTheClosedRangeEvenly) {
  Rng rng(2);
  std::vector<int> counts(2000, 0);
  for (int i = 0; i < 200000; ++i) {
    const std::int64_t n = rng.uniformInt(0, 1999);
    ASSERT_GE(n, 0);
    ASSERT_LE(n, 1999);
    ++counts[static_cast<std::size_t>(n)];
  }
  for (int c : counts) {
    EXPECT_GT(c, 40);  // expectation 100; 40 is more than 6 standard deviations away
    EXPECT_LT(c, 160);
  }
}

TEST(Rng, DerivedStreamsDiffer) {
  std::set<std::uint64_t> seeds;
  for (std::uint64_t trial = 0; trial < 50; ++trial) {
    seeds.insert(deriveSeed(trial, "planner"));
    for (std::uint64_t i = 0; i < 4; ++i) {
      seeds.insert(deriveSeed(trial, "obstacle", i));
    }
  }
  EXPECT_EQ(seeds.size(), 50U * 5U);
  EXPECT_EQ(deriveSeed(7, "planner"), deriveSeed(7, "planner"));
}

}  // namespace
}  // namespace rtplan
