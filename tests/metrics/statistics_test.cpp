#include "rtplan/metrics/statistics.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "rtplan/framework/rng.hpp"

namespace rtplan::metrics {
namespace {

// Reference values from the closed form (p + z^2/2n ± z sqrt(p(1-p)/n + z^2/4n^2)) /
// (1 + z^2/n), as tabulated e.g. by Newcombe (1998), to three decimals.
TEST(Wilson, MatchesKnownIntervals) {
  const Interval eight = wilson(8, 10);
  EXPECT_NEAR(eight.lo, 0.490, 5e-4);
  EXPECT_NEAR(eight.hi, 0.943, 5e-4);

  const Interval none = wilson(0, 10);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.278, 5e-4);

  const Interval all = wilson(10, 10);
  EXPECT_NEAR(all.lo, 0.722, 5e-4);
  EXPECT_EQ(all.hi, 1.0);

  const Interval most = wilson(47, 50);
  EXPECT_NEAR(most.lo, 0.838, 5e-4);
  EXPECT_NEAR(most.hi, 0.979, 5e-4);
}

TEST(Wilson, EmptyIsUninformativeAndBadInputThrows) {
  const Interval empty = wilson(0, 0);
  EXPECT_EQ(empty.lo, 0.0);
  EXPECT_EQ(empty.hi, 1.0);
  EXPECT_THROW(wilson(3, 2), std::invalid_argument);
}

TEST(Summarize, DescriptiveStatistics) {
  // Mean 5, squared deviations 9+1+1+1+0+0+4+16 = 32, sample sd sqrt(32/7), median (4+5)/2.
  const Summary s = summarize({2, 4, 4, 4, 5, 5, 7, 9}, 1);
  EXPECT_EQ(s.n, 8U);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_DOUBLE_EQ(s.median, 4.5);
  EXPECT_LE(s.bootstrap95.lo, s.mean);
  EXPECT_GE(s.bootstrap95.hi, s.mean);
  // A bootstrap mean is a mean of sample values: it cannot leave [min, max].
  EXPECT_GE(s.bootstrap95.lo, 2.0);
  EXPECT_LE(s.bootstrap95.hi, 9.0);
}

TEST(Summarize, SmallSamples) {
  const Summary one = summarize({3.5}, 7);
  EXPECT_EQ(one.n, 1U);
  EXPECT_DOUBLE_EQ(one.mean, 3.5);
  EXPECT_DOUBLE_EQ(one.median, 3.5);
  EXPECT_EQ(one.sd, 0.0);
  EXPECT_DOUBLE_EQ(one.bootstrap95.lo, 3.5);
  EXPECT_DOUBLE_EQ(one.bootstrap95.hi, 3.5);

  // The same value 50 times: exactly that value, no spread, a zero-width interval (a sum
  // and a division would leave 2.82 an ulp off and the sd at about 1e-15).
  const Summary same = summarize(std::vector<double>(50, 2.82), 7);
  EXPECT_EQ(same.n, 50U);
  EXPECT_EQ(same.mean, 2.82);
  EXPECT_EQ(same.median, 2.82);
  EXPECT_EQ(same.sd, 0.0);
  EXPECT_EQ(same.bootstrap95.lo, 2.82);
  EXPECT_EQ(same.bootstrap95.hi, 2.82);

  const Summary none = summarize({}, 7);
  EXPECT_EQ(none.n, 0U);
  EXPECT_TRUE(std::isnan(none.mean));
  EXPECT_TRUE(std::isnan(none.bootstrap95.lo));
  EXPECT_EQ(none.sd, 0.0);

  EXPECT_THROW(summarize({1.0, 2.0}, 1, 0), std::invalid_argument);
}

TEST(Summarize, BootstrapIsDeterministicAndCoversTheTrueMean) {
  // 200 draws from U(0, 10): true mean 5, sd 10/sqrt(12), so the 95 % interval of the mean
  // should be about ±1.96 * 2.887 / sqrt(200) = ±0.40 wide around the sample mean.
  Rng rng(2024);
  std::vector<double> values(200);
  for (double& v : values) {
    v = rng.uniform(0.0, 10.0);
  }
  const Summary a = summarize(values, 99);
  const Summary b = summarize(values, 99);
  EXPECT_EQ(a.bootstrap95.lo, b.bootstrap95.lo);
  EXPECT_EQ(a.bootstrap95.hi, b.bootstrap95.hi);
  EXPECT_LT(a.bootstrap95.lo, 5.0);
  EXPECT_GT(a.bootstrap95.hi, 5.0);
  const double halfWidth = 0.5 * (a.bootstrap95.hi - a.bootstrap95.lo);
  EXPECT_NEAR(halfWidth, 1.96 * a.sd / std::sqrt(200.0), 0.08);

  const Summary other = summarize(values, 100);
  EXPECT_NE(a.bootstrap95.lo, other.bootstrap95.lo);
}

TEST(RatioOfMeansBootstrap, ProportionalPairsGiveTheRatioExactly) {
  // a = 1.05 b in every pair: every resample's ratio is 1.05, however the seeds differ.
  std::vector<double> b{58.0, 61.5, 57.2, 60.3, 59.9, 58.8};
  std::vector<double> a;
  for (const double x : b) {
    a.push_back(1.05 * x);
  }
  const Interval r = ratioOfMeansBootstrap95(a, b, 7);
  EXPECT_NEAR(r.lo, 1.05, 1e-12);
  EXPECT_NEAR(r.hi, 1.05, 1e-12);
}

TEST(RatioOfMeansBootstrap, PairingNarrowsTheIntervalAndTheSeedReproducesIt) {
  // Each pair shares a large per-seed term (the route's length) and differs by a small noisy
  // excess of about 5 %: resampled as pairs, the interval of the ratio is far narrower than
  // what the two means' own intervals would allow.
  Rng rng(11);
  std::vector<double> a;
  std::vector<double> b;
  for (int i = 0; i < 400; ++i) {
    const double route = rng.uniform(50.0, 70.0);
    b.push_back(route);
    a.push_back(route * 1.05 + rng.uniform(-1.0, 1.0));
  }
  const Interval r = ratioOfMeansBootstrap95(a, b, 3);
  const Interval again = ratioOfMeansBootstrap95(a, b, 3);
  EXPECT_EQ(r.lo, again.lo);
  EXPECT_EQ(r.hi, again.hi);
  double sumA = 0.0;
  double sumB = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sumA += a[i];
    sumB += b[i];
  }
  EXPECT_LT(r.lo, sumA / sumB);
  EXPECT_GT(r.hi, sumA / sumB);
  EXPECT_LT(r.hi - r.lo, 0.005);  // ±0.2 %; the means' intervals are each about ±1 %
  const Summary sa = summarize(a, 3);
  const Summary sb = summarize(b, 4);
  EXPECT_GT(sa.bootstrap95.hi / sb.bootstrap95.lo - sa.bootstrap95.lo / sb.bootstrap95.hi,
            5.0 * (r.hi - r.lo));
}

TEST(RatioOfMeansBootstrap, EmptyIsNaNAndBadInputThrows) {
  const Interval empty = ratioOfMeansBootstrap95({}, {}, 1);
  EXPECT_TRUE(std::isnan(empty.lo));
  EXPECT_TRUE(std::isnan(empty.hi));
  EXPECT_THROW(ratioOfMeansBootstrap95({1.0, 2.0}, {1.0}, 1), std::invalid_argument);
  EXPECT_THROW(ratioOfMeansBootstrap95({1.0}, {1.0}, 1, 0), std::invalid_argument);
}

// Wikipedia's worked example ("Wilcoxon signed-rank test", 10 pairs, after - before):
//   d = 15, -7, 5, 20, 0, -9, 17, -12, 5, -10.  The zero is dropped: n = 9.
//   |d| sorted: 5 5 7 9 10 12 15 17 20 -> ranks 1.5 1.5 3 4 5 6 7 8 9 (one tie of two).
//   W+ = 1.5 + 1.5 + 7 + 8 + 9 = 27, W- = 3 + 4 + 5 + 6 = 18, T = 18.
//   E[W+] = 9*10/4 = 22.5;  Var = 9*10*19/24 - (2^3 - 2)/48 = 71.25 - 0.125 = 71.125.
//   z = (27 - 22.5 - 0.5) / sqrt(71.125) = 0.47430;  p = erfc(z / sqrt 2) = 0.63529.
//   r = z / 3 = 0.15810;  rank-biserial = 9 / 45 = 0.2;  median of all ten d = (0 + 5)/2.
TEST(Wilcoxon, WikipediaExampleWithZeroAndTie) {
  const std::vector<double> after = {125, 115, 130, 140, 140, 115, 140, 125, 140, 135};
  const std::vector<double> before = {110, 122, 125, 120, 140, 124, 123, 137, 135, 145};
  const WilcoxonResult r = wilcoxonSignedRank(after, before);
  EXPECT_EQ(r.nPairs, 9U);
  EXPECT_DOUBLE_EQ(r.wPlus, 27.0);
  EXPECT_DOUBLE_EQ(r.wMinus, 18.0);
  EXPECT_DOUBLE_EQ(r.statistic, 18.0);
  EXPECT_NEAR(r.z, 0.474295, 1e-5);
  EXPECT_NEAR(r.p, 0.635289, 1e-5);
  EXPECT_NEAR(r.effectR, 0.158098, 1e-5);
  EXPECT_DOUBLE_EQ(r.rankBiserial, 0.2);
  EXPECT_DOUBLE_EQ(r.medianDifference, 2.5);
}

// Hollander & Wolfe (1973, p. 29), the depression-scale data of R's ?wilcox.test:
//   d = x - y = 0.952, -0.147, 1.022, 0.43, 0.62, 0.59, 0.49, -0.08, 0.01 (no ties, no zeros).
//   Ranks of |d|: 0.01 -> 1 (+), 0.08 -> 2 (-), 0.147 -> 3 (-), then 4..9 all positive.
//   W+ = 1 + 4+5+6+7+8+9 = 40 (R's V = 40), W- = 5.
//   z = (40 - 22.5 - 0.5) / sqrt(9*10*19/24 = 71.25) = 2.01399; two-sided p = 0.044011
//   (R: wilcox.test(x, y, paired = TRUE, exact = FALSE) gives V = 40, p-value = 0.04401).
TEST(Wilcoxon, HollanderWolfeExample) {
  const std::vector<double> x = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
  const std::vector<double> y = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
  const WilcoxonResult r = wilcoxonSignedRank(x, y);
  EXPECT_EQ(r.nPairs, 9U);
  EXPECT_DOUBLE_EQ(r.wPlus, 40.0);
  EXPECT_DOUBLE_EQ(r.wMinus, 5.0);
  EXPECT_DOUBLE_EQ(r.statistic, 5.0);
  EXPECT_NEAR(r.z, 2.013986, 1e-5);
  EXPECT_NEAR(r.p, 0.044011, 1e-5);
  EXPECT_NEAR(r.rankBiserial, 35.0 / 45.0, 1e-12);

  // Swapping the samples mirrors everything but p.
  const WilcoxonResult swapped = wilcoxonSignedRank(y, x);
  EXPECT_DOUBLE_EQ(swapped.wPlus, 5.0);
  EXPECT_NEAR(swapped.z, -r.z, 1e-12);
  EXPECT_NEAR(swapped.p, r.p, 1e-12);
  EXPECT_NEAR(swapped.rankBiserial, -r.rankBiserial, 1e-12);
}

TEST(Wilcoxon, SymmetricDifferencesGiveNoEvidence) {
  // d = -3 -2 -1 1 2 3: W+ = W- = 10.5 = E[W+]; the continuity correction stops at zero.
  const WilcoxonResult r = wilcoxonSignedRank({0, 0, 0, 2, 4, 6}, {3, 2, 1, 1, 2, 3});
  EXPECT_EQ(r.nPairs, 6U);
  EXPECT_DOUBLE_EQ(r.wPlus, 10.5);
  EXPECT_DOUBLE_EQ(r.wMinus, 10.5);
  EXPECT_EQ(r.z, 0.0);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.rankBiserial, 0.0);
  EXPECT_DOUBLE_EQ(r.medianDifference, 0.0);
}

TEST(Wilcoxon, AllEqualPairsHaveNothingToRank) {
  const WilcoxonResult r = wilcoxonSignedRank({1, 2, 3}, {1, 2, 3});
  EXPECT_EQ(r.nPairs, 0U);
  EXPECT_EQ(r.wPlus, 0.0);
  EXPECT_EQ(r.z, 0.0);
  EXPECT_EQ(r.p, 1.0);
  EXPECT_EQ(r.effectR, 0.0);
  EXPECT_EQ(r.medianDifference, 0.0);

  EXPECT_TRUE(std::isnan(wilcoxonSignedRank({}, {}).medianDifference));
  EXPECT_THROW(wilcoxonSignedRank({1.0}, {1.0, 2.0}), std::invalid_argument);
}

TEST(Wilcoxon, ConstantShiftIsOneTieGroup) {
  // Ten differences of +1: one tie group of 10, every rank 5.5, W+ = 55, W- = 0.
  //   Var = 10*11*21/24 - (1000 - 10)/48 = 96.25 - 20.625 = 75.625.
  //   z = (55 - 27.5 - 0.5) / sqrt(75.625) = 3.10478;  p = 0.0019042.
  const std::vector<double> a(10, 2.0);
  const std::vector<double> b(10, 1.0);
  const WilcoxonResult r = wilcoxonSignedRank(a, b);
  EXPECT_DOUBLE_EQ(r.wPlus, 55.0);
  EXPECT_DOUBLE_EQ(r.wMinus, 0.0);
  EXPECT_NEAR(r.z, 3.104782, 1e-5);
  EXPECT_NEAR(r.p, 0.0019042, 1e-6);
  EXPECT_DOUBLE_EQ(r.rankBiserial, 1.0);
  EXPECT_DOUBLE_EQ(r.medianDifference, 1.0);
}

/// Four points ±a·u, ±b·v around `center`, u at `angle` and v perpendicular: their sample
/// covariance (divisor 3) is (2a²/3) u uᵀ + (2b²/3) v vᵀ.
std::vector<Vec2> crossSample(const Vec2& center, double angle, double varMajor, double varMinor) {
  const Vec2 u(std::cos(angle), std::sin(angle));
  const Vec2 v(-std::sin(angle), std::cos(angle));
  const double a = std::sqrt(1.5 * varMajor);
  const double b = std::sqrt(1.5 * varMinor);
  return {center + a * u, center - a * u, center + b * v, center - b * v};
}

TEST(ConfidenceEllipse, AxesOfAKnownCovariance) {
  // Covariance diag(4, 1) rotated by 30°; chi²₂(0.90) = -2 ln 0.1 = 4.60517.
  const auto points = crossSample(Vec2(1.0, 2.0), kPi / 6.0, 4.0, 1.0);
  const Ellipse e = confidenceEllipse(points, 0.90);
  EXPECT_EQ(e.n, 4U);
  EXPECT_NEAR(e.center.x(), 1.0, 1e-12);
  EXPECT_NEAR(e.center.y(), 2.0, 1e-12);
  EXPECT_NEAR(e.semiMajor, std::sqrt(4.0 * 4.605170186), 1e-9);
  EXPECT_NEAR(e.semiMinor, std::sqrt(1.0 * 4.605170186), 1e-9);
  EXPECT_NEAR(e.angleRad, kPi / 6.0, 1e-9);
}

TEST(ConfidenceEllipse, AngleIsFoldedAndLevelScales) {
  // A major axis at 120° is the same line as one at -60°.
  const auto points = crossSample(Vec2::Zero(), 2.0 * kPi / 3.0, 9.0, 0.25);
  const Ellipse e = confidenceEllipse(points, 0.5);
  EXPECT_NEAR(e.angleRad, -kPi / 3.0, 1e-9);
  EXPECT_NEAR(e.semiMajor, std::sqrt(9.0 * -2.0 * std::log(0.5)), 1e-9);
  EXPECT_NEAR(e.semiMinor, std::sqrt(0.25 * -2.0 * std::log(0.5)), 1e-9);
}

TEST(ConfidenceEllipse, DegenerateInputs) {
  const Ellipse one = confidenceEllipse({Vec2(3.0, 4.0)});
  EXPECT_EQ(one.n, 1U);
  EXPECT_EQ(one.center, Vec2(3.0, 4.0));
  EXPECT_EQ(one.semiMajor, 0.0);

  // Collinear points: a segment, minor axis 0.
  const Ellipse line = confidenceEllipse({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)});
  EXPECT_NEAR(line.semiMinor, 0.0, 1e-7);
  EXPECT_NEAR(line.angleRad, kPi / 4.0, 1e-9);

  EXPECT_TRUE(std::isnan(confidenceEllipse({}).center.x()));
  EXPECT_THROW(confidenceEllipse({Vec2::Zero()}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace rtplan::metrics
