#pragma once
/// @file sequence.hpp
/// Via-point sequences: y0 at t0, then through via points (y_i, t_i), one boundary polynomial
/// per segment, evaluated by one generator with at most MaxSegments segments (no heap).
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

#include <cmath>
#include <cstdint>
#include <limits>

#include "flatarm/generator.hpp"
#include "flatarm/inverse.hpp"
#include "flatarm/min_time.hpp"
#include "flatarm/model.hpp"
#include "flatarm/polynomial.hpp"

namespace flatarm {

/// A via point: position y [rad] reached at time t [s]. t = NaN asks fill_min_times() for the
/// minimum-time segment into this point.
template <class Scalar>
struct Via {
  Scalar y{};
  Scalar t{std::numeric_limits<Scalar>::quiet_NaN()};
};

enum class ViaShape : std::uint8_t { Rest, Smooth };

enum class SequenceError : std::uint8_t {
  None = 0,
  NoSegments,       ///< count < 1
  TooManySegments,  ///< count > MaxSegments
  MissingTime,      ///< a via time is NaN (use fill_min_times first)
  Segment,          ///< segment `segment` failed to plan; see status
};

struct SequenceStatus {
  SequenceError error{SequenceError::None};
  Status status{};  ///< the failing segment's status (times not increasing: EmptyInterval)
  int segment{-1};
  constexpr bool ok() const noexcept { return error == SequenceError::None; }
};

constexpr const char* describe(SequenceError e) noexcept {
  switch (e) {
    case SequenceError::None: return "ok";
    case SequenceError::NoSegments: return "no via points";
    case SequenceError::TooManySegments: return "more via points than segments";
    case SequenceError::MissingTime: return "a via point has no time";
    case SequenceError::Segment: return "a segment failed to plan";
  }
  return "unknown";
}

template <class Scalar, int MaxSegments, int N = 4>
class Sequence {
  static_assert(MaxSegments >= 1, "at least one segment");

 public:
  using Polynomial = BoundaryPolynomial<Scalar, N>;
  using Boundary = typename Polynomial::Boundary;
  static constexpr int kMaxSegments = MaxSegments;

  /// Plans y0 at t0 through via[0..count-1]. On failure *this is unchanged.
  SequenceStatus plan(const Parameters<Scalar>& params, Scalar y0, Scalar t0, const Via<Scalar>* via,
                      int count, ViaShape shape = ViaShape::Rest) noexcept {
    SequenceStatus st{};
    if (count < 1 || via == nullptr) return {SequenceError::NoSegments, {}, -1};
    if (count > MaxSegments) return {SequenceError::TooManySegments, {}, -1};
    const ParamCheck check = validate(params);
    if (!check.ok()) return {SequenceError::Segment, {Result::InvalidParameter, check}, -1};
    for (int i = 0; i < count; ++i)
      if (std::isnan(via[i].t)) return {SequenceError::MissingTime, {}, i};

    std::array<Polynomial, MaxSegments> segs{};
    Boundary from = at_rest<Scalar, N>(y0);
    Scalar t_from = t0;
    for (int i = 0; i < count; ++i) {
      Boundary to = at_rest<Scalar, N>(via[i].y);
      if (shape == ViaShape::Smooth && i + 1 < count)
        to[1] = smooth_velocity(y_at(i - 1, y0, via), t_at(i - 1, t0, via), via[i], via[i + 1]);
      const Result r = segs[i].build(from, to, t_from, via[i].t);
      if (r != Result::Ok) return {SequenceError::Segment, {r, {}}, i};
      from = to;
      t_from = via[i].t;
    }
    segs_ = segs;
    count_ = count;
    model_ = Model<Scalar>::from(params);
    return st;
  }

  /// The feed-forward at t: the segment containing t (a joint belongs to the earlier segment).
  Phase sample(Scalar t, Sample<Scalar>& out) const noexcept {
    out.t = t;
    int lo = 0, hi = count_ - 1;
    while (lo < hi) {  // first segment whose end is >= t; bounded by log2(MaxSegments) steps
      const int mid = (lo + hi) / 2;
      if (segs_[mid].t2() < t)
        lo = mid + 1;
      else
        hi = mid;
    }
    out.phase = segs_[lo].evaluate(t, out.y);
    // Before/After only outside the whole sequence (a segment's own phase says less).
    if ((out.phase == Phase::Before && lo > 0) || (out.phase == Phase::After && lo < count_ - 1))
      out.phase = Phase::Moving;
    inverse(model_, out.y, out.x);
    return out.phase;
  }

  int segments() const noexcept { return count_; }
  const Polynomial& segment(int i) const noexcept { return segs_[i]; }
  Scalar t_start() const noexcept { return segs_[0].t1(); }
  Scalar t_end() const noexcept { return segs_[count_ - 1].t2(); }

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
  Model<Scalar> model_{Model<Scalar>::from(Parameters<Scalar>::table1())};
};

/// Fills every missing via time (NaN) with the minimum-time rest-to-rest segment under the
/// limits (times that are given are kept, as absolute times). Not real-time (see min_time.hpp).
/// Returns the first failing segment's result in `failed` (-1 when all are Ok).
template <class Scalar>
MinTimeStatus fill_min_times(const Parameters<Scalar>& params, const Limits<Scalar>& limits, Scalar y0,
                             Scalar t0, Via<Scalar>* via, int count, int& failed,
                             const MinTimeOptions& opt = {}) noexcept {
  failed = -1;
  Scalar y_prev = y0, t_prev = t0;
  for (int i = 0; i < count; ++i) {
    if (std::isnan(via[i].t)) {
      const MinTime<Scalar> mt = min_time_rest_to_rest<Scalar>(params, y_prev, via[i].y, limits, opt);
      if (!mt.ok()) {
        failed = i;
        return mt.status;
      }
      via[i].t = t_prev + mt.duration;
    }
    y_prev = via[i].y;
    t_prev = via[i].t;
  }
  return MinTimeStatus::Ok;
}

}  // namespace flatarm
