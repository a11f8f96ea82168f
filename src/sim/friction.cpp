#include "friction.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace flatarm::sim::detail {

namespace {
// A few ulps of t: the one-sided limit is taken this far inside the piece.
double inset(double t) noexcept { return 8 * DBL_EPSILON * std::max(1.0, std::fabs(t)); }

/// alpha(t + s) - alpha(t) for the link moving with the motor held (theta fixed): the Taylor
/// series of JL alpha'' = m g h sin(theta + alpha) - Ks alpha to order 6, its coefficients
/// from the equation itself (exact derivatives, no differencing).
struct HeldLink {
  double d[7]{};  ///< alpha^(k)(t), k = 0..6

  HeldLink(const Plant& p, const PlantState& x) noexcept {
    const double S = std::sin(x.theta + x.alpha), C = std::cos(x.theta + x.alpha);
    // f(a) = (mgh sin(theta + a) - Ks a)/JL and its derivatives in a.
    const double f0 = (p.mgh * S - p.Ks * x.alpha) / p.JL;
    const double f1 = (p.mgh * C - p.Ks) / p.JL;
    const double f2 = -p.mgh * S / p.JL, f3 = -p.mgh * C / p.JL, f4 = p.mgh * S / p.JL;
    const double a1 = x.alpha_dot;
    d[0] = x.alpha;
    d[1] = a1;
    d[2] = f0;
    d[3] = f1 * a1;
    d[4] = f2 * a1 * a1 + f1 * d[2];
    d[5] = f3 * a1 * a1 * a1 + 3 * f2 * a1 * d[2] + f1 * d[3];
    d[6] = f4 * a1 * a1 * a1 * a1 + 6 * f3 * a1 * a1 * d[2] + 3 * f2 * d[2] * d[2] + 4 * f2 * a1 * d[3] +
           f1 * d[4];
  }
  double change(double s) const noexcept {
    double sum = 0, term = 1;
    for (int k = 1; k <= 6; ++k) {
      term *= s / k;
      sum += d[k] * term;
    }
    return sum;
  }
};
}  // namespace

double PieceInput::clamp(double t) const noexcept {
  const double lo = a + inset(a), hi = b - inset(b);
  if (!(lo < hi)) return 0.5 * (a + b);
  return std::min(std::max(t, lo), hi);
}

FrictionMode decide(const Plant& plant, const PieceInput& u, double t, const PlantState& x) {
  if (!plant.stick_slip()) return FrictionMode::None;
  if (x.theta_dot > 0) return FrictionMode::SlipPositive;
  if (x.theta_dot < 0) return FrictionMode::SlipNegative;

  const double u0 = u(t);
  const double tau0 = plant.torque(u0, 0.0);
  const double net = plant.net(tau0, x);
  const double margin = std::fabs(net) - plant.fc;
  const double tol = 1e-9 * std::max(1.0, plant.fc);
  auto toward = [](double n) { return n > 0 ? FrictionMode::SlipPositive : FrictionMode::SlipNegative; };
  if (margin > tol) return toward(net);
  if (margin < -tol) return FrictionMode::Stuck;

  // On the edge of the band. The motor breaks away iff the net torque, the motor held, leaves
  // the band at once: iff the first non-vanishing derivative of net(t + s) - net(t) at s = 0+
  // points outward. Its sign is that of the change D(s) at the smallest s where D is still
  // resolved above rounding: for D = c s^k + O(s^(k+1)) the leading term dominates as s -> 0,
  // whatever k (a fixed short look-ahead misses k >= 3: D(1e-7) ~ 1e-21 is below one ulp of
  // fc). So D is sampled at s = H, H/4, H/16, ... down to a few hundred ulps of t, inside the
  // piece (where the input is smooth), and the last resolved sample decides. The input's
  // change is taken from u itself; the link's from the exact Taylor series of its equation.
  const double s_min = 1024 * inset(t);
  // Inside the piece, and short against the link's time scale 1/omega, where its series is
  // accurate to ~(omega s)^7/7! (a larger s could only mislead when nothing smaller resolves).
  const double omega = std::sqrt((std::fabs(plant.mgh) + plant.Ks) / plant.JL);
  const double H = std::min(0.5 * (u.b - t), 0.25 / omega);
  if (!(H > s_min)) return FrictionMode::Stuck;  // no room: the next piece decides afresh
  const HeldLink link(plant, x);
  const double floor = 1e-13 * (std::fabs(tau0) + std::fabs(plant.Ks * x.alpha) + plant.fc);
  double decisive = 0;
  // A geometric scan of scales. NOLINTNEXTLINE(clang-analyzer-security.FloatLoopCounter)
  for (double s = H; s >= s_min; s *= 0.25) {
    const double D = plant.torque(u(t + s), 0.0) - tau0 + plant.Ks * link.change(s);
    if (std::fabs(D) > floor) decisive = D;
  }
  // Unresolved at every scale: the net torque stays on the edge, which static friction holds.
  if (decisive == 0 || decisive * net <= 0) return FrictionMode::Stuck;
  return toward(net);
}

}  // namespace flatarm::sim::detail
