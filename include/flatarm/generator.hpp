#pragma once
/// @file generator.hpp
/// Plan + inverse: the single-link feed-forward generator called once per control cycle, the
/// pair (boundary polynomial, single-link model) of feedforward.hpp.

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "flatarm/feedforward.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/model.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// One sample of the single-link feed-forward: y = theta + alpha and its derivatives, the
/// states and inputs from the inverse.
template <class Scalar>
using Sample = BasicSample<Scalar, Jet<Scalar>, MotionState<Scalar>>;

namespace detail {

/// sum_k (k+r)!/k! over the terms of derivative r's table: |y^(r)| <= this max_k |c_k| T^-r.
template <class Scalar, int N>
constexpr std::array<Scalar, kJetOrder + 1> derivative_sums() noexcept {
  std::array<Scalar, kJetOrder + 1> out{};
  for (int r = 0; r <= kJetOrder; ++r)
    for (int k = 0; k + r <= 2 * N + 1; ++k) out[r] += kPlanConstants<Scalar, N>.derivative[r][k];
  return out;
}

/// The inverse (inverse.hpp) applied to magnitude bounds Y[r] >= |y^(r)|, with |sin|, |cos| <= 1
/// and every term's magnitude added: each result bounds the matching intermediate of the actual
/// inverse. Every term is >= 0, so the sum is finite exactly when each term is.
template <class Scalar>
constexpr Scalar inverse_bound(const Model<Scalar>& md, const Scalar (&Y)[kJetOrder + 1]) noexcept {
  const Scalar A = std::fabs(md.alpha_per_sin), B = md.alpha_per_yddot;
  const Scalar Ay1 = A * Y[1];
  const Scalar spring = std::fabs(md.mgh) + md.JL * Y[2];
  const Scalar alpha = spring * md.inv_Ks;
  const Scalar alpha_dot = Ay1 + B * Y[3];
  const Scalar alpha_ddot = A * Y[2] + Ay1 * Y[1] + B * Y[4];
  const Scalar theta_dot = Y[1] + alpha_dot;
  const Scalar torque = md.Jh * (Y[2] + alpha_ddot) + md.b * theta_dot + spring + md.fc;
  const Scalar current = torque * md.amps_per_nm;
  const Scalar voltage = md.volts_per_nm * torque + md.k_emf * theta_dot;
  return Y[0] + alpha + current + voltage;
}

/// The largest of derivative_sums.
template <class Scalar, int N>
constexpr Scalar max_derivative_sum() noexcept {
  Scalar m = Scalar(0);
  for (const Scalar v : derivative_sums<Scalar, N>()) m = v > m ? v : m;
  return m;
}

/// K with max_k |c_k| <= K max_r max(|lo[r]|, |hi[r]|) for hermite_coefficients (triangle
/// inequality through its two steps: c_r = lo[r]/r!, then the Hermite inverse on the rest),
/// with 1 % to spare for round-off. The same K holds for the expansion about t2.
template <class Scalar, int N>
constexpr Scalar coefficient_bound() noexcept {
  double rhs[N + 1]{};
  for (int r = 0; r <= N; ++r) {
    rhs[r] = 1;
    for (int k = r; k <= N; ++k) rhs[r] += falling(k, r) / factorial(k);
  }
  double K = 1;
  for (int j = 0; j <= N; ++j) {
    double s = 0;
    for (int r = 0; r <= N; ++r) {
      const double h = kHermiteInverse<N>.a[j][r];
      s += (h < 0 ? -h : h) * rhs[r];
    }
    K = s > K ? s : K;
  }
  return Scalar(K * 1.01);
}

}  // namespace detail

namespace detail {
template <class Scalar, int N>
Result feedforward_range_exact(const Model<Scalar>& md, const std::array<Scalar, 2 * N + 2>& c,
                               Scalar inv_T) noexcept;
}  // namespace detail

/// Result::Ok when every intermediate of the inverse stays finite over the whole polynomial
/// (and its held end jets), else FeedForwardOutOfRange. Why it is enough: on delta in [0, 1],
/// |y^(r)| <= sum_k |c_{k+r}| (k+r)!/k! T^-r, and detail::inverse_bound of these bounds each
/// intermediate of the inverse, so finite bounds mean a finite feed-forward. A cheap, looser
/// bound (max_k |c_k| for every coefficient) settles the usual case; the term-wise one decides
/// near the range's end, so only moves within a modest factor of overflow are refused.
template <class Scalar, int N>
constexpr Result feedforward_range(const Model<Scalar>& md, const std::array<Scalar, 2 * N + 2>& c,
                                   Scalar inv_T) noexcept {
  constexpr int deg = 2 * N + 1;
  constexpr std::array<Scalar, kJetOrder + 1> sums = detail::derivative_sums<Scalar, N>();
  Scalar M = Scalar(0);
  for (int k = 0; k <= deg; ++k) M = std::fabs(c[k]) > M ? std::fabs(c[k]) : M;  // c is finite here
  Scalar Y[kJetOrder + 1]{};
  Scalar inv_Tr = Scalar(1);
  for (int r = 0; r <= kJetOrder; ++r) {
    // cppcheck-suppress containerOutOfBounds ; sums has kJetOrder + 1 entries
    Y[r] = M * sums[r] * inv_Tr;
    inv_Tr *= inv_T;
  }
  if (std::isfinite(detail::inverse_bound(md, Y))) return Result::Ok;
  return detail::feedforward_range_exact<Scalar, N>(md, c, inv_T);
}

namespace detail {

/// feedforward_range's term-wise bound, for moves near the range's end (rare: kept out of line,
/// so that the usual plan stays small).
template <class Scalar, int N>
[[gnu::cold, gnu::noinline]] Result feedforward_range_exact(const Model<Scalar>& md,
                                                            const std::array<Scalar, 2 * N + 2>& c,
                                                            Scalar inv_T) noexcept {
  constexpr int deg = 2 * N + 1;
  Scalar Y[kJetOrder + 1]{};
  Scalar inv_Tr = Scalar(1);
  constexpr const auto& pc = detail::kPlanConstants<Scalar, N>;
  inv_Tr = Scalar(1);
  for (int r = 0; r <= kJetOrder; ++r) {
    Scalar acc = Scalar(0);
    for (int k = 0; k + r <= deg; ++k) acc += std::fabs(c[k + r]) * (pc.derivative[r][k] * inv_Tr);
    Y[r] = acc;
    inv_Tr *= inv_T;
  }
  // A derivative bound that overflows is the polynomial's tables (y^(r) itself), not the inverse.
  if (!std::isfinite(Y[0] + Y[1] + Y[2] + Y[3] + Y[4])) return Result::PolynomialOutOfRange;
  return std::isfinite(detail::inverse_bound(md, Y)) ? Result::Ok : Result::FeedForwardOutOfRange;
}

}  // namespace detail

/// Rest-to-rest or general boundary-value feed-forward for the vertical flexible-joint arm.
/// Real-time: no allocation, no exceptions, no RTTI, no I/O; plan() does all the work that
/// does not depend on t, sample() is noexcept and branch-light.
template <class Scalar, int N = 4>
class Generator : public FeedForward<BoundaryPolynomial<Scalar, N>, Model<Scalar>> {
  using Base = FeedForward<BoundaryPolynomial<Scalar, N>, Model<Scalar>>;
  using Base::arm_;
  using Base::trajectory_;

 public:
  using Polynomial = BoundaryPolynomial<Scalar, N>;
  using Boundary = typename Polynomial::Boundary;

  /// Validates the parameters, the quantities derived from them, the boundary conditions and
  /// the times, and builds the polynomial: the one validation of a plan (the CLI and the C
  /// API report this Status). Parameters bit for bit those of the last plan made from
  /// parameters reuse its model: they were validated then, and the model is a function of
  /// them, so replanning on the same arm costs the polynomial alone. On failure *this is
  /// unchanged.
  Status plan(const Parameters<Scalar>& params, const Boundary& from, const Boundary& to, Scalar t1,
              Scalar t2) noexcept {
    if constexpr (kReuse) {
      if (reuse_.current && same_bits(params, reuse_.params)) return plan_polynomial(arm_, from, to, t1, t2);
    }
    Model<Scalar> md{};
    const Status st = Model<Scalar>::make(params, md);
    if (!st.ok()) return st;
    const Status sp = plan_polynomial(md, from, to, t1, t2);
    if (!sp.ok()) return sp;
    arm_ = md;
    if constexpr (kReuse) reuse_.params = params, reuse_.current = true;
    return sp;
  }

  /// The same with a model made before (Model::make): replanning keeps the model this way.
  Status plan(const Model<Scalar>& md, const Boundary& from, const Boundary& to, Scalar t1,
              Scalar t2) noexcept {
    const Status st = plan_polynomial(md, from, to, t1, t2);
    if (!st.ok()) return st;
    if (&md != &arm_) {
      arm_ = md;
      if constexpr (kReuse) reuse_.current = false;  // the model need no longer be reuse_.params
    }
    return st;
  }

  Status plan_rest_to_rest(const Parameters<Scalar>& params, Scalar y1, Scalar y2, Scalar t1,
                           Scalar t2) noexcept {
    return plan(params, at_rest<Scalar, N>(y1), at_rest<Scalar, N>(y2), t1, t2);
  }

  /// Builds `poly` and checks the feed-forward's range under `md` (the checks of plan());
  /// on failure `poly` may have been built (callers pass a scratch polynomial).
  static Status build(const Model<Scalar>& md, Polynomial& poly, const Boundary& from, const Boundary& to,
                      Scalar t1, Scalar t2, bool check_range = true) noexcept {
    Result r = poly.build(from, to, t1, t2);
    if (r == Result::NonFiniteBoundary) {
      // build() says so also when finite boundaries overflow its tables: name that.
      bool finite = true;
      for (int k = 0; k <= N; ++k) finite = finite && std::isfinite(from[k]) && std::isfinite(to[k]);
      if (finite) r = Result::PolynomialOutOfRange;
    }
    if (r == Result::Ok && check_range)
      r = detail::feedforward_range_exact<Scalar, N>(md, poly.coefficients(), Scalar(1) / poly.duration());
    return {r};
  }

  Generator() noexcept : Base(Polynomial{}, Model<Scalar>::from(Parameters<Scalar>::table1())) {}

  const Polynomial& polynomial() const noexcept { return trajectory_; }
  const Model<Scalar>& model() const noexcept { return arm_; }

 private:
  /// Builds the polynomial for model md (the range check needs it); trajectory_ changes only
  /// on success. Usually a cheap bound settles the range before building, and the polynomial
  /// is built in place (build() leaves it unchanged on failure). Else it is built aside and
  /// checked exactly first. One build call either way (code size on a microcontroller).
  Status plan_polynomial(const Model<Scalar>& md, const Boundary& from, const Boundary& to, Scalar t1,
                         Scalar t2) noexcept {
    const bool in_range = clearly_in_range(md, from, to, t1, t2);
    Scratch scratch;
    Polynomial* target = in_range ? &trajectory_ : new (&scratch.poly) Polynomial();
    const Status st = build(md, *target, from, to, t1, t2, !in_range);
    if (!st.ok()) return st;
    if (!in_range) trajectory_ = *target;
    return {};
  }

  /// a and b have the same bits in every field (so the same model; NaN never matches, and
  /// params_ holds only validated values).
  /// Called only where kReuse holds, so Scalar is float or double.
  static bool same_bits(const Parameters<Scalar>& a, const Parameters<Scalar>& b) noexcept {
    using Bits = std::conditional_t<sizeof(Scalar) == 8, std::uint64_t, std::uint32_t>;
    static_assert(sizeof(Bits) == sizeof(Scalar), "model reuse is for float and double");
    Bits diff = 0;
    auto bits = [](Scalar v) noexcept {
      Bits u;
      std::memcpy(&u, &v, sizeof u);
      return u;
    };
#define FLATARM_FIELD_DIFF(name, def, unit, text, rule) diff |= bits(a.name) ^ bits(b.name);
    FLATARM_PARAMETER_FIELDS(FLATARM_FIELD_DIFF)
#undef FLATARM_FIELD_DIFF
    return diff == 0;
  }

  /// Storage for a polynomial, not initialised until used (the usual plan does not).
  union Scratch {
    // = default would be deleted (a member with a non-trivial constructor).
    // NOLINTNEXTLINE(modernize-use-equals-default)
    Scratch() noexcept {}
    Polynomial poly;
  };

  /// True when a cheap bound shows that the polynomial's tables and the feed-forward stay
  /// finite: then build() needs no range check after it and plan() builds in place. False for
  /// non-finite or empty inputs and near the range's end, where the exact check decides.
  /// The bound: every |c_k| <= K B (detail::coefficient_bound, B the largest scaled boundary
  /// value), so every |y^(r)| <= U = max(1, K S B max(1, 1/T)^4) (S the largest derivative
  /// sum), and each term of detail::inverse_bound is at most a model constant times U^2.
  /// Few dependent operations, so it costs little next to build().
  static bool clearly_in_range(const Model<Scalar>& md, const Boundary& from, const Boundary& to, Scalar t1,
                               Scalar t2) noexcept {
    constexpr Scalar KS = detail::coefficient_bound<Scalar, N>() * detail::max_derivative_sum<Scalar, N>();
    const Scalar T = t2 - t1;
    if (!(T > Scalar(0)) || !std::isfinite(T)) return false;
    // Selects, not std::fmax (a libm call without -ffinite-math-only); NaN is caught by `probe`.
    Scalar B = Scalar(0), probe = Scalar(0);
    for (int r = 0; r <= N; ++r) {
      const Scalar a = std::fabs(from[r]), b = std::fabs(to[r]);
      B = a > B ? a : B;
      B = b > B ? b : B;
      probe += (a + b) * Scalar(0);
    }
    // The scaled jets |y^(r)| T^r <= B max(1, T)^N, and the derivatives of the move scale with
    // max(1, 1/T)^4: both within g^max(N, 4), g = max(T, 1/T) >= 1.
    const Scalar inv_T = Scalar(1) / T;
    const Scalar g = T > inv_T ? T : inv_T;
    Scalar gp = Scalar(1);
    for (int k = 0; k < (N > kJetOrder ? N : kJetOrder); ++k) gp *= g;
    const Scalar Y = KS * B * gp;
    const Scalar U = Y > Scalar(1) ? Y : Scalar(1);
    // The inverse's terms per U^2 (see detail::inverse_bound) are the model's range_gain.
    return probe == Scalar(0) && std::isfinite(md.range_gain * U * U);
  }

  /// Model reuse is for hosts (where plan() is timed against a control cycle); the Cortex-M4F
  /// build keeps the flash it would cost and makes the model at every plan (same bits).
  static constexpr bool kReuse = Polynomial::kFastPlan;
  struct Reuse {
    Parameters<Scalar> params{};  ///< the parameters arm_ was made from, when current
    bool current{false};
  };
  struct NoReuse {};
  std::conditional_t<kReuse, Reuse, NoReuse> reuse_{};
};

using Generatord = Generator<double>;
using Generatorf = Generator<float>;

}  // namespace flatarm
