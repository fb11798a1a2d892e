#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rtplan/framework/geometry.hpp"

/// Small, pure statistics for the benchmark summaries (docs/statistics.md). Every function is
/// deterministic: the only randomness (the bootstrap) comes from an explicit seed.
namespace rtplan::metrics {

/// A closed interval [lo, hi].
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

/// Wilson score interval for a binomial proportion `successes / n` at normal quantile `z`
/// (default: 95 %). Preferred over the Wald interval because it stays inside [0, 1] and keeps
/// its coverage at rates of 0 % and 100 %, which the success rates of the experiments often
/// are. n = 0 gives the uninformative [0, 1]. Throws std::invalid_argument if successes > n.
Interval wilson(std::size_t successes, std::size_t n, double z = 1.959963984540054);

/// Descriptive statistics of one sample.
struct Summary {
  std::size_t n = 0;
  double mean = 0.0;
  double sd = 0.0;       ///< sample standard deviation (divisor n - 1); 0 when n < 2
  double median = 0.0;   ///< type-7 quantile 0.5 (rtplan::quantile)
  Interval bootstrap95;  ///< percentile bootstrap 95 % interval of the mean
};

/// Mean, sd, median and a percentile-bootstrap 95 % interval of the mean from `resamples`
/// resamples drawn with rtplan::Rng(seed), so the interval is reproducible. n = 1 gives
/// sd = 0 and the interval [x, x]; n = 0 gives NaN for mean, median and the interval (there is
/// nothing to summarise) and sd = 0. Throws std::invalid_argument if resamples < 1.
Summary summarize(const std::vector<double>& values, std::uint64_t seed, int resamples = 2000);

/// Percentile-bootstrap 95 % interval of mean(a) / mean(b) for paired samples: each resample
/// draws n indices with replacement from rtplan::Rng(seed) and keeps the pairs (a[i], b[i])
/// together, as one seed's two trials belong together. Empty samples give [NaN, NaN]. Throws
/// std::invalid_argument if the sizes differ or resamples < 1.
Interval ratioOfMeansBootstrap95(const std::vector<double>& a, const std::vector<double>& b,
                                 std::uint64_t seed, int resamples = 2000);

/// Wilcoxon signed-rank test of paired samples.
struct WilcoxonResult {
  std::size_t nPairs = 0;  ///< pairs with a non-zero difference (the ranked ones)
  double wPlus = 0.0;      ///< sum of the ranks of the positive differences a - b
  double wMinus = 0.0;     ///< sum of the ranks of the negative differences
  double statistic = 0.0;  ///< min(wPlus, wMinus), the tabulated T
  /// Normal approximation, signed like wPlus - n(n+1)/4: > 0 when a tends to exceed b.
  /// Tie-corrected variance, continuity correction of 0.5 towards zero. 0 when nPairs = 0.
  double z = 0.0;
  double p = 1.0;             ///< two-sided p from z (erfc); 1 when nPairs = 0
  double effectR = 0.0;       ///< z / sqrt(nPairs); 0 when nPairs = 0
  double rankBiserial = 0.0;  ///< (wPlus - wMinus) / (wPlus + wMinus), in [-1, 1]; 0 if none
  /// Median of all differences a - b, zero differences included (they are real outcomes).
  /// NaN when there are no pairs at all.
  double medianDifference = 0.0;
};

/// Paired two-sided Wilcoxon signed-rank test of a against b (differences a[i] - b[i]).
/// Zero differences are dropped before ranking (Wilcoxon's convention); tied absolute
/// differences get their average rank. Throws std::invalid_argument if the sizes differ.
WilcoxonResult wilcoxonSignedRank(const std::vector<double>& a, const std::vector<double>& b);

/// An ellipse in the data plane.
struct Ellipse {
  Vec2 center = Vec2::Zero();
  double semiMajor = 0.0;
  double semiMinor = 0.0;
  double angleRad = 0.0;  ///< angle of the major axis from the x axis, in (-pi/2, pi/2]
  std::size_t n = 0;      ///< number of points
};

/// The data (tolerance) ellipse that would contain a fraction `level` of a bivariate normal
/// distribution with the sample mean and sample covariance (divisor n - 1) of `points`:
/// semi-axes sqrt(lambda_i * r2) with r2 = -2 ln(1 - level), the chi-squared quantile with 2
/// degrees of freedom, and lambda_i the eigenvalues of the covariance. This is the paper's
/// Fig. 3 "90 % confidence region" read as the region covering 90 % of the runs; it is not a
/// confidence region of the mean, which would be sqrt(n) times smaller. Fewer than 2 points
/// give zero axes (the centre is the point, or NaN for none). Throws std::invalid_argument
/// unless 0 < level < 1.
Ellipse confidenceEllipse(const std::vector<Vec2>& points, double level = 0.90);

}  // namespace rtplan::metrics
