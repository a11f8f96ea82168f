#pragma once
/// @file batch.hpp
/// A whole trajectory at once: Generator::sample at many times, written into a caller-owned
/// Eigen table with one column per quantity. Same formulas as the per-sample path, evaluated
/// a block of samples at a time so that Eigen vectorises them (its array sin/cos for float;
/// Eigen 3.4 has no vectorised double sin/cos, so double calls the scalar ones, which GCC
/// fuses into one sincos). The jet is by Horner here (fewest operations: throughput), by
/// Estrin in the sample (shortest chain: latency). Nothing is allocated: the block scratch
/// lives on the stack.

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "flatarm/generator.hpp"

namespace flatarm {

/// Columns of a batch table: the jet y..y'''' of the flat output, then MotionState in order.
enum class BatchColumn : int {
  y,
  y_d1,
  y_d2,
  y_d3,
  y_d4,
  theta,
  theta_dot,
  alpha,
  alpha_dot,
  theta_ddot,
  alpha_ddot,
  torque,
  current,
  voltage,
};
inline constexpr int kBatchColumns = 14;

/// Caller-owned storage: one row per sample, column-major (each quantity contiguous).
template <class Scalar>
using BatchTable = Eigen::Array<Scalar, Eigen::Dynamic, kBatchColumns>;

/// What evaluate_batch writes into: a BatchTable, a Map over a static buffer, a block...
template <class Scalar>
using BatchRef = Eigen::Ref<BatchTable<Scalar>>;

namespace detail {

/// The polynomial's Horner tables, read by the batch evaluator (see the friend in polynomial.hpp).
struct BatchAccess {
  template <class Scalar, int N>
  static const auto& forward(const BoundaryPolynomial<Scalar, N>& p) noexcept {
    return p.fwd_;
  }
  template <class Scalar, int N>
  static const auto& backward(const BoundaryPolynomial<Scalar, N>& p) noexcept {
    return p.bwd_;
  }
};

/// Samples per block: a few SIMD registers per quantity, so that Eigen unrolls every
/// expression and the block's temporaries stay in registers or L1.
template <class Scalar>
inline constexpr int kBatchBlock = 64 / static_cast<int>(sizeof(Scalar));

/// Keeps a parameter out of template deduction (std::type_identity is C++20).
template <class T>
struct NoDeduce {
  using type = T;
};

}  // namespace detail

/// Writes gen.sample(t[i]) into row i of out, for i < min(t.size(), out.rows()); returns that
/// count. Row i equals the per-sample result to round-off (the float sin/cos are Eigen's).
/// t may be any Eigen array expression (e.g. LinSpaced), read a block at a time. A block lying
/// wholly before, inside one half of, or after the move is vectorised; a block that straddles
/// t1, the midpoint or t2, or holds a non-finite time, and the last n % block rows, go through
/// Generator::sample one by one. The phase is not written: it follows from t.
template <class Scalar, int N, class TimeDerived>
Eigen::Index evaluate_batch(const Generator<Scalar, N>& gen, const Eigen::ArrayBase<TimeDerived>& t,
                            typename detail::NoDeduce<BatchRef<Scalar>>::type out) noexcept {
  static_assert(std::is_same<typename TimeDerived::Scalar, Scalar>::value,
                "times must be of the generator's Scalar");
  constexpr int B = detail::kBatchBlock<Scalar>;
  using Block = Eigen::Array<Scalar, B, 1>;
  using Poly = BoundaryPolynomial<Scalar, N>;
  const Poly& poly = gen.polynomial();
  const Model<Scalar>& md = gen.model();
  const Scalar t1 = poly.t1(), t2 = poly.t2();
  const Scalar inv_T = Scalar(1) / (t2 - t1);  // as in build(): the same rounding
  const Eigen::Index n = t.size() < out.rows() ? t.size() : out.rows();

  auto one_by_one = [&](Eigen::Index i0, Eigen::Index m) {
    Sample<Scalar> s;
    for (Eigen::Index i = i0; i < i0 + m; ++i) {
      gen.sample(t.derived()[i], s);
      for (int r = 0; r <= kJetOrder; ++r) out(i, r) = s.y[static_cast<std::size_t>(r)];
      const Scalar x[] = {s.x.theta,      s.x.theta_dot, s.x.alpha,   s.x.alpha_dot, s.x.theta_ddot,
                          s.x.alpha_ddot, s.x.torque,    s.x.current, s.x.voltage};
      for (int c = 0; c < 9; ++c) out(i, kJetOrder + 1 + c) = x[c];
    }
  };

  Eigen::Index i0 = 0;
  for (; i0 + B <= n; i0 += B) {
    const Block tb = t.derived().template segment<B>(i0);
    auto col = [&](BatchColumn c) { return out.col(static_cast<int>(c)).template segment<B>(i0); };

    // The jet. (t - t1) * inv_T is monotone in t, so the block's extremes classify it.
    Block y[kJetOrder + 1];
    const Scalar lo = tb.minCoeff(), hi = tb.maxCoeff();
    auto fill = [&](const Jet<Scalar>& j) {
      for (int r = 0; r <= kJetOrder; ++r) y[r].setConstant(j[static_cast<std::size_t>(r)]);
    };
    auto horner = [&](const auto& tab, const Block& x) {
      for (int r = 0; r <= kJetOrder; ++r) {
        const int top = Poly::kDegree - r;
        y[r].setConstant(top >= 0 ? tab[r][top < 0 ? 0 : top] : Scalar(0));
        for (int k = top - 1; k >= 0; --k) y[r] = y[r] * x + tab[r][k];
      }
    };
    if (!std::isfinite(tb.sum())) {
      one_by_one(i0, B);
      continue;
    } else if (hi < t1) {
      fill(poly.start_jet());
    } else if (lo > t2) {
      fill(poly.end_jet());
    } else if (lo >= t1 && (hi - t1) * inv_T <= Scalar(0.5)) {
      horner(detail::BatchAccess::forward(poly), (tb - t1) * inv_T);
    } else if (hi <= t2 && (lo - t1) * inv_T > Scalar(0.5)) {
      horner(detail::BatchAccess::backward(poly), (t2 - tb) * inv_T);
    } else {
      one_by_one(i0, B);
      continue;
    }

    // The inverse, term for term as in inverse.hpp. @see Eq. (9), (10).
    Block s, c;
    if constexpr (std::is_same<Scalar, float>::value) {
      s = y[0].sin();
      c = y[0].cos();
    } else {
      for (int k = 0; k < B; ++k) {
        s[k] = std::sin(y[0][k]);
        c[k] = std::cos(y[0][k]);
      }
    }
    const Scalar A = md.alpha_per_sin, Bj = md.alpha_per_yddot;
    const Block Ay1 = A * y[1];
    const Block spring = md.mgh * s - md.JL * y[2];
    const Block alpha_dot = c * Ay1 - Bj * y[3];
    const Block alpha_ddot = (c * (A * y[2]) - s * (Ay1 * y[1])) - Bj * y[4];
    const Block theta_dot = y[1] - alpha_dot;
    const Block theta_ddot = y[2] - alpha_ddot;
    Block coulomb;
    for (int k = 0; k < B; ++k)
      coulomb[k] = theta_dot[k] > Scalar(0) ? md.fc : (theta_dot[k] < Scalar(0) ? -md.fc : Scalar(0));
    const Block torque = (md.Jh * theta_ddot + (md.b * theta_dot - spring)) + coulomb;
    for (int r = 0; r <= kJetOrder; ++r) col(static_cast<BatchColumn>(r)) = y[r];
    const Block alpha = spring * md.inv_Ks;
    col(BatchColumn::theta) = y[0] - alpha;
    col(BatchColumn::theta_dot) = theta_dot;
    col(BatchColumn::alpha) = alpha;
    col(BatchColumn::alpha_dot) = alpha_dot;
    col(BatchColumn::theta_ddot) = theta_ddot;
    col(BatchColumn::alpha_ddot) = alpha_ddot;
    col(BatchColumn::torque) = torque;
    col(BatchColumn::current) = torque * md.amps_per_nm;
    col(BatchColumn::voltage) = md.volts_per_nm * torque + md.k_emf * theta_dot;
  }
  one_by_one(i0, n - i0);
  return n;
}

}  // namespace flatarm
