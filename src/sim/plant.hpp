#pragma once
// The plant's equations of motion in each friction mode (internal to flatarm::sim).
//   link:  JL (theta'' + alpha'') + Ks alpha - m g h sin(theta + alpha) = 0
//   motor: Jh theta'' - Ks alpha = tau - b theta' - F_c

#include "flatarm/parameters.hpp"
#include "flatarm/sim/input.hpp"
#include "flatarm/sim/state.hpp"

namespace flatarm::sim::detail {

struct Accelerations {
  double theta_ddot;
  double alpha_ddot;
};

struct Plant {
  double Jh, JL, Ks, mgh, b, fc;
  double k_emf;  ///< Kg Km
  double gain;   ///< eta_g eta_m Kg Km / Rm: torque per volt at standstill
  InputKind kind;
  double tanh_velocity;  ///< > 0: smoothed Coulomb fc tanh(theta'/v) instead of stick-slip

  static Plant from(const Parameters<double>& p, InputKind kind, double tanh_velocity = 0) noexcept;
  bool stick_slip() const noexcept { return fc > 0 && !(tanh_velocity > 0); }

  /// Motor-side torque tau for input value u at motor rate theta_dot.
  double torque(double u, double theta_dot) const noexcept {
    return kind == InputKind::Voltage ? gain * (u - k_emf * theta_dot) : u;
  }
  /// Every motor-side torque but Coulomb friction: tau + Ks alpha - b theta'.
  double net(double tau, const PlantState& x) const noexcept { return tau + Ks * x.alpha - b * x.theta_dot; }
  /// Coulomb torque in the mode; when stuck, the static friction that holds the motor.
  double coulomb(FrictionMode mode, double net_torque, double theta_dot) const noexcept;
  Accelerations accelerations(FrictionMode mode, double tau, const PlantState& x) const noexcept;
};

}  // namespace flatarm::sim::detail
