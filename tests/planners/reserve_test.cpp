#include "rtplan/planner_kit/reserve.hpp"

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <sys/resource.h>

namespace rtplan {
namespace {

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_minflt;
}

/// The minor faults while `v` is filled with `value` up to `count` elements.
template <class T>
long faultsFilling(std::vector<T>& v, std::size_t count, const T& value) {
  const long before = minorFaults();
  while (v.size() < count) {
    v.push_back(value);
  }
  return minorFaults() - before;
}

/// Why a test of first-touch faults has nothing to measure (huge pages map the region at once).
std::string hugePages(long faults, long pages) {
  return "only " + std::to_string(faults) + " faults for " + std::to_string(pages) +
         " pages: the kernel maps this region in huge pages, nothing to measure";
}

TEST(ReserveTouched, KeepsTheContentsAndNeverReallocatesUpToTheReservedCount) {
  std::vector<std::uint32_t> v = {4, 8, 15};
  planner_kit::reserveTouched(v, 1000);
  EXPECT_EQ(v, (std::vector<std::uint32_t>{4, 8, 15}));
  ASSERT_GE(v.capacity(), 1000U);
  const std::uint32_t* data = v.data();
  while (v.size() < 1000) {
    v.push_back(static_cast<std::uint32_t>(v.size()));
  }
  EXPECT_EQ(v.data(), data);
  planner_kit::reserveTouched(v, 10);  // already larger: unchanged
  EXPECT_EQ(v.size(), 1000U);
  EXPECT_EQ(v[999], 999U);

  std::vector<std::vector<int>> lists(2, std::vector<int>{1});
  planner_kit::reserveTouched(lists, 50);
  ASSERT_EQ(lists.size(), 2U);
  EXPECT_EQ(lists[1], std::vector<int>{1});
}

TEST(ReserveTouched, FillingTheRoomMapsNoFreshPages) {
  // 8 MiB, 2048 pages: a plain reserve maps each page on its first write, inside whatever
  // iteration gets there. After reserveTouched nearly none is left to map (a few may be taken
  // back by the kernel meanwhile; the bound leaves room for that).
  constexpr std::size_t kCount = std::size_t{1} << 20;
  constexpr long kPages = static_cast<long>(kCount * sizeof(double) / 4096);
  std::vector<double> plain;
  plain.reserve(kCount);
  const long plainFaults = faultsFilling(plain, kCount, 1.0);
  if (plainFaults < kPages / 2) {
    GTEST_SKIP() << hugePages(plainFaults, kPages);
  }

  std::vector<double> touched;
  planner_kit::reserveTouched(touched, kCount);
  EXPECT_LT(faultsFilling(touched, kCount, 1.0), kPages / 20);
}

// A type whose default constructor writes nothing, as Eigen's fixed-size vectors: resizing a
// vector of them touches no page, so reserveTouched must write the pages itself.
struct Uninitialised {
  Uninitialised() {}  // NOLINT(modernize-use-equals-default): = default would zero-initialise
  explicit Uninitialised(double value) : x(value), y(value) {}
  double x;
  double y;
};

TEST(ReserveTouched, TouchesThePagesOfATypeThatItsConstructorLeavesUninitialised) {
  constexpr std::size_t kCount = std::size_t{1} << 19;
  constexpr long kPages = static_cast<long>(kCount * sizeof(Uninitialised) / 4096);
  std::vector<Uninitialised> plain;
  plain.reserve(kCount);
  plain.resize(kCount);  // maps (almost) nothing: the constructor writes nothing
  plain.clear();
  const long plainFaults = faultsFilling(plain, kCount, Uninitialised(1.0));
  if (plainFaults < kPages / 2) {
    GTEST_SKIP() << hugePages(plainFaults, kPages);
  }

  std::vector<Uninitialised> touched = {Uninitialised(3.0)};
  planner_kit::reserveTouched(touched, kCount);
  ASSERT_EQ(touched.size(), 1U);
  EXPECT_EQ(touched[0].x, 3.0);
  EXPECT_LT(faultsFilling(touched, kCount, Uninitialised(1.0)), kPages / 20);
}

}  // namespace
}  // namespace rtplan
