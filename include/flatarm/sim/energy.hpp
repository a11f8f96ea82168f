#pragma once
/// @file energy.hpp
/// Mechanical energy of the arm: conserved with zero torque input and b = fc = 0.

#include <cmath>

#include "flatarm/parameters.hpp"
#include "flatarm/sim/state.hpp"

namespace flatarm::sim {

/// Kinetic (hub and link), spring and gravity energy [J]. Gravity's potential is
/// m g h cos(theta + alpha): its negative gradient, m g h sin(y), is the gravity torque of the
/// link equation JL y'' + Ks alpha - m g h sin(y) = 0.
inline double mechanical_energy(const Parameters<double>& p, const PlantState& x) noexcept {
  const double y_dot = x.theta_dot + x.alpha_dot;
  return 0.5 * p.Jh * x.theta_dot * x.theta_dot + 0.5 * p.JL * y_dot * y_dot +
         0.5 * p.Ks * x.alpha * x.alpha + p.m * p.g * p.h * std::cos(x.theta + x.alpha);
}

}  // namespace flatarm::sim
