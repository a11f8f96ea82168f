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
template <class Scalar>
struct MotionState {
  Scalar theta{};       ///< motor angle
  Scalar theta_dot{};   ///< motor rate
  Scalar alpha{};       ///< joint deflection
  Scalar alpha_dot{};   ///< deflection rate
  Scalar theta_ddot{};  ///< motor acceleration
  Scalar alpha_ddot{};  ///< deflection acceleration
  Scalar torque{};      ///< motor-side torque tau (after the gearbox)
  Scalar current{};     ///< armature current i
  Scalar voltage{};     ///< motor voltage V (the feed-forward input)
};

/// sgn with sgn(0) = 0: at rest the Coulomb term vanishes (static friction holds).
template <class Scalar>
constexpr Scalar sgn(Scalar v) noexcept {
  return Scalar((Scalar(0) < v) - (v < Scalar(0)));
}

/// Writes the states and inputs that make the arm follow the jet y.
/// @see Eq. (9) (theta, theta', alpha, alpha'; the paper's sign of the JL term in theta' is
///      wrong) and Eq. (10) (V; two y' there must read y'', and A1 = b/Jh, A2 = fc/Jh).
template <class Scalar>
inline void inverse(const Model<Scalar>& md, const Jet<Scalar>& y, MotionState<Scalar>& x) noexcept {
  using std::cos;
  using std::sin;
  const Scalar s = sin(y[0]);
  const Scalar c = cos(y[0]);
  // alpha and its derivatives from JL y'' + Ks alpha - mgh sin y = 0.
  const Scalar spring = md.mgh * s - md.JL * y[2];  // = Ks alpha
  x.alpha = spring * md.inv_Ks;
  x.alpha_dot = (md.mgh * c * y[1] - md.JL * y[3]) * md.inv_Ks;
  x.alpha_ddot = (md.mgh * (c * y[2] - s * y[1] * y[1]) - md.JL * y[4]) * md.inv_Ks;
  x.theta = y[0] - x.alpha;
  x.theta_dot = y[1] - x.alpha_dot;
  x.theta_ddot = y[2] - x.alpha_ddot;
  // Motor equation solved for tau.
  x.torque = md.Jh * x.theta_ddot - spring + md.b * x.theta_dot + md.fc * sgn(x.theta_dot);
  x.current = x.torque * md.amps_per_nm;
  x.voltage = md.Rm * x.current + md.k_emf * x.theta_dot;
}

}  // namespace flatarm
