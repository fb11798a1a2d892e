#include "rtplan/framework/stats.hpp"

#include <gtest/gtest.h>

namespace rtplan {
namespace {

TEST(Stats, QuantileInterpolatesLikeNumpy) {
  const std::vector<double> v = {3, 1, 4, 1, 5, 9, 2, 6};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 9.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.5);    // numpy.quantile(v, 0.5)
  EXPECT_DOUBLE_EQ(quantile(v, 0.99), 8.79);  // numpy.quantile(v, 0.99)
  EXPECT_DOUBLE_EQ(quantile({}, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.99), 7.0);
}

}  // namespace
}  // namespace rtplan
