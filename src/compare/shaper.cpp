#include "shaper.hpp"

#include <cmath>
#include <stdexcept>

namespace flatarm::compare {

namespace {
void check(double f, double zeta) {
  if (!(f > 0.0) || !std::isfinite(f)) throw std::invalid_argument("shaper: frequency must be > 0");
  if (!(zeta >= 0.0 && zeta < 1.0)) throw std::invalid_argument("shaper: damping must be in [0, 1)");
}
}  // namespace

Shaper unshaped() { return Shaper{{{0.0, 1.0}}}; }

double shaper_K(double zeta) { return std::exp(-zeta * M_PI / std::sqrt(1.0 - zeta * zeta)); }

double damped_period(double f, double zeta) { return 1.0 / (f * std::sqrt(1.0 - zeta * zeta)); }

Shaper zv(double f, double zeta) {
  check(f, zeta);
  const double K = shaper_K(zeta), Td = damped_period(f, zeta);
  const double n = 1.0 + K;
  return Shaper{{{0.0, 1.0 / n}, {0.5 * Td, K / n}}};
}

Shaper zvd(double f, double zeta) {
  check(f, zeta);
  const double K = shaper_K(zeta), Td = damped_period(f, zeta);
  const double n = (1.0 + K) * (1.0 + K);
  return Shaper{{{0.0, 1.0 / n}, {0.5 * Td, 2.0 * K / n}, {Td, K * K / n}}};
}

double residual_ratio(const Shaper& s, double omega, double zeta) {
  const double wd = omega * std::sqrt(1.0 - zeta * zeta);
  const double tn = s.duration();
  double c = 0.0, si = 0.0;
  // Factor e^(-zeta omega tn) inside the sum keeps every term bounded.
  for (const Impulse& i : s.impulses) {
    const double e = i.a * std::exp(zeta * omega * (i.t - tn));
    c += e * std::cos(wd * i.t);
    si += e * std::sin(wd * i.t);
  }
  return std::hypot(c, si);
}

}  // namespace flatarm::compare
