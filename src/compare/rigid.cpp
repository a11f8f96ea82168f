#include "rigid.hpp"

#include "flatarm/inverse.hpp"

#include <cmath>
#include <utility>

namespace flatarm::compare {

double rigid_voltage(const Parameters<double>& p, const RigidJet& r) {
  const double kt = p.Kg * p.Km;
  const double tau = (p.Jh + p.JL) * r.theta_ddot + p.b * r.theta_dot + p.fc * sgn(r.theta_dot) -
                     p.m * p.g * p.h * std::sin(r.theta);
  return p.Rm * tau / (p.eta_g * p.eta_m * kt) + kt * r.theta_dot;
}

ShapedReference::ShapedReference(const BoundaryPolynomial<double>& poly, Shaper shaper)
    : poly_(poly), shaper_(std::move(shaper)) {}

RigidJet ShapedReference::at(double t) const {
  RigidJet out{0.0, 0.0, 0.0};
  Jet<double> j{};
  for (const Impulse& i : shaper_.impulses) {
    poly_.evaluate(t - i.t, j);
    out.theta += i.a * j[0];
    out.theta_dot += i.a * j[1];
    out.theta_ddot += i.a * j[2];
  }
  return out;
}

}  // namespace flatarm::compare
