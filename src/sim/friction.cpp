#include "friction.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>

namespace flatarm::sim::detail {

namespace {
// A few ulps of t: the one-sided limit is taken this far inside the piece.
double inset(double t) noexcept { return 8 * DBL_EPSILON * std::max(1.0, std::fabs(t)); }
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

  const double net = plant.net(plant.torque(u(t), 0.0), x);
  const double margin = std::fabs(net) - plant.fc;
  const double tol = 1e-9 * std::max(1.0, plant.fc);
  auto toward = [](double n) { return n > 0 ? FrictionMode::SlipPositive : FrictionMode::SlipNegative; };
  if (margin > tol) return toward(net);
  if (margin < -tol) return FrictionMode::Stuck;

  // On the edge of the band: look a short way ahead with the motor held (theta fixed, the link
  // moving) and see whether the net torque leaves the band.
  const double h = std::min(1e-7, 0.25 * (u.b - t));
  if (!(h > 0)) return FrictionMode::Stuck;
  const Accelerations acc = plant.accelerations(FrictionMode::Stuck, 0.0, x);
  PlantState ahead = x;
  ahead.alpha = x.alpha + h * x.alpha_dot + 0.5 * h * h * acc.alpha_ddot;
  const double net_ahead = plant.net(plant.torque(u(t + h), 0.0), ahead);
  return std::fabs(net_ahead) > plant.fc ? toward(net_ahead) : FrictionMode::Stuck;
}

}  // namespace flatarm::sim::detail
