#pragma once
/// @file min_time.hpp
/// The shortest duration of a move whose feed-forward respects |V|, |tau|, |alpha|, |i| limits
/// at every instant of the move.
///
/// Feasibility of one duration T (check_duration): the move is cut into cells, each bounded by
/// cell_bound() (limits.hpp) - a guaranteed upper bound, so "feasible" is never wrong. The
/// actual values at the cell midpoints are computed on the way; if one exceeds a limit, T is
/// certainly infeasible. If neither (bound over, samples under), the grid is refined.
///
/// Bracketing: feasibility is not monotone in T (the gravity holding torque and the Coulomb
/// friction are needed at any speed; with non-rest boundary conditions a long move overshoots).
/// So the search scans T upwards on a geometric grid t_min * ratio^k up to t_max and takes the
/// first feasible point; the previous grid point is infeasible, and bisection (which always
/// keeps an [infeasible, feasible] pair) narrows that bracket to the tolerance. The answer is
/// feasible, and a duration at most `tolerance` shorter is infeasible (certified by a sample
/// when `lower_certified`). Feasible islands narrower than one scan step would be missed.
/// Bounded work: at most scan + bisection + refinement steps, all fixed by the options.
///
/// Computes in double whatever Scalar is; no allocation, no exceptions; not meant per cycle.

#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>

#include "flatarm/jet.hpp"
#include "flatarm/limits.hpp"
#include "flatarm/model.hpp"
#include "flatarm/parameters.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

struct MinTimeOptions {
  double t_min{1e-3};      ///< shortest duration tried [s]
  double t_max{1e3};       ///< longest duration tried [s]
  double ratio{1.25};      ///< scan step (geometric)
  double tolerance{5e-3};  ///< relative width of the final bracket (0.5 %: well within 1 %)
  int cells{1024};         ///< initial cells per move
  int max_cells{65536};    ///< refinement stops here (then "unknown" counts as infeasible)
};

/// Verdict on one duration.
enum class Verdict : std::uint8_t { Feasible, Infeasible, Unknown };

struct DurationCheck {
  Verdict verdict{Verdict::Unknown};
  Quantity quantity{Quantity::None};  ///< the limit most exceeded (by the bound or a sample)
  double bound_ratio{0};              ///< max over quantities of bound / limit
  double sample_ratio{0};             ///< max over quantities of sampled value / limit
  int cells{0};                       ///< cells of the last grid used
};

template <class Scalar>
struct MinTime {
  Status status{};                    ///< Result::Ok, or why no duration is returned
  Scalar duration{};                  ///< shortest feasible duration found [s]
  Scalar lower{};                     ///< an infeasible duration just below (0 if t_min was feasible)
  bool lower_certified{false};        ///< lower violates a limit at an actual sample (not only the bound)
  Quantity limiting{Quantity::None};  ///< the limit that stops a shorter move (or the violated one)
  double ratio{0};                    ///< bound/limit at `duration` (Ok) or the least violation (infeasible)
  int evaluations{0};                 ///< durations checked
  constexpr bool ok() const noexcept { return status.ok(); }
};

namespace detail {

/// y^(k)(t), k = 0..9 at normalised delta, from y = sum c_j delta^j on a move of length T.
template <int N>
inline void cell_jet(const std::array<double, 2 * N + 2>& c, double delta, double inv_T,
                     double (&d)[kCellJet]) noexcept {
  constexpr int deg = 2 * N + 1;
  static_assert(deg < kCellJet, "cell_bound's Taylor series is exact only up to degree 9 (N <= 4)");
  double scale = 1;
  for (int k = 0; k < kCellJet; ++k) {
    double acc = 0;
    for (int j = deg; j >= k; --j) acc = acc * delta + falling(j, k) * c[j];
    d[k] = k <= deg ? acc * scale : 0;
    scale *= inv_T;
  }
}

}  // namespace detail

/// Checks one polynomial (already built in double) against the limits on `cells` cells.
/// Feasible: the guaranteed bound holds everywhere; Infeasible: a midpoint sample violates;
/// Unknown: neither. `slack` (relative) absorbs the round-off of the bound itself.
template <int N>
inline DurationCheck check_polynomial(const Model<double>& md, const BoundaryPolynomial<double, N>& poly,
                                      const Limits<double>& lim, int cells) noexcept {
  constexpr double slack = 1e-12;
  const double T = poly.duration();
  const double inv_T = 1.0 / T;
  const double r = 0.5 * T / cells;
  DurationCheck out{};
  out.cells = cells;
  Magnitudes<double> peak_bound{}, peak_sample{};
  bool finite = true;  // std::fmax drops NaN: a NaN bound must not pass as feasible
  for (int i = 0; i < cells; ++i) {
    double d[kCellJet];
    const double delta = (i + 0.5) / cells;
    detail::cell_jet<N>(poly.coefficients(), delta, inv_T, d);
    // The low orders from the polynomial's own evaluation: it expands the second half about
    // t2, so small end velocities (the Coulomb sign) keep their relative accuracy.
    Jet<double> low{};
    poly.evaluate(poly.t1() + delta * T, low);
    for (int k = 0; k <= kJetOrder; ++k) d[k] = low[k];
    Magnitudes<double> mid{};
    const Magnitudes<double> b = cell_bound(md, d, r, mid);
    for (int k = 1; k <= kQuantityCount; ++k) {
      const Quantity q = static_cast<Quantity>(k);
      finite = finite && std::isfinite(b[q]) && std::isfinite(mid[q]);
      peak_bound[q] = std::fmax(peak_bound[q], b[q]);
      peak_sample[q] = std::fmax(peak_sample[q], mid[q]);
    }
  }
  const double keep = 1 - slack;
  const Limits<double> tight{lim.voltage * keep, lim.torque * keep, lim.deflection * keep,
                             lim.current * keep};
  const Quantity qs = worst(peak_sample, lim, out.sample_ratio);
  const Quantity qb = worst(peak_bound, tight, out.bound_ratio);
  if (qs != Quantity::None) {
    out.verdict = Verdict::Infeasible;
    out.quantity = qs;
  } else if (qb != Quantity::None) {
    out.verdict = Verdict::Unknown;
    out.quantity = qb;
  } else {
    out.verdict = Verdict::Feasible;
  }
  if (!finite && out.verdict == Verdict::Feasible) out.verdict = Verdict::Unknown;
  return out;
}

/// Checks the move from -> to in duration T, refining the grid (x4) while the verdict is
/// Unknown, up to opt.max_cells. Unknown at the finest grid is reported as Unknown.
template <int N>
inline DurationCheck check_duration(const Model<double>& md, const BoundaryJet<double, N>& from,
                                    const BoundaryJet<double, N>& to, double T, const Limits<double>& lim,
                                    const MinTimeOptions& opt) noexcept {
  BoundaryPolynomial<double, N> poly;
  DurationCheck out{};
  if (poly.build(from, to, 0.0, T) != Result::Ok) return out;  // Unknown: treated as infeasible
  for (int cells = opt.cells;; cells *= 4) {
    out = check_polynomial<N>(md, poly, lim, cells);
    if (out.verdict != Verdict::Unknown || cells > opt.max_cells / 4) return out;
  }
}

/// The shortest duration for the move from -> to under the limits. See the file comment.
template <class Scalar, int N = 4>
MinTime<Scalar> min_time(const Parameters<Scalar>& params, const BoundaryJet<Scalar, N>& from_s,
                         const BoundaryJet<Scalar, N>& to_s, const Limits<Scalar>& lim_s,
                         const MinTimeOptions& opt = {}) noexcept {
  MinTime<Scalar> out{};
  Model<double> md{};
  // The model of the double cast; the Scalar one must be valid too (a float model can overflow
  // where the double one does not).
  Model<Scalar> md_s{};
  if (const Status st = Model<Scalar>::make(params, md_s); !st.ok()) {
    out.status = st;
    return out;
  }
  if (const Status st = Model<double>::make(params.template cast<double>(), md); !st.ok()) {
    out.status = st;
    return out;
  }
  if (!lim_s.valid()) {
    out.status = {Result::InvalidLimits};
    return out;
  }
  if (!(opt.t_min > 0) || !(opt.t_max > opt.t_min) || !std::isfinite(opt.t_max) || !(opt.ratio > 1.001) ||
      !(opt.tolerance > 1e-9) || !(opt.tolerance < opt.ratio - 1) || opt.cells < 1 ||
      opt.max_cells < opt.cells || opt.max_cells > (1 << 24)) {
    out.status = {Result::InvalidOptions};
    return out;
  }
  BoundaryJet<double, N> from{}, to{};
  for (int k = 0; k <= N; ++k) {
    from[k] = double(from_s[k]);
    to[k] = double(to_s[k]);
    if (!std::isfinite(from[k]) || !std::isfinite(to[k])) {
      out.status = {Result::NonFiniteBoundary};
      return out;
    }
  }
  const Limits<double> lim{double(lim_s.voltage), double(lim_s.torque), double(lim_s.deflection),
                           double(lim_s.current)};

  // The boundary states are the same for every T (for N < 4 the higher derivatives there are
  // not fixed, so only the scan judges them).
  for (const auto* b : {&from, &to}) {
    if (N < kJetOrder) break;
    Jet<double> jet{};
    for (int k = 0; k <= kJetOrder && k <= N; ++k) jet[k] = (*b)[k];
    MotionState<double> x{};
    inverse(md, jet, x);
    double ratio = 0;
    const Quantity q = worst(magnitudes(x), lim, ratio);
    if (q != Quantity::None) {
      out.status = {Result::InfeasibleAtBoundary};
      out.limiting = q;
      out.ratio = ratio;
      return out;
    }
  }

  // Scan upwards for the first feasible duration.
  const int steps = static_cast<int>(std::ceil(std::log(opt.t_max / opt.t_min) / std::log(opt.ratio)));
  double lo = 0, hi = 0;
  DurationCheck at_lo{};
  double least = std::numeric_limits<double>::infinity();
  Quantity least_q = Quantity::None;
  for (int k = 0; k <= steps; ++k) {
    const double T = k == steps ? opt.t_max : opt.t_min * std::pow(opt.ratio, k);
    const DurationCheck c = check_duration<N>(md, from, to, T, lim, opt);
    ++out.evaluations;
    if (c.verdict == Verdict::Feasible) {
      hi = T;
      break;
    }
    lo = T;
    at_lo = c;
    if (c.bound_ratio < least) {
      least = c.bound_ratio;
      least_q = c.quantity;
    }
  }
  if (hi == 0) {
    out.status = {Result::InfeasibleInRange};
    out.limiting = least_q;
    out.ratio = least;
    return out;
  }
  // Bisection (geometric) of [lo infeasible, hi feasible].
  if (lo > 0) {
    while (hi / lo - 1 > opt.tolerance) {
      const double mid = std::sqrt(lo * hi);
      const DurationCheck c = check_duration<N>(md, from, to, mid, lim, opt);
      ++out.evaluations;
      if (c.verdict == Verdict::Feasible) {
        hi = mid;
      } else {
        lo = mid;
        at_lo = c;
      }
    }
  }
  const DurationCheck at_hi = check_duration<N>(md, from, to, hi, lim, opt);
  ++out.evaluations;
  out.duration = Scalar(hi);
  out.lower = Scalar(lo);
  out.lower_certified = lo > 0 && at_lo.verdict == Verdict::Infeasible;
  out.limiting = at_lo.quantity;
  out.ratio = at_hi.bound_ratio;
  // Scalar rounding must not make the duration shorter than the checked one.
  if (double(out.duration) < hi)
    out.duration = std::nextafter(out.duration, std::numeric_limits<Scalar>::infinity());
  return out;
}

/// Rest-to-rest convenience.
template <class Scalar, int N = 4>
MinTime<Scalar> min_time_rest_to_rest(const Parameters<Scalar>& params, Scalar y1, Scalar y2,
                                      const Limits<Scalar>& lim, const MinTimeOptions& opt = {}) noexcept {
  return min_time<Scalar, N>(params, at_rest<Scalar, N>(y1), at_rest<Scalar, N>(y2), lim, opt);
}

}  // namespace flatarm
