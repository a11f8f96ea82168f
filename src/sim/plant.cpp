#include "plant.hpp"

#include <cmath>

namespace flatarm::sim::detail {

Plant Plant::from(const Parameters<double>& p, InputKind kind, double tanh_velocity) noexcept {
  const double k = p.Kg * p.Km;
  return {p.Jh, p.JL, p.Ks, p.m * p.g * p.h, p.b, p.fc, k, p.eta_g * p.eta_m * k / p.Rm, kind, tanh_velocity};
}

double Plant::coulomb(FrictionMode mode, double net_torque, double theta_dot) const noexcept {
  switch (mode) {
    case FrictionMode::None: return tanh_velocity > 0 ? fc * std::tanh(theta_dot / tanh_velocity) : 0.0;
    case FrictionMode::Stuck: return net_torque;
    case FrictionMode::SlipPositive: return fc;
    case FrictionMode::SlipNegative: return -fc;
  }
  return 0;
}

Accelerations Plant::accelerations(FrictionMode mode, double tau, const PlantState& x) const noexcept {
  // Spring and gravity act on the link: JL y'' = mgh sin(y) - Ks alpha.
  const double link = (mgh * std::sin(x.theta + x.alpha) - Ks * x.alpha) / JL;
  if (mode == FrictionMode::Stuck) return {0.0, link};
  const double theta_ddot = (net(tau, x) - coulomb(mode, 0.0, x.theta_dot)) / Jh;
  return {theta_ddot, link - theta_ddot};
}

}  // namespace flatarm::sim::detail
