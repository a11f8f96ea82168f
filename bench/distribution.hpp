#pragma once
/// @file distribution.hpp
/// Order statistics of a set of timings, allowing for a coarse timer.
///
/// A timer that advances in steps of q (here the TSC moves in steps of 21 ticks, 10 ns) reads
/// a call of true duration d as floor or ceil of d/q steps, with probabilities that make the
/// reading's mean exactly d when the call's phase against the timer's steps is uniform: the
/// reading is d blurred by the triangular kernel of half-width q. So the readings' histogram,
/// each count spread over that kernel, estimates the distribution of d to within that blur,
/// and its quantiles (unlike the raw readings' ones) are not stuck on multiples of q.

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace flatarm::bench {

struct Distribution {
  double min{}, median{}, p99{}, p999{}, max{};
  std::size_t count{};
};

namespace detail {

/// CDF of the triangular density on [-1, 1].
inline double triangle_cdf(double u) {
  if (u <= -1) return 0;
  if (u <= 0) return 0.5 * (1 + u) * (1 + u);
  if (u < 1) return 1 - 0.5 * (1 - u) * (1 - u);
  return 1;
}

/// Quantile p of the histogram (sorted distinct values, counts), each count spread over the
/// triangular kernel of half-width q; q = 0 gives the nearest-rank quantile.
inline double smoothed_quantile(const std::vector<std::pair<double, std::size_t>>& hist, std::size_t n,
                                double q, double p) {
  const double target = p * static_cast<double>(n);
  if (q <= 0) {
    double seen = 0;
    for (const auto& [v, c] : hist) {
      seen += static_cast<double>(c);
      if (seen >= target) return v;
    }
    return hist.back().first;
  }
  auto cdf = [&](double x) {
    double s = 0;
    for (const auto& [v, c] : hist) {
      if (v - q >= x) break;
      s += static_cast<double>(c) * triangle_cdf((x - v) / q);
    }
    return s;
  };
  double lo = hist.front().first - q, hi = hist.back().first + q;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace detail

/// Summary of v (sorted in place: it is scratch); quantiles dequantised for a timer of
/// step q (same unit as v; 0 for an exact one), min and max as read.
inline Distribution summarise(std::vector<double>& v, double q = 0) {
  Distribution d;
  d.count = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  std::vector<std::pair<double, std::size_t>> hist;
  for (double x : v) {
    if (hist.empty() || hist.back().first != x)
      hist.push_back({x, 1});
    else
      ++hist.back().second;
  }
  d.min = v.front();
  d.max = v.back();
  d.median = detail::smoothed_quantile(hist, v.size(), q, 0.5);
  d.p99 = detail::smoothed_quantile(hist, v.size(), q, 0.99);
  d.p999 = detail::smoothed_quantile(hist, v.size(), q, 0.999);
  return d;
}

}  // namespace flatarm::bench
