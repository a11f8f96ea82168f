#pragma once
/// @file batch.hpp
/// A whole trajectory at once: Generator::sample at many times, written into a caller-owned
/// Eigen table with one column per quantity. The jet by Horner (fewest operations:
/// throughput; the sample uses Estrin, the shortest chain: latency), then the inverse kernel
/// of inverse.hpp on Eigen array blocks, so that Eigen vectorises it. Nothing is allocated:
/// the block scratch lives on the stack.
///
/// sin and cos: with FLATARM_USE_SLEEF (the flatarm::batch CMake target defines it and links
/// SLEEF) SLEEF's vectorised sincos (u10: at most 1 ulp), for the widest vector the compiler
/// targets (its dispatcher picks the CPU's best 128-bit version at run time); without it
/// Eigen's for float and the scalar ones for double (Eigen 3.4 has no vectorised double sin/cos).

#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#if defined(FLATARM_USE_SLEEF)
#include <sleef.h>
#endif

// Built for baseline x86-64 (no -mavx2), the batch still runs its blocks in AVX2 + FMA when
// the CPU has them: one function compiled for that target (GCC/Clang target attribute) and
// chosen at run time. Its vector code is GCC vector extensions, which Eigen's compile-time
// packet choice cannot give, and its sin/cos SLEEF's AVX2 version (which sleef.h declares
// only when the whole translation unit targets AVX).
#if defined(FLATARM_USE_SLEEF) && defined(__x86_64__) && defined(__GNUC__) && !defined(__AVX__)
#define FLATARM_BATCH_AVX2 1
#include <immintrin.h>

#include <cstring>
extern "C" {
struct flatarm_sleef_m256d_2 {
  __m256d x, y;
};
struct flatarm_sleef_m256_2 {
  __m256 x, y;
};
struct flatarm_sleef_m512d_2 {
  __m512d x, y;
};
struct flatarm_sleef_m512_2 {
  __m512 x, y;
};
flatarm_sleef_m256d_2 Sleef_sincosd4_u10avx2(__m256d);
flatarm_sleef_m256_2 Sleef_sincosf8_u10avx2(__m256);
flatarm_sleef_m512d_2 Sleef_sincosd8_u10avx512f(__m512d);
flatarm_sleef_m512_2 Sleef_sincosf16_u10avx512f(__m512);
}
#endif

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

/// fc sgn(v) lane by lane, as inverse.hpp's select.
template <class S, int R>
struct Coulomb<Eigen::Array<S, R, 1>> {
  using V = Eigen::Array<S, R, 1>;
  static void term(const V& v, S fc, V& out) noexcept {
    out = (v > S(0)).select(V::Constant(fc), (v < S(0)).select(V::Constant(-fc), V::Zero()));
  }
};

/// s = sin y, c = cos y for a block of B samples (B a multiple of the vector width).
template <class Scalar, int B>
inline void sincos_block(const Eigen::Array<Scalar, B, 1>& y, Eigen::Array<Scalar, B, 1>& s,
                         Eigen::Array<Scalar, B, 1>& c) noexcept {
#if defined(FLATARM_USE_SLEEF) && defined(__AVX512F__)
  if constexpr (std::is_same<Scalar, double>::value) {
    for (int k = 0; k < B; k += 8) {
      const Sleef___m512d_2 r = Sleef_sincosd8_u10avx512f(_mm512_loadu_pd(y.data() + k));
      _mm512_storeu_pd(s.data() + k, r.x);
      _mm512_storeu_pd(c.data() + k, r.y);
    }
  } else {
    for (int k = 0; k < B; k += 16) {
      const Sleef___m512_2 r = Sleef_sincosf16_u10avx512f(_mm512_loadu_ps(y.data() + k));
      _mm512_storeu_ps(s.data() + k, r.x);
      _mm512_storeu_ps(c.data() + k, r.y);
    }
  }
#elif defined(FLATARM_USE_SLEEF) && defined(__AVX2__) && defined(__FMA__)
  if constexpr (std::is_same<Scalar, double>::value) {
    for (int k = 0; k < B; k += 4) {
      const Sleef___m256d_2 r = Sleef_sincosd4_u10avx2(_mm256_loadu_pd(y.data() + k));
      _mm256_storeu_pd(s.data() + k, r.x);
      _mm256_storeu_pd(c.data() + k, r.y);
    }
  } else {
    for (int k = 0; k < B; k += 8) {
      const Sleef___m256_2 r = Sleef_sincosf8_u10avx2(_mm256_loadu_ps(y.data() + k));
      _mm256_storeu_ps(s.data() + k, r.x);
      _mm256_storeu_ps(c.data() + k, r.y);
    }
  }
#elif defined(FLATARM_USE_SLEEF) && defined(__SSE2__)
  if constexpr (std::is_same<Scalar, double>::value) {
    for (int k = 0; k < B; k += 2) {
      const Sleef___m128d_2 r = Sleef_sincosd2_u10(_mm_loadu_pd(y.data() + k));
      _mm_storeu_pd(s.data() + k, r.x);
      _mm_storeu_pd(c.data() + k, r.y);
    }
  } else {
    for (int k = 0; k < B; k += 4) {
      const Sleef___m128_2 r = Sleef_sincosf4_u10(_mm_loadu_ps(y.data() + k));
      _mm_storeu_ps(s.data() + k, r.x);
      _mm_storeu_ps(c.data() + k, r.y);
    }
  }
#else
  if constexpr (std::is_same<Scalar, float>::value) {
    s = y.sin();
    c = y.cos();
  } else {
    for (int k = 0; k < B; ++k) {
      s[k] = std::sin(y[k]);
      c[k] = std::cos(y[k]);
    }
  }
#endif
}

#if defined(FLATARM_BATCH_AVX2)
namespace simd {

using v4d = double __attribute__((vector_size(32)));
using v8f = float __attribute__((vector_size(32)));
using v8d = double __attribute__((vector_size(64)));
using v16f = float __attribute__((vector_size(64)));

/// The vector sets the CPU has, best first.
enum class Isa { none, avx2, avx512 };
inline Isa available() noexcept {
  if (__builtin_cpu_supports("avx512f")) return Isa::avx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return Isa::avx2;
  return Isa::none;
}

#define FLATARM_AVX2 __attribute__((target("avx2,fma")))
#define FLATARM_AVX512 __attribute__((target("avx512f")))

// x was just stored by Eigen's 128-bit code: loaded in the same 128-bit pieces, the loads take
// the stores' data directly (one wide load over several narrower stores waits for them).
using v2d = double __attribute__((vector_size(16)));
using v4f = float __attribute__((vector_size(16)));
template <class P>
inline P piece(const void* p) noexcept {
  P v;
  std::memcpy(&v, p, sizeof(P));
  return v;
}
FLATARM_AVX2 inline void load(const double* p, v4d& v) noexcept {
  v = __builtin_shufflevector(piece<v2d>(p), piece<v2d>(p + 2), 0, 1, 2, 3);
}
FLATARM_AVX2 inline void load(const float* p, v8f& v) noexcept {
  v = __builtin_shufflevector(piece<v4f>(p), piece<v4f>(p + 4), 0, 1, 2, 3, 4, 5, 6, 7);
}
FLATARM_AVX512 inline void load(const double* p, v8d& v) noexcept {
  const v4d lo = __builtin_shufflevector(piece<v2d>(p), piece<v2d>(p + 2), 0, 1, 2, 3);
  const v4d hi = __builtin_shufflevector(piece<v2d>(p + 4), piece<v2d>(p + 6), 0, 1, 2, 3);
  v = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
}
FLATARM_AVX512 inline void load(const float* p, v16f& v) noexcept {
  const v8f lo = __builtin_shufflevector(piece<v4f>(p), piece<v4f>(p + 4), 0, 1, 2, 3, 4, 5, 6, 7);
  const v8f hi = __builtin_shufflevector(piece<v4f>(p + 8), piece<v4f>(p + 12), 0, 1, 2, 3, 4, 5, 6, 7);
  v = __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
}

FLATARM_AVX2 inline void sincos(const v4d& y, v4d& s, v4d& c) noexcept {
  const flatarm_sleef_m256d_2 r = Sleef_sincosd4_u10avx2(reinterpret_cast<__m256d>(y));
  s = reinterpret_cast<v4d>(r.x);
  c = reinterpret_cast<v4d>(r.y);
}
FLATARM_AVX2 inline void sincos(const v8f& y, v8f& s, v8f& c) noexcept {
  const flatarm_sleef_m256_2 r = Sleef_sincosf8_u10avx2(reinterpret_cast<__m256>(y));
  s = reinterpret_cast<v8f>(r.x);
  c = reinterpret_cast<v8f>(r.y);
}
FLATARM_AVX512 inline void sincos(const v8d& y, v8d& s, v8d& c) noexcept {
  const flatarm_sleef_m512d_2 r = Sleef_sincosd8_u10avx512f(reinterpret_cast<__m512d>(y));
  s = reinterpret_cast<v8d>(r.x);
  c = reinterpret_cast<v8d>(r.y);
}
FLATARM_AVX512 inline void sincos(const v16f& y, v16f& s, v16f& c) noexcept {
  const flatarm_sleef_m512_2 r = Sleef_sincosf16_u10avx512f(reinterpret_cast<__m512>(y));
  s = reinterpret_cast<v16f>(r.x);
  c = reinterpret_cast<v16f>(r.y);
}

/// One block of the batch on vectors V: the jet from the Horner tables at x (the normalised
/// time of that half of the move), then the inverse kernel; column q of the block at col[q] + i0.
/// Compiled into each target's own function below.
template <class V, class Scalar, std::size_t M, int B>
__attribute__((always_inline)) inline void block_on(
    const std::array<std::array<Scalar, M>, kJetOrder + 1>& tab, const Scalar* x, const Model<Scalar>& md,
    Scalar* const (&col)[kBatchColumns], std::ptrdiff_t i0) noexcept {
  constexpr int L = static_cast<int>(sizeof(V) / sizeof(Scalar));
  constexpr int degree = static_cast<int>(M) - 1;
  static_assert(B % L == 0, "a block is whole vectors");
  for (int k = 0; k < B; k += L) {
    V xv;
    load(x + k, xv);
    V y[kJetOrder + 1];
    for (int r = 0; r <= kJetOrder; ++r) {
      const int top = degree - r;
      V acc = V{} + (top >= 0 ? tab[r][static_cast<std::size_t>(top < 0 ? 0 : top)] : Scalar(0));
      for (int j = top - 1; j >= 0; --j) acc = acc * xv + tab[r][static_cast<std::size_t>(j)];
      y[r] = acc;
    }
    V s, c;
    sincos(y[0], s, c);
    MotionState<V> st;
    inverse_kernel(md, y[0], y[1], y[2], y[3], y[4], s, c, st);
    // Straight from the registers (an array of the results first is a stack round trip).
    auto put = [&](int q, const V& v) { std::memcpy(col[q] + i0 + k, &v, sizeof(V)); };
    put(0, y[0]);
    put(1, y[1]);
    put(2, y[2]);
    put(3, y[3]);
    put(4, y[4]);
    put(5, st.theta);
    put(6, st.theta_dot);
    put(7, st.alpha);
    put(8, st.alpha_dot);
    put(9, st.theta_ddot);
    put(10, st.alpha_ddot);
    put(11, st.torque);
    put(12, st.current);
    put(13, st.voltage);
  }
}

template <class Scalar>
using Vec256 = typename std::conditional<std::is_same<Scalar, double>::value, v4d, v8f>::type;
template <class Scalar>
using Vec512 = typename std::conditional<std::is_same<Scalar, double>::value, v8d, v16f>::type;

template <class Scalar, std::size_t M, int B>
FLATARM_AVX2 void block_avx2(const std::array<std::array<Scalar, M>, kJetOrder + 1>& tab, const Scalar* x,
                             const Model<Scalar>& md, Scalar* const (&col)[kBatchColumns],
                             std::ptrdiff_t i0) noexcept {
  block_on<Vec256<Scalar>, Scalar, M, B>(tab, x, md, col, i0);
}
template <class Scalar, std::size_t M, int B>
FLATARM_AVX512 void block_avx512(const std::array<std::array<Scalar, M>, kJetOrder + 1>& tab, const Scalar* x,
                                 const Model<Scalar>& md, Scalar* const (&col)[kBatchColumns],
                                 std::ptrdiff_t i0) noexcept {
  block_on<Vec512<Scalar>, Scalar, M, B>(tab, x, md, col, i0);
}

#undef FLATARM_AVX2
#undef FLATARM_AVX512

}  // namespace simd

/// fc sgn(v) lane by lane on a GCC vector: a comparison gives all-ones lanes where it holds.
template <class V, class M>
struct CoulombVec {
  template <class Scalar>
  static void term(const V& v, Scalar fc, V& out) noexcept {
    const M pos = v > Scalar(0), neg = v < Scalar(0);
    const V f = V{} + fc;
    out = reinterpret_cast<V>((reinterpret_cast<M>(f) & pos) | (reinterpret_cast<M>(-f) & neg));
  }
};
using m4ll = long long __attribute__((vector_size(32)));
using m8i = int __attribute__((vector_size(32)));
using m8ll = long long __attribute__((vector_size(64)));
using m16i = int __attribute__((vector_size(64)));
template <>
struct Coulomb<simd::v4d> : CoulombVec<simd::v4d, m4ll> {};
template <>
struct Coulomb<simd::v8f> : CoulombVec<simd::v8f, m8i> {};
template <>
struct Coulomb<simd::v8d> : CoulombVec<simd::v8d, m8ll> {};
template <>
struct Coulomb<simd::v16f> : CoulombVec<simd::v16f, m16i> {};
#endif

/// Keeps a parameter out of template deduction (std::type_identity is C++20).
template <class T>
struct NoDeduce {
  using type = T;
};

}  // namespace detail

/// Writes gen.sample(t[i]) into row i of out, for i < min(t.size(), out.rows()); returns that
/// count. Row i equals the per-sample result to round-off (Horner for Estrin, and the
/// vectorised sin/cos).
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

#if defined(FLATARM_BATCH_AVX2)
  const detail::simd::Isa isa = detail::simd::available();
  Scalar* const cols[kBatchColumns] = {&out(0, 0),  &out(0, 1),  &out(0, 2),  &out(0, 3), &out(0, 4),
                                       &out(0, 5),  &out(0, 6),  &out(0, 7),  &out(0, 8), &out(0, 9),
                                       &out(0, 10), &out(0, 11), &out(0, 12), &out(0, 13)};
#endif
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
    // The whole block in AVX2 + FMA when the CPU has it (see FLATARM_BATCH_AVX2); false if not.
    auto avx2_block = [&](const auto& tab, const Block& x) {
#if defined(FLATARM_BATCH_AVX2)
      if (isa != detail::simd::Isa::none) {
        if (isa == detail::simd::Isa::avx512)
          detail::simd::block_avx512<Scalar, Poly::kDegree + 1, B>(tab, x.data(), md, cols, i0);
        else
          detail::simd::block_avx2<Scalar, Poly::kDegree + 1, B>(tab, x.data(), md, cols, i0);
        return true;
      }
#else
      (void)tab;
      (void)x;
#endif
      return false;
    };
    if (!std::isfinite(tb.sum())) {
      one_by_one(i0, B);
      continue;
    } else if (hi < t1) {
      fill(poly.start_jet());
    } else if (lo > t2) {
      fill(poly.end_jet());
    } else if (lo >= t1 && (hi - t1) * inv_T <= Scalar(0.5)) {
      const Block x = (tb - t1) * inv_T;
      if (avx2_block(detail::BatchAccess::forward(poly), x)) continue;
      horner(detail::BatchAccess::forward(poly), x);
    } else if (hi <= t2 && (lo - t1) * inv_T > Scalar(0.5)) {
      const Block x = (t2 - tb) * inv_T;
      if (avx2_block(detail::BatchAccess::backward(poly), x)) continue;
      horner(detail::BatchAccess::backward(poly), x);
    } else {
      one_by_one(i0, B);
      continue;
    }

    // The inverse: inverse.hpp's kernel on the block. @see Eq. (9), (10).
    Block s, c;
    detail::sincos_block<Scalar, B>(y[0], s, c);
    MotionState<Block> x;
    inverse_kernel(md, y[0], y[1], y[2], y[3], y[4], s, c, x);
    for (int r = 0; r <= kJetOrder; ++r) col(static_cast<BatchColumn>(r)) = y[r];
    col(BatchColumn::theta) = x.theta;
    col(BatchColumn::theta_dot) = x.theta_dot;
    col(BatchColumn::alpha) = x.alpha;
    col(BatchColumn::alpha_dot) = x.alpha_dot;
    col(BatchColumn::theta_ddot) = x.theta_ddot;
    col(BatchColumn::alpha_ddot) = x.alpha_ddot;
    col(BatchColumn::torque) = x.torque;
    col(BatchColumn::current) = x.current;
    col(BatchColumn::voltage) = x.voltage;
  }
  one_by_one(i0, n - i0);
  return n;
}

}  // namespace flatarm
