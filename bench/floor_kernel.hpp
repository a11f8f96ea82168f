#pragma once
/// @file floor_kernel.hpp
/// The arithmetic a sample cannot avoid: a 9th-degree polynomial and its first four
/// derivatives by Horner (one independent chain each: the fewest operations; the core's
/// sample uses Estrin, more operations but a shorter chain), plus one sin and one cos of the
/// value. Timed in the same way as the sample, it is the floor the sample is compared with.

#include <array>
#include <cmath>

#include "flatarm/jet.hpp"
#include "flatarm/polynomial.hpp"

namespace flatarm::bench {

template <class Scalar>
struct FloorKernel {
  static constexpr int kDegree = 9;
  std::array<std::array<Scalar, kDegree + 1>, kJetOrder + 1> tab{};

  /// Tables of the derivatives of sum c_k x^k (x in units of the move's duration).
  static FloorKernel from(const std::array<Scalar, kDegree + 1>& c) {
    FloorKernel f;
    for (int r = 0; r <= kJetOrder; ++r)
      for (int k = 0; k + r <= kDegree; ++k)
        f.tab[r][k] = c[k + r] * Scalar(flatarm::detail::falling(k + r, r));
    return f;
  }

  struct Out {
    Jet<Scalar> y;
    Scalar s, c;
  };

  void operator()(Scalar x, Out& out) const noexcept {
    using std::cos;
    using std::sin;
    for (int r = 0; r <= kJetOrder; ++r) {
      Scalar acc = tab[r][kDegree - r];
      for (int k = kDegree - r - 1; k >= 0; --k) acc = acc * x + tab[r][k];
      out.y[r] = acc;
    }
    out.s = sin(out.y[0]);
    out.c = cos(out.y[0]);
  }
};

}  // namespace flatarm::bench
