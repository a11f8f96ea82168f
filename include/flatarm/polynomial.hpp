#pragma once
/// @file polynomial.hpp
/// The boundary-value polynomial of order 2N+1 that meets y, y', ..., y^(N) at t1 and t2.
/// @see Eq. (11)-(16); rest-to-rest gives Eq. (17).

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>

#include "flatarm/jet.hpp"
#include "flatarm/status.hpp"
#include "flatarm/trajectory.hpp"

// Vector units (x86 SSE2 and up, Arm NEON) and GCC/Clang vector extensions: build() runs both
// Hermite solves side by side and scales the tables row by row, loops the compiler vectorises. Without them
// (Cortex-M4F) the plain loops, which are smaller; both give the same bits.
#if !defined(FLATARM_PLAN_SIMD)
#if defined(__GNUC__) && (defined(__SSE2__) || defined(__ARM_NEON))
#define FLATARM_PLAN_SIMD 1
#else
#define FLATARM_PLAN_SIMD 0
#endif
#endif

// Keeps the table scaling out of build(): inlined there, GCC no longer vectorises its rows.
#if defined(__GNUC__)
#define FLATARM_NOINLINE __attribute__((noinline))
#else
#define FLATARM_NOINLINE
#endif

namespace flatarm {

namespace detail {

/// k! / (k - r)!, the factor that the r-th derivative puts on delta^k; 0 when r > k.
constexpr double falling(int k, int r) noexcept {
  double f = 1.0;
  for (int i = 0; i < r; ++i) f *= static_cast<double>(k - i);
  return f;
}

constexpr double factorial(int r) noexcept { return falling(r, r); }

/// Reads the derivative tables for the batch evaluator (batch.hpp).
struct BatchAccess;

template <int N>
struct Matrix {
  double a[N + 1][N + 1];
};

/// Exact rational for the compile-time inverse: its entries are ratios of small integers
/// (126, -56, 21/2, -1, 1/24 for N = 4), so computing it exactly makes Eq. (17) come out to
/// the last bit instead of to Gauss-Jordan round-off.
struct Rational {
  long long p{0};
  long long q{1};
  static constexpr long long gcd(long long a, long long b) noexcept {
    a = a < 0 ? -a : a;
    b = b < 0 ? -b : b;
    while (b != 0) {
      const long long t = a % b;
      a = b;
      b = t;
    }
    return a == 0 ? 1 : a;
  }
  static constexpr Rational make(long long p, long long q) noexcept {
    if (q < 0) {
      p = -p;
      q = -q;
    }
    const long long g = gcd(p, q);
    return {p / g, q / g};
  }
  friend constexpr Rational operator-(Rational a, Rational b) noexcept {
    return make(a.p * b.q - b.p * a.q, a.q * b.q);
  }
  friend constexpr Rational operator*(Rational a, Rational b) noexcept {
    const long long g1 = gcd(a.p, b.q), g2 = gcd(b.p, a.q);
    return make((a.p / g1) * (b.p / g2), (a.q / g2) * (b.q / g1));
  }
  friend constexpr Rational operator/(Rational a, Rational b) noexcept {
    return a * Rational::make(b.q, b.p);
  }
  constexpr double value() const noexcept { return static_cast<double>(p) / static_cast<double>(q); }
};

/// Inverse of the appendix's matrix (before its ^-1): row r, column j holds
/// d^r/d delta^r of delta^(N+1+j) at delta = 1. It depends on N only, so it is computed once,
/// at compile time and exactly (Gauss-Jordan over the rationals), and planning is a
/// (N+1)x(N+1) product. @see Eq. (15) and the appendix's A.
template <int N>
constexpr Matrix<N> hermite_inverse() noexcept {
  static_assert(N <= 8, "the exact inverse is computed in 64-bit rationals");
  constexpr int n = N + 1;
  Rational w[n][2 * n]{};
  for (int r = 0; r < n; ++r) {
    for (int j = 0; j < n; ++j) w[r][j] = Rational::make(static_cast<long long>(falling(N + 1 + j, r)), 1);
    w[r][n + r] = Rational::make(1, 1);
  }
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    while (w[pivot][col].p == 0) ++pivot;  // the matrix is invertible: a pivot exists
    for (int j = 0; j < 2 * n; ++j) {
      const Rational tmp = w[col][j];
      w[col][j] = w[pivot][j];
      w[pivot][j] = tmp;
    }
    const Rational d = w[col][col];
    for (int j = 0; j < 2 * n; ++j) w[col][j] = w[col][j] / d;
    for (int r = 0; r < n; ++r) {
      if (r == col) continue;
      const Rational f = w[r][col];
      for (int j = 0; j < 2 * n; ++j) w[r][j] = w[r][j] - f * w[col][j];
    }
  }
  Matrix<N> out{};
  for (int r = 0; r < n; ++r)
    for (int j = 0; j < n; ++j) out.a[r][j] = w[r][n + j].value();
  return out;
}

template <int N>
inline constexpr Matrix<N> kHermiteInverse = hermite_inverse<N>();

/// The planning constants of order N as Scalar tables, built at compile time, so that planning
/// in float never touches double (on a Cortex-M4F double is software).
template <class Scalar, int N>
struct PlanConstants {
  static constexpr int kDegree = 2 * N + 1;
  Scalar inv_factorial[N + 1];                    ///< 1/r!
  Scalar falling_low[N + 1][N + 1];               ///< [r][k] = k!/(k-r)! for k <= N
  Scalar hermite_inverse[N + 1][N + 1];           ///< kHermiteInverse<N> in Scalar
  Scalar derivative[kJetOrder + 1][kDegree + 1];  ///< [r][k] = (k+r)!/k!: factor of c_{k+r} in y^(r)

  static constexpr PlanConstants make() noexcept {
    PlanConstants pc{};
    for (int r = 0; r <= N; ++r) {
      pc.inv_factorial[r] = Scalar(1.0 / factorial(r));
      for (int k = 0; k <= N; ++k) pc.falling_low[r][k] = Scalar(falling(k, r));
      for (int j = 0; j <= N; ++j) pc.hermite_inverse[r][j] = Scalar(kHermiteInverse<N>.a[r][j]);
    }
    for (int r = 0; r <= kJetOrder; ++r)
      for (int k = 0; k <= kDegree; ++k)
        pc.derivative[r][k] = k + r <= kDegree ? Scalar(falling(k + r, r)) : Scalar(0);
    return pc;
  }
};

template <class Scalar, int N>
inline constexpr PlanConstants<Scalar, N> kPlanConstants = PlanConstants<Scalar, N>::make();

/// Coefficients c_0..c_{2N+1} of p(delta) = sum c_k delta^k with p^(r)(0) = lo[r] and
/// p^(r)(1) = hi[r] for r = 0..N (derivatives with respect to delta).
/// @see Eq. (14) for the lower half, Eq. (15) for the upper half.
template <class Scalar, int N>
constexpr std::array<Scalar, 2 * N + 2> hermite_coefficients(const std::array<Scalar, N + 1>& lo,
                                                             const std::array<Scalar, N + 1>& hi) noexcept {
  constexpr const PlanConstants<Scalar, N>& pc = kPlanConstants<Scalar, N>;
  std::array<Scalar, 2 * N + 2> c{};
  for (int r = 0; r <= N; ++r) c[r] = lo[r] * pc.inv_factorial[r];
  std::array<Scalar, N + 1> rhs{};
  for (int r = 0; r <= N; ++r) {
    Scalar known = Scalar(0);
    for (int k = r; k <= N; ++k) known += pc.falling_low[r][k] * c[k];
    rhs[r] = hi[r] - known;
  }
  for (int j = 0; j <= N; ++j) {
    Scalar s = Scalar(0);
    for (int r = 0; r <= N; ++r) s += pc.hermite_inverse[j][r] * rhs[r];
    c[N + 1 + j] = s;
  }
  return c;
}

/// hermite_coefficients(lo, hi) into c and hermite_coefficients(lo_rev, hi_rev) into e at once:
/// the same operations in the same order for each coefficient (so the same bits), the two
/// solves in the two lanes of a vector, so that each step is one two-lane operation.
template <class Scalar, int N>
inline void hermite_coefficients_both(const std::array<Scalar, N + 1>& lo,
                                      const std::array<Scalar, N + 1>& hi,
                                      const std::array<Scalar, N + 1>& lo_rev,
                                      const std::array<Scalar, N + 1>& hi_rev,
                                      std::array<Scalar, 2 * N + 2>& c,
                                      std::array<Scalar, 2 * N + 2>& e) noexcept {
  // Lane 0 solves for c, lane 1 for e (a GCC/Clang vector: one SSE register for double).
  // NOLINTNEXTLINE(modernize-use-using): a dependent vector type
  typedef Scalar Pair __attribute__((vector_size(2 * sizeof(Scalar))));
  constexpr const PlanConstants<Scalar, N>& pc = kPlanConstants<Scalar, N>;
  Pair low[N + 1];
  for (int r = 0; r <= N; ++r) low[r] = Pair{lo[r], lo_rev[r]} * pc.inv_factorial[r];
  Pair rhs[N + 1];
  for (int r = 0; r <= N; ++r) {
    Pair known = Pair{Scalar(0), Scalar(0)};
    for (int k = r; k <= N; ++k) known += pc.falling_low[r][k] * low[k];
    rhs[r] = Pair{hi[r], hi_rev[r]} - known;
  }
  for (int r = 0; r <= N; ++r) {
    c[r] = low[r][0];
    e[r] = low[r][1];
  }
  for (int j = 0; j <= N; ++j) {
    Pair up = Pair{Scalar(0), Scalar(0)};
    for (int r = 0; r <= N; ++r) up += pc.hermite_inverse[j][r] * rhs[r];
    c[N + 1 + j] = up[0];
    e[N + 1 + j] = up[1];
  }
}

template <class Scalar>
constexpr Scalar pow2(int n) noexcept {
  Scalar p = Scalar(1);
  for (int i = 0; i < n; ++i) p *= Scalar(2);
  return p;
}

/// True when no entry of the derivative tables, c_{k+r} (k+r)!/k! T^-r and the same of e, nor
/// the sum of two of them, can overflow: sum |c_k|, sum |e_k| and every factor at most
/// 2^(emax/2 - 8). Then planning needs no check of its tables (and no copy of them).
template <class Scalar, int N>
inline bool products_stay_finite(const std::array<Scalar, 2 * N + 2>& c,
                                 const std::array<Scalar, 2 * N + 2>& e, Scalar inv_T) noexcept {
  constexpr Scalar bound = pow2<Scalar>(std::numeric_limits<Scalar>::max_exponent / 2 - 8);
  // The largest factor is (2N+1)!/(2N+1-4)! max(1, T^-4) < 2^12 max(1, T^-4) for N <= 8.
  const Scalar t = inv_T > Scalar(1) ? inv_T : Scalar(1);
  bool ok = t * t * t * t <= bound / Scalar(4096);
  // The sum bounds every term, and is NaN or inf when one of them is.
#if FLATARM_PLAN_SIMD
  // Two coefficients per vector (2N + 2 is even); |v| by clearing the sign bits.
  // NOLINTNEXTLINE(modernize-use-using): a dependent vector type
  typedef Scalar Pair __attribute__((vector_size(2 * sizeof(Scalar))));
  using Bits = typename std::conditional<sizeof(Scalar) == 8, std::int64_t, std::int32_t>::type;
  // NOLINTNEXTLINE(modernize-use-using): a dependent vector type
  typedef Bits PairBits __attribute__((vector_size(2 * sizeof(Scalar))));
  const PairBits magnitude = PairBits{} + std::numeric_limits<Bits>::max();
  Pair acc = Pair{};
  for (int k = 0; k < 2 * N + 2; k += 2) {
    Pair pc, pe;
    std::memcpy(&pc, &c[k], sizeof pc);
    std::memcpy(&pe, &e[k], sizeof pe);
    acc += reinterpret_cast<Pair>(reinterpret_cast<PairBits>(pc) & magnitude) +
           reinterpret_cast<Pair>(reinterpret_cast<PairBits>(pe) & magnitude);
  }
  const Scalar sum = acc[0] + acc[1];
  return ok && sum <= bound;
#else
  Scalar sc = Scalar(0), se = Scalar(0);
  for (int k = 0; k < 2 * N + 2; ++k) {
    sc += std::fabs(c[k]);
    se += std::fabs(e[k]);
  }
  return ok && sc <= bound && se <= bound;
#endif
}

/// Every derivative zero at both ends and the positions apart: the rest-to-rest move.
template <class Scalar, int N>
inline bool is_rest_to_rest(const std::array<Scalar, N + 1>& from,
                            const std::array<Scalar, N + 1>& to) noexcept {
  // +-0 is all bits zero but the sign: or the bits of all the derivatives, drop the sign.
  using Bits = typename std::conditional<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>::type;
  static_assert(sizeof(Bits) == sizeof(Scalar), "float or double");
  Bits any = 0;
  for (int r = 1; r <= N; ++r) {
    Bits a, b;
    std::memcpy(&a, &from[r], sizeof a);
    std::memcpy(&b, &to[r], sizeof b);
    any |= a | b;
  }
  return static_cast<Bits>(any << 1) == 0 && from[0] != to[0];
}

/// hermite_coefficients for both expansions of a rest-to-rest move. The right-hand side is
/// (hi[0] - lo[0], 0, ..., 0), so the upper half is one column of the inverse times the
/// height, and the solve's sums add only zeros to it: the result is the same to the bit, in
/// 2N + 2 products instead of two solves. @see Eq. (17).
template <class Scalar, int N>
constexpr void rest_to_rest_coefficients(const std::array<Scalar, N + 1>& lo,
                                         const std::array<Scalar, N + 1>& hi,
                                         std::array<Scalar, 2 * N + 2>& c,
                                         std::array<Scalar, 2 * N + 2>& e) noexcept {
  constexpr const PlanConstants<Scalar, N>& pc = kPlanConstants<Scalar, N>;
  for (int r = 0; r <= N; ++r) {
    c[r] = lo[r] * pc.inv_factorial[r];
    e[r] = ((r % 2 == 0) ? hi[r] : -hi[r]) * pc.inv_factorial[r];  // q(x) = p(1 - x)
  }
  const Scalar up = hi[0] - lo[0], down = lo[0] - hi[0];
  for (int j = 0; j <= N; ++j) {
    c[N + 1 + j] = pc.hermite_inverse[j][0] * up;
    e[N + 1 + j] = pc.hermite_inverse[j][0] * down;
  }
}

}  // namespace detail

/// Rest-to-rest boundary jet: position y, every derivative zero.
template <class Scalar, int N = 4>
constexpr BoundaryJet<Scalar, N> at_rest(Scalar y) noexcept {
  BoundaryJet<Scalar, N> b{};
  b[0] = y;
  return b;
}

/// y(t) = sum_k c_k delta^k with delta = (t - t1)/(t2 - t1), meeting N derivatives at each end.
///
/// Evaluation yields y and its time derivatives up to order 4 with one Estrin sum per
/// derivative (independent and short chains, so they overlap in the pipeline; no pow). The table for
/// derivative r is scaled by (t2 - t1)^-r at planning time. The polynomial is also expanded
/// about t2, and the second half of the move is evaluated in x = (t2 - t)/(t2 - t1): then the
/// end jet is reproduced exactly and small end velocities keep their relative accuracy (the
/// sign of theta' decides the Coulomb term).
template <class ScalarT, int N = 4>
class BoundaryPolynomial {
 public:
  using Scalar = ScalarT;
  using Flat = Jet<Scalar>;  ///< the trajectory concept (trajectory.hpp)
  /// The host's vector paths of build() (float and double only; same bits as the plain ones).
  static constexpr bool kFastPlan =
      FLATARM_PLAN_SIMD && (std::is_same<Scalar, float>::value || std::is_same<Scalar, double>::value);
  static_assert(N >= 1, "at least position and velocity must be matched");

  static constexpr int kOrder = N;
  static constexpr int kDegree = 2 * N + 1;
  using Boundary = BoundaryJet<Scalar, N>;
  using Coefficients = std::array<Scalar, kDegree + 1>;

  /// Builds the polynomial. On failure the object is left unchanged.
  /// @see Eq. (11)-(16).
  Result build(const Boundary& from, const Boundary& to, Scalar t1, Scalar t2) noexcept {
    if (!std::isfinite(t1) || !std::isfinite(t2)) return Result::NonFiniteTime;
    if (!(t2 > t1)) return Result::EmptyInterval;
    const Scalar T = t2 - t1;
    const Scalar inv_T = Scalar(1) / T;
    if (!std::isfinite(T) || !std::isfinite(inv_T) || !(T > Scalar(0))) {
      for (int r = 0; r <= N; ++r)
        if (!std::isfinite(from[r]) || !std::isfinite(to[r])) return Result::NonFiniteBoundary;
      return Result::EmptyInterval;
    }
    // A non-finite boundary value is not checked here: it makes a coefficient non-finite, and
    // the check of the tables below then reports NonFiniteBoundary (one check instead of two).

    // Derivatives with respect to delta: d^r y / d delta^r = T^r y^(r).
    Boundary lo{}, hi{};
    Scalar Tr = Scalar(1);
    for (int r = 0; r <= N; ++r) {
      lo[r] = from[r] * Tr;
      hi[r] = to[r] * Tr;
      Tr *= T;
    }
    // c expands p about delta = 0, e expands q(x) = p(1 - x) about x = 0, both by the Hermite
    // solve, so that each reproduces its own end jet exactly.
    Coefficients c, e;
    // The rest-to-rest fast path and the in-place build below are for speed on hosts; the
    // Cortex-M4F build keeps one path of each (same bits, a third less flash).
    bool rest_to_rest = false;
    if constexpr (kFastPlan) rest_to_rest = detail::is_rest_to_rest<Scalar, N>(from, to);
    if (rest_to_rest) {
      detail::rest_to_rest_coefficients<Scalar, N>(lo, hi, c, e);
    } else {
      Boundary lo_rev{}, hi_rev{};
      for (int r = 0; r <= N; ++r) {
        // q^(r)(0) = (-1)^r p^(r)(1), q^(r)(1) = (-1)^r p^(r)(0).
        lo_rev[r] = (r % 2 == 0) ? hi[r] : -hi[r];
        hi_rev[r] = (r % 2 == 0) ? lo[r] : -lo[r];
      }
      if constexpr (kFastPlan) {
        detail::hermite_coefficients_both<Scalar, N>(lo, hi, lo_rev, hi_rev, c, e);
      } else {
        c = detail::hermite_coefficients<Scalar, N>(lo, hi);
        e = detail::hermite_coefficients<Scalar, N>(lo_rev, hi_rev);
      }
    }

    bool in_place = false;
    if constexpr (kFastPlan) in_place = detail::products_stay_finite<Scalar, N>(c, e, inv_T);
    if (in_place) {
      // No table entry can overflow: build in place (a copy of the tables costs as much as
      // computing them).
      scale(c, e, inv_T, fwd_, bwd_);
    } else {
      Tables fwd, bwd;
      scale(c, e, inv_T, fwd, bwd);
      // v * 0 is 0 for finite v and NaN for inf or NaN: one check for all.
      Scalar probe = Scalar(0);
      for (int r = 0; r <= kJetOrder; ++r)
        for (int k = 0; k + r <= kDegree; ++k) probe += (fwd[r][k] + bwd[r][k]) * Scalar(0);
      if (!std::isfinite(probe)) return Result::NonFiniteBoundary;
      fwd_ = fwd;
      bwd_ = bwd;
    }
    coefficients_ = c;
    t1_ = t1;
    t2_ = t2;
    inv_T_ = inv_T;
    for (int r = 0; r <= kJetOrder; ++r) {
      start_[r] = fwd_[r][0];
      end_[r] = bwd_[r][0];
    }
    return Result::Ok;
  }

  /// Rest-to-rest move from y1 at t1 to y2 at t2 (Eq. (17) for 0 -> 0.06 rad in 1 s).
  Result build_rest_to_rest(Scalar y1, Scalar y2, Scalar t1, Scalar t2) noexcept {
    return build(at_rest<Scalar, N>(y1), at_rest<Scalar, N>(y2), t1, t2);
  }

  /// Writes y and its derivatives up to order 4 at time t. Outside [t1, t2] the boundary jet
  /// is held and the phase says so; a non-finite t writes the start jet.
  Phase evaluate(Scalar t, Jet<Scalar>& out) const noexcept {
    if (!std::isfinite(t)) {
      out = start_;
      return Phase::InvalidTime;
    }
    if (t < t1_) {
      out = start_;
      return Phase::Before;
    }
    if (t > t2_) {
      out = end_;
      return Phase::After;
    }
    const Scalar delta = (t - t1_) * inv_T_;
    if (delta <= Scalar(0.5)) {
      jet(fwd_, delta, out);
    } else {
      jet(bwd_, (t2_ - t) * inv_T_, out);
    }
    return Phase::Moving;
  }

  /// Normalised coefficients: y(t) = sum_k c_k delta^k. @see Eq. (11), (17).
  const Coefficients& coefficients() const noexcept { return coefficients_; }
  Scalar t1() const noexcept { return t1_; }
  Scalar t2() const noexcept { return t2_; }
  Scalar duration() const noexcept { return t2_ - t1_; }
  /// The trajectory concept (trajectory.hpp): one polynomial has no interior breakpoint.
  Scalar t_start() const noexcept { return t1_; }
  Scalar t_end() const noexcept { return t2_; }
  int breakpoints(Scalar* /*out*/, int /*capacity*/) const noexcept { return 0; }
  /// The jets held before t1 and after t2 (the polynomial's own jets at its ends).
  const Jet<Scalar>& start_jet() const noexcept { return start_; }
  const Jet<Scalar>& end_jet() const noexcept { return end_; }

 private:
  friend struct detail::BatchAccess;
  using Tables = std::array<Coefficients, kJetOrder + 1>;

  /// Row r of each table: the coefficients from k = r on, times (k+r)!/k! T^-r, zero past the
  /// degree. One row per instantiation, so that every loop has a compile-time length and
  /// vectorises (the plain double loop ran scalar and was two thirds of the build).
  FLATARM_NOINLINE static void scale(const Coefficients& c, const Coefficients& e, Scalar inv_T, Tables& fwd,
                                     Tables& bwd) noexcept {
    if constexpr (kFastPlan) {
      scale_rows<0>(c.data(), e.data(), Scalar(1), inv_T, fwd, bwd);
      return;
    }
    Scalar inv_Tr = Scalar(1);
    for (int r = 0; r <= kJetOrder; ++r) {
      const Scalar sign = (r % 2 == 0) ? Scalar(1) : Scalar(-1);
      for (int k = 0; k <= kDegree; ++k) {
        const bool in = k + r <= kDegree;
        const Scalar f = detail::kPlanConstants<Scalar, N>.derivative[r][k] * inv_Tr;
        fwd[r][k] = in ? c[k + r] * f : Scalar(0);
        bwd[r][k] = in ? sign * e[k + r] * f : Scalar(0);
      }
      inv_Tr *= inv_T;
    }
  }

  template <int r>
  static void scale_rows(const Scalar* __restrict c, const Scalar* __restrict e, Scalar inv_Tr, Scalar inv_T,
                         Tables& fwd, Tables& bwd) noexcept {
    if constexpr (r <= kJetOrder) {
      constexpr const detail::PlanConstants<Scalar, N>& pc = detail::kPlanConstants<Scalar, N>;
      constexpr Scalar sign = (r % 2 == 0) ? Scalar(1) : Scalar(-1);
      Scalar* __restrict f = fwd[r].data();
      Scalar* __restrict b = bwd[r].data();
      for (int k = 0; k + r <= kDegree; ++k) {
        const Scalar factor = pc.derivative[r][k] * inv_Tr;
        f[k] = c[k + r] * factor;
        b[k] = sign * e[k + r] * factor;
      }
      for (int k = kDegree + 1 - r; k <= kDegree; ++k) {
        f[k] = Scalar(0);
        b[k] = Scalar(0);
      }
      scale_rows<r + 1>(c, e, inv_Tr * inv_T, inv_T, fwd, bwd);
    }
  }

  static void jet(const Tables& tab, Scalar x, Jet<Scalar>& out) noexcept { jet_from<0>(tab, x, out); }

  /// One chain per derivative r (a table row of kDegree + 1 - r terms), unrolled at compile time.
  template <int r>
  static void jet_from(const Tables& tab, Scalar x, Jet<Scalar>& out) noexcept {
    if constexpr (r == 0) {
      const Scalar x2 = x * x, x4 = x2 * x2;
      const Scalar powers[4] = {x, x2, x4, x4 * x4};  // x^(2^i)
      jet_rows<0>(tab, powers, out);
    }
  }

  template <int r>
  static void jet_rows(const Tables& tab, const Scalar (&xp)[4], Jet<Scalar>& out) noexcept {
    if constexpr (r <= kJetOrder) {
      constexpr int terms = kDegree + 1 - r;
      if constexpr (terms > 0)
        out[r] = estrin<terms>(tab[r].data(), xp);
      else
        out[r] = Scalar(0);
      jet_rows<r + 1>(tab, xp, out);
    }
  }

  /// Largest power of two below n (n >= 2), and its log2.
  static constexpr int split(int n) noexcept {
    int m = 1;
    while (2 * m < n) m *= 2;
    return m;
  }
  static constexpr int log2(int m) noexcept { return m <= 1 ? 0 : 1 + log2(m / 2); }

  /// sum_{k<n} a[k] x^k by Estrin's scheme: the lower half plus x^m times the upper half,
  /// recursively (xp[i] = x^(2^i)): about log2(n) dependent multiply-adds instead of Horner's
  /// n - 1, and that chain is what a sample waits for before its sin and cos. Round-off is of
  /// the same order as Horner's on [0, 1/2], where both halves of the move are evaluated.
  /// Recursion on the compile-time n unrolls it completely, so everything stays in registers.
  template <int n>
  static Scalar estrin(const Scalar* a, const Scalar (&xp)[4]) noexcept {
    static_assert(n >= 1 && n <= 16, "x^(2^i) is kept for i < 4");
    if constexpr (n == 1) {
      return a[0];
    } else {
      constexpr int m = split(n);
      return estrin<m>(a, xp) + xp[log2(m)] * estrin<n - m>(a + m, xp);
    }
  }

  Coefficients coefficients_{};
  Tables fwd_{};
  Tables bwd_{};
  Jet<Scalar> start_{};
  Jet<Scalar> end_{};
  Scalar t1_{0};
  Scalar t2_{1};
  Scalar inv_T_{1};
};

}  // namespace flatarm
