#include "rtplan/metrics/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <Eigen/Eigenvalues>

#include "rtplan/framework/numbers.hpp"
#include "rtplan/framework/rng.hpp"
#include "rtplan/framework/stats.hpp"

namespace rtplan::metrics {
namespace {

double mean(const std::vector<double>& values) {
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

/// Two-sided p of a standard normal deviate: erfc keeps its precision in the far tail, where
/// 1 - Phi(|z|) would cancel to 0.
double twoSidedNormalP(double z) { return std::erfc(std::abs(z) / std::sqrt(2.0)); }

}  // namespace

Interval wilson(std::size_t successes, std::size_t n, double z) {
  if (successes > n) {
    throw std::invalid_argument("wilson: more successes than trials");
  }
  if (n == 0) {
    return {0.0, 1.0};
  }
  const auto nd = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nd;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / nd;
  const double center = (p + z2 / (2.0 * nd)) / denominator;
  const double half = z / denominator * std::sqrt(p * (1.0 - p) / nd + z2 / (4.0 * nd * nd));
  // At 0 and n successes the bound is exactly 0 (1) in exact arithmetic; pin it so that a
  // rounding error of 1e-17 does not print as a non-zero bound.
  const double lo = successes == 0 ? 0.0 : std::max(0.0, center - half);
  const double hi = successes == n ? 1.0 : std::min(1.0, center + half);
  return {lo, hi};
}

Summary summarize(const std::vector<double>& values, std::uint64_t seed, int resamples) {
  if (resamples < 1) {
    throw std::invalid_argument("summarize: resamples must be at least 1");
  }
  Summary s;
  s.n = values.size();
  if (values.empty()) {
    s.mean = s.median = kNaN;
    s.bootstrap95 = {kNaN, kNaN};
    return s;
  }
  if (std::all_of(values.begin(), values.end(), [&](double v) { return v == values.front(); })) {
    // One value, or the same value every time (RT-RRT*'s planning time in a sweep, say): no
    // spread, and every resample repeats it. Said exactly: summing and dividing would leave
    // the mean an ulp off the value and a spread of 1e-16 instead of 0.
    s.mean = s.median = values.front();
    s.bootstrap95 = {s.mean, s.mean};
    return s;
  }
  s.mean = mean(values);
  s.median = quantile(values, 0.5);
  double squares = 0.0;
  for (const double v : values) {
    squares += (v - s.mean) * (v - s.mean);
  }
  s.sd = std::sqrt(squares / static_cast<double>(values.size() - 1));

  // Percentile bootstrap: resample n values with replacement, take the mean, and read the
  // 2.5 % and 97.5 % quantiles of those means. Indices come from our own Rng so the interval
  // is identical on every platform for the same seed.
  Rng rng(seed);
  const auto last = static_cast<std::int64_t>(values.size() - 1);
  std::vector<double> means(static_cast<std::size_t>(resamples));
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      sum += values[static_cast<std::size_t>(rng.uniformInt(0, last))];
    }
    m = sum / static_cast<double>(values.size());
  }
  std::sort(means.begin(), means.end());
  s.bootstrap95 = {quantile(means, 0.025), quantile(means, 0.975)};
  return s;
}

Interval ratioOfMeansBootstrap95(const std::vector<double>& a, const std::vector<double>& b,
                                 std::uint64_t seed, int resamples) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("ratioOfMeansBootstrap95: the samples must have the same size");
  }
  if (resamples < 1) {
    throw std::invalid_argument("ratioOfMeansBootstrap95: resamples must be at least 1");
  }
  if (a.empty()) {
    return {kNaN, kNaN};
  }
  Rng rng(seed);
  const auto last = static_cast<std::int64_t>(a.size() - 1);
  std::vector<double> ratios(static_cast<std::size_t>(resamples));
  for (double& r : ratios) {
    double sumA = 0.0;
    double sumB = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      const auto j = static_cast<std::size_t>(rng.uniformInt(0, last));
      sumA += a[j];
      sumB += b[j];
    }
    r = sumA / sumB;  // the sample sizes cancel
  }
  std::sort(ratios.begin(), ratios.end());
  return {quantile(ratios, 0.025), quantile(ratios, 0.975)};
}

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("wilcoxonSignedRank: the samples must have the same size");
  }
  WilcoxonResult r;
  std::vector<double> all(a.size());
  std::vector<double> nonZero;
  for (std::size_t i = 0; i < a.size(); ++i) {
    all[i] = a[i] - b[i];
    if (all[i] != 0.0) {
      nonZero.push_back(all[i]);
    }
  }
  r.medianDifference = all.empty() ? kNaN : quantile(all, 0.5);
  r.nPairs = nonZero.size();
  if (nonZero.empty()) {
    return r;
  }

  // Rank the absolute differences, giving each run of ties the average of its ranks, and
  // collect sum(t^3 - t) over the tie groups for the variance correction.
  std::vector<std::size_t> order(nonZero.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    return std::abs(nonZero[i]) < std::abs(nonZero[j]);
  });
  double tieTerm = 0.0;
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start + 1;
    while (end < order.size() && std::abs(nonZero[order[end]]) == std::abs(nonZero[order[start]])) {
      ++end;
    }
    // Ranks start..end-1 (0-based) are ranks start+1..end (1-based); their mean:
    const double rank = 0.5 * static_cast<double>(start + 1 + end);
    for (std::size_t k = start; k < end; ++k) {
      (nonZero[order[k]] > 0.0 ? r.wPlus : r.wMinus) += rank;
    }
    const auto t = static_cast<double>(end - start);
    tieTerm += t * t * t - t;
    start = end;
  }
  r.statistic = std::min(r.wPlus, r.wMinus);

  const auto n = static_cast<double>(r.nPairs);
  const double expected = n * (n + 1.0) / 4.0;
  // Always > 0 for n >= 1: it equals sum(rank^2) / 4.
  const double variance = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tieTerm / 48.0;
  const double deviation = r.wPlus - expected;
  // Continuity correction towards zero, stopping at zero so that it can never flip the sign.
  const double corrected = std::copysign(std::max(std::abs(deviation) - 0.5, 0.0), deviation);
  r.z = corrected / std::sqrt(variance);
  r.p = std::min(1.0, twoSidedNormalP(r.z));
  r.effectR = r.z / std::sqrt(n);
  r.rankBiserial = (r.wPlus - r.wMinus) / (r.wPlus + r.wMinus);
  return r;
}

Ellipse confidenceEllipse(const std::vector<Vec2>& points, double level) {
  if (!(level > 0.0 && level < 1.0)) {
    throw std::invalid_argument("confidenceEllipse: level must be in (0, 1)");
  }
  Ellipse e;
  e.n = points.size();
  if (points.empty()) {
    e.center = Vec2(kNaN, kNaN);
    return e;
  }
  Vec2 sum = Vec2::Zero();
  for (const Vec2& p : points) {
    sum += p;
  }
  e.center = sum / static_cast<double>(points.size());
  if (points.size() < 2) {
    return e;
  }
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const Vec2& p : points) {
    const Vec2 d = p - e.center;
    covariance += d * d.transpose();
  }
  covariance /= static_cast<double>(points.size() - 1);

  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  // Eigenvalues come in increasing order; clamp rounding noise below zero (collinear data).
  const double minor = std::max(solver.eigenvalues()(0), 0.0);
  const double major = std::max(solver.eigenvalues()(1), 0.0);
  const double radius2 = -2.0 * std::log(1.0 - level);
  e.semiMajor = std::sqrt(major * radius2);
  e.semiMinor = std::sqrt(minor * radius2);
  const Vec2 axis = solver.eigenvectors().col(1);
  // An eigenvector's sign is arbitrary; fold the angle into (-pi/2, pi/2] so it is unique.
  double angle = std::atan2(axis.y(), axis.x());
  const double pi = std::acos(-1.0);
  if (angle > pi / 2.0) {
    angle -= pi;
  } else if (angle <= -pi / 2.0) {
    angle += pi;
  }
  e.angleRad = angle;
  return e;
}

}  // namespace rtplan::metrics
