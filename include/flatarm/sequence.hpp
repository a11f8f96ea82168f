#pragma once
/// @file sequence.hpp
/// Via-point sequences: y0 at t0, then through via points (y_i, t_i), one boundary polynomial
/// per segment (PiecewisePolynomial, a trajectory), driven through the single-link model by
/// Sequence (a FeedForward), with at most MaxSegments segments (no heap).
///
/// Continuity: neighbouring segments are built from the same jet at their common via point, so
/// y is C^4 at every joint (y^(5) may jump; the inverse needs only y..y''''), and the voltage
/// is continuous there except for a Coulomb sign change.
///
/// Interior jets (ViaShape):
/// - Rest (default): every via point is a stop (all derivatives zero). Segments are then
///   independent, so per-segment minimum times under limits (fill_min_times) hold for the
///   whole sequence; it is the only shape for which they do.
/// - Smooth: the arm passes through with velocity v_i = harmonic mean of the neighbouring
///   chord slopes when they have the same sign, else 0 (Fritsch-Butland: monotone data give
///   a monotone-looking path, no overshoot at reversals); higher derivatives zero. Needs times.
/// The first and the last point are always at rest.

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "flatarm/feedforward.hpp"
#include "flatarm/generator.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm/model.hpp"
#include "flatarm/polynomial.hpp"
#include "flatarm/status.hpp"

namespace flatarm {

/// A via point: position y [rad] reached at time t [s]. t = NaN asks fill_min_times() for the
/// minimum-time segment into this point.
template <class Scalar>
struct Via {
  Scalar y{};
  Scalar t{std::numeric_limits<Scalar>::quiet_NaN()};
};

enum class ViaShape : std::uint8_t { Rest, Smooth };

/// The via-point trajectory: one boundary polynomial per segment (the trajectory concept,
/// trajectory.hpp); the joins are its breakpoints (y^(5) may jump there). Built by
/// Sequence::plan.
template <class ScalarT, int MaxSegments, int N = 4>
class PiecewisePolynomial {
  static_assert(MaxSegments >= 1, "at least one segment");
  static_assert(MaxSegments <= Status::kMaxSegment + 1, "more segments than Status can name");

 public:
  using Scalar = ScalarT;
  using Flat = Jet<Scalar>;
  using Polynomial = BoundaryPolynomial<Scalar, N>;
  using Boundary = typename Polynomial::Boundary;
  static constexpr int kMaxSegments = MaxSegments;

  /// Plans y0 at t0 through via[0..count-1] under the model `md` (Model::make), each segment
  /// checked as Generator::plan checks one. On failure *this is unchanged and the Status names
  /// the segment (0-based; -1 when no segment is to blame).
  Status build(const Model<Scalar>& md, Scalar y0, Scalar t0, const Via<Scalar>* via, int count,
               ViaShape shape = ViaShape::Rest) noexcept {
    if (count < 1 || via == nullptr) return {Result::NoSegments};
    if (count > MaxSegments) return {Result::TooManySegments};
    for (int i = 0; i < count; ++i)
      if (std::isnan(via[i].t)) return {Result::MissingTime, Field::none, static_cast<std::int16_t>(i)};

    std::array<Polynomial, MaxSegments> segs{};
    Boundary from = at_rest<Scalar, N>(y0);
    Scalar t_from = t0;
    for (int i = 0; i < count; ++i) {
      Boundary to = at_rest<Scalar, N>(via[i].y);
      if (shape == ViaShape::Smooth && i + 1 < count)
        to[1] = smooth_velocity(y_at(i - 1, y0, via), t_at(i - 1, t0, via), via[i], via[i + 1]);
      Status st = Generator<Scalar, N>::build(md, segs[i], from, to, t_from, via[i].t);
      if (!st.ok()) {
        st.segment = static_cast<std::int16_t>(i);
        return st;
      }
      from = to;
      t_from = via[i].t;
    }
    segs_ = segs;
    count_ = count;
    return {};
  }

  /// The jet at t from the segment containing t (a joint belongs to the earlier segment).
  Phase evaluate(Scalar t, Jet<Scalar>& out) const noexcept {
    int lo = 0, hi = count_ - 1;
    while (lo < hi) {  // first segment whose end is >= t; bounded by log2(MaxSegments) steps
      const int mid = (lo + hi) / 2;
      if (segs_[mid].t2() < t)
        lo = mid + 1;
      else
        hi = mid;
    }
    Phase phase = segs_[lo].evaluate(t, out);
    // Before/After only outside the whole sequence (a segment's own phase says less).
    if ((phase == Phase::Before && lo > 0) || (phase == Phase::After && lo < count_ - 1))
      phase = Phase::Moving;
    return phase;
  }

  Scalar t_start() const noexcept { return segs_[0].t1(); }
  Scalar t_end() const noexcept { return segs_[count_ - 1].t2(); }
  /// The joins between segments, ascending.
  int breakpoints(Scalar* out, int capacity) const noexcept {
    for (int i = 0; i + 1 < count_ && i < capacity; ++i) out[i] = segs_[i].t2();
    return count_ - 1;
  }

  int segments() const noexcept { return count_; }
  const Polynomial& segment(int i) const noexcept { return segs_[i]; }

 private:
  static Scalar y_at(int i, Scalar y0, const Via<Scalar>* via) noexcept { return i < 0 ? y0 : via[i].y; }
  static Scalar t_at(int i, Scalar t0, const Via<Scalar>* via) noexcept { return i < 0 ? t0 : via[i].t; }

  /// Harmonic mean of the chord slopes around via point b, 0 at a reversal (see file comment).
  static Scalar smooth_velocity(Scalar ya, Scalar ta, const Via<Scalar>& b, const Via<Scalar>& c) noexcept {
    const Scalar s1 = (b.y - ya) / (b.t - ta), s2 = (c.y - b.y) / (c.t - b.t);
    if (!(s1 * s2 > Scalar(0)) || !std::isfinite(s1) || !std::isfinite(s2)) return Scalar(0);
    return Scalar(2) * s1 * s2 / (s1 + s2);
  }

  std::array<Polynomial, MaxSegments> segs_{};
  int count_{1};
};

/// The via-point feed-forward: the piecewise trajectory driven through the single-link model.
template <class Scalar, int MaxSegments, int N = 4>
class Sequence : public FeedForward<PiecewisePolynomial<Scalar, MaxSegments, N>, Model<Scalar>> {
  using Base = FeedForward<PiecewisePolynomial<Scalar, MaxSegments, N>, Model<Scalar>>;
  using Base::arm_;
  using Base::trajectory_;

 public:
  using Trajectory = PiecewisePolynomial<Scalar, MaxSegments, N>;
  using Polynomial = typename Trajectory::Polynomial;
  using Boundary = typename Trajectory::Boundary;
  static constexpr int kMaxSegments = MaxSegments;

  Sequence() noexcept : Base(Trajectory{}, Model<Scalar>::from(Parameters<Scalar>::table1())) {}

  /// Plans y0 at t0 through via[0..count-1]. On failure *this is unchanged.
  Status plan(const Parameters<Scalar>& params, Scalar y0, Scalar t0, const Via<Scalar>* via, int count,
              ViaShape shape = ViaShape::Rest) noexcept {
    if (count < 1 || via == nullptr) return {Result::NoSegments};
    if (count > MaxSegments) return {Result::TooManySegments};
    Model<Scalar> md{};
    const Status st = Model<Scalar>::make(params, md);
    if (!st.ok()) return st;
    return plan(md, y0, t0, via, count, shape);
  }

  /// The same under a model made before (Model::make).
  Status plan(const Model<Scalar>& md, Scalar y0, Scalar t0, const Via<Scalar>* via, int count,
              ViaShape shape = ViaShape::Rest) noexcept {
    const Status st = trajectory_.build(md, y0, t0, via, count, shape);
    if (st.ok()) arm_ = md;
    return st;
  }

  int segments() const noexcept { return trajectory_.segments(); }
  const Polynomial& segment(int i) const noexcept { return trajectory_.segment(i); }
  const Model<Scalar>& model() const noexcept { return arm_; }
};

/// Fills every missing via time (NaN) with the minimum-time rest-to-rest segment under the
/// limits (times that are given are kept, as absolute times). Not real-time (see min_time.hpp).
/// On failure the Status names the first failing segment (0-based).
template <class Scalar>
Status fill_min_times(const Parameters<Scalar>& params, const Limits<Scalar>& limits, Scalar y0, Scalar t0,
                      Via<Scalar>* via, int count, const MinTimeOptions& opt = {}) noexcept {
  Scalar y_prev = y0, t_prev = t0;
  for (int i = 0; i < count; ++i) {
    if (std::isnan(via[i].t)) {
      const MinTime<Scalar> mt = min_time_rest_to_rest<Scalar>(params, y_prev, via[i].y, limits, opt);
      if (!mt.ok()) {
        Status st = mt.status;
        st.segment = static_cast<std::int16_t>(i);
        return st;
      }
      via[i].t = t_prev + mt.duration;
    }
    y_prev = via[i].y;
    t_prev = via[i].t;
  }
  return {};
}

}  // namespace flatarm
