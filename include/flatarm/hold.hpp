#pragma once
/// @file hold.hpp
/// The sample to hold over one control period [t_k, t_k + T): a digital controller writes the
/// voltage once per period and the amplifier holds it (zero-order hold), so the value that
/// matters is the one that best represents the whole period, not the feed-forward at t_k.
///
/// Evaluating at t_k is one period late on average (an O(T) error in the applied impulse) and,
/// on a rest-to-rest move, gives the first period 0 V of Coulomb compensation: the term switches
/// on just after t1. The midpoint is the one-point quadrature of the period's average, O(T^2);
/// the two-point Gauss average is O(T^4) where the voltage is smooth. docs/tracking.md lists
/// what each leaves on the plant.

#include <cmath>
#include <cstdint>

#include "flatarm/feedforward.hpp"
#include "flatarm/inverse.hpp"

namespace flatarm {

/// Which value is held over [t_k, t_k + T).
enum class HoldRule : std::uint8_t {
  Start = 0,   ///< the sample at t_k (what a naive loop holds)
  Middle = 1,  ///< the sample at t_k + T/2 (default: one evaluation)
  Average = 2  ///< the states at the midpoint; the inputs averaged at the two Gauss points
};

/// The single link's inputs (torque, current, voltage) of `out` replaced by the mean of a and b.
template <class Scalar>
inline void hold_average_inputs(const MotionState<Scalar>& a, const MotionState<Scalar>& b,
                                MotionState<Scalar>& out) noexcept {
  const Scalar half = Scalar(0.5);
  out.torque = half * (a.torque + b.torque);
  out.current = half * (a.current + b.current);
  out.voltage = half * (a.voltage + b.voltage);
}

/// The sample to hold over [t_k, t_k + T) by `rule`, written into out; out.t is the time the
/// states belong to (t_k or t_k + T/2). Works for any FeedForward; HoldRule::Average needs a
/// hold_average_inputs() overload for the arm's State (the single link has one). Returns
/// out.phase; a non-finite or non-positive T yields Phase::InvalidTime.
template <class FF>
inline Phase sample_hold(const FF& ff, typename FF::Scalar t_k, typename FF::Scalar T,
                         typename FF::SampleType& out, HoldRule rule = HoldRule::Middle) noexcept {
  using Scalar = typename FF::Scalar;
  if (!(T > Scalar(0)) || !std::isfinite(T)) {
    ff.sample(t_k, out);
    out.phase = Phase::InvalidTime;
    return out.phase;
  }
  if (rule == HoldRule::Start) return ff.sample(t_k, out);
  const Scalar half = Scalar(0.5) * T;
  const Phase phase = ff.sample(t_k + half, out);
  if (rule == HoldRule::Average) {
    // Gauss-Legendre nodes at the midpoint -+ T/(2 sqrt 3).
    const Scalar d = half * Scalar(0.57735026918962576451);
    typename FF::SampleType a{}, b{};
    ff.sample(t_k + half - d, a);
    ff.sample(t_k + half + d, b);
    hold_average_inputs(a.x, b.x, out.x);
  }
  return phase;
}

}  // namespace flatarm
