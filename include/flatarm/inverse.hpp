#pragma once
/// @file inverse.hpp
/// The flatness inverse: states and inputs of the arm from the flat output y = theta + alpha
/// and its first four derivatives, in closed form.
/// @see Eq. (9), (10), with the errata listed in README.md ("Errata").
///
/// Plant (Eq. (3) with the motor equation):
///   link:  JL (theta'' + alpha'') + Ks alpha - m g h sin(theta + alpha) = 0
///   motor: Jh theta'' - Ks alpha = tau - b theta' - fc sgn(theta')
///   amplifier: V = Rm i + Kg Km theta',  tau = eta_g eta_m Kg Km i
/// The link equation in y gives alpha = (mgh sin y - JL y'')/Ks directly; differentiating it
/// gives alpha', alpha''; theta = y - alpha; the motor equation then gives tau, and tau gives V.
/// tools/derivation/inverse.py derives the same with SymPy and checks the paper's Eq. (10).

#include <cmath>

#include "flatarm/jet.hpp"
#include "flatarm/model.hpp"

namespace flatarm {

/// States, accelerations and inputs at one instant. SI units (rad, rad/s, N m, A, V).
/// No default member initialisers: inverse() writes every member, and a control cycle should
/// not pay for zeroing what it overwrites; `MotionState<S> x{}` value-initialises (zeros) it
/// where a caller wants that. V is Scalar, or an Eigen array of samples in the batch evaluator.
template <class V>
struct MotionState {
  V theta;       ///< motor angle
  V theta_dot;   ///< motor rate
  V alpha;       ///< joint deflection
  V alpha_dot;   ///< deflection rate
  V theta_ddot;  ///< motor acceleration
  V alpha_ddot;  ///< deflection acceleration
  V torque;      ///< motor-side torque tau (after the gearbox)
  V current;     ///< armature current i
  V voltage;     ///< motor voltage V (the feed-forward input)
};

/// sgn with sgn(0) = 0: at rest the Coulomb term vanishes (static friction holds).
template <class Scalar>
constexpr Scalar sgn(Scalar v) noexcept {
  return Scalar((Scalar(0) < v) - (v < Scalar(0)));
}

namespace detail {

/// fc sgn(v) on one value: a select (cheaper than sgn's compare-convert-multiply, and it is on
/// the critical path). batch.hpp specialises it for Eigen arrays and vectors.
template <class V>
struct Coulomb {
  template <class Scalar>
  static void term(const V& v, Scalar fc, V& out) noexcept {
    out = v > Scalar(0) ? fc : (v < Scalar(0) ? -fc : Scalar(0));
  }
};

}  // namespace detail

/// The flatness inverse on values of type V (Scalar for one sample, an Eigen array block for
/// many): the one kernel behind inverse(), Generator::sample, the batch evaluator and the C
/// API. s and c are sin y and cos y, computed by the caller (vectorised in the batch).
/// @see Eq. (9) (theta, theta', alpha, alpha'; the paper's sign of the JL term in theta' is
///      wrong) and Eq. (10) (V; two y' there must read y'', and A1 = b/Jh, A2 = fc/Jh).
template <class V, class Scalar>
inline void inverse_kernel(const Model<Scalar>& md, const V& y0, const V& y1, const V& y2, const V& y3,
                           const V& y4, const V& s, const V& c, MotionState<V>& x) noexcept {
  // Products that do not need sin/cos are formed first, so that few dependent operations
  // follow sin/cos (that chain is the sample's latency).
  const Scalar A = md.alpha_per_sin, B = md.alpha_per_yddot;  // alpha = A sin y - B y''
  const V Ay1 = A * y1, Ay2 = A * y2, Ay1y1 = Ay1 * y1;
  // alpha and its derivatives from JL y'' + Ks alpha - mgh sin y = 0.
  const V spring = md.mgh * s - md.JL * y2;  // = Ks alpha
  x.alpha = spring * md.inv_Ks;
  x.alpha_dot = c * Ay1 - B * y3;
  x.alpha_ddot = (c * Ay2 - s * Ay1y1) - B * y4;
  x.theta = y0 - x.alpha;
  x.theta_dot = y1 - x.alpha_dot;
  x.theta_ddot = y2 - x.alpha_ddot;
  // Motor equation solved for tau.
  V coulomb;  // an out-parameter: a vector V returned by value would change the ABI
  detail::Coulomb<V>::term(x.theta_dot, md.fc, coulomb);
  x.torque = (md.Jh * x.theta_ddot + (md.b * x.theta_dot - spring)) + coulomb;
  x.current = x.torque * md.amps_per_nm;
  x.voltage = md.volts_per_nm * x.torque + md.k_emf * x.theta_dot;
}

/// Writes the states and inputs that make the arm follow the jet y.
template <class Scalar>
inline void inverse(const Model<Scalar>& md, const Jet<Scalar>& y, MotionState<Scalar>& x) noexcept {
  using std::cos;
  using std::sin;
  // Read the jet element by element: it has usually just been stored, and loading it back in
  // pairs would miss store-to-load forwarding.
  const Scalar y0 = y[0], y1 = y[1], y2 = y[2], y3 = y[3], y4 = y[4];
  inverse_kernel(md, y0, y1, y2, y3, y4, sin(y0), cos(y0), x);
}

template <class Scalar>
inline void Model<Scalar>::inverse(const Flat& y, State& x) const noexcept {
  ::flatarm::inverse(*this, y, x);
}

template <class Scalar>
inline Scalar Model<Scalar>::motor_rate(const State& x, int /*j*/) noexcept {
  return x.theta_dot;
}

}  // namespace flatarm
