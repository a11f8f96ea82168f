#pragma once
// Dense reference check: the largest |V|, |tau|, |alpha|, |i| of a generator's move on a grid,
// straight from sample() (the Coulomb sign as the inverse computes it).

#include <cmath>

#include "flatarm/limits.hpp"

namespace flatarm::test {

template <class Gen, class Scalar>
Magnitudes<double> grid_peaks(const Gen& gen, Scalar t1, Scalar t2, double rate_hz) {
  const long n = static_cast<long>(std::ceil(double(t2 - t1) * rate_hz));
  Magnitudes<double> peak{};
  Sample<Scalar> s{};
  for (long i = 0; i <= n; ++i) {
    gen.sample(Scalar(double(t1) + double(t2 - t1) * double(i) / double(n)), s);
    const Magnitudes<Scalar> m = magnitudes(s.x);
    for (int k = 1; k <= kQuantityCount; ++k) {
      const Quantity q = static_cast<Quantity>(k);
      peak[q] = std::fmax(peak[q], double(m[q]));
    }
  }
  return peak;
}

/// max over quantities of peak / limit.
template <class Scalar>
double worst_ratio(const Magnitudes<double>& peak, const Limits<Scalar>& lim, Quantity* which = nullptr) {
  double r = 0;
  for (int k = 1; k <= kQuantityCount; ++k) {
    const Quantity q = static_cast<Quantity>(k);
    const double rk = peak[q] / double(lim.of(q));
    if (rk > r) {
      r = rk;
      if (which) *which = q;
    }
  }
  return r;
}

}  // namespace flatarm::test
