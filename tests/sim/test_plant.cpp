// The simulator's plant against the independent RHS of tests/support (Eq. (3) as a mass-matrix
// system), integrated here with classical RK4 at a step small enough to be exact to ~1e-11.

#include <gtest/gtest.h>

#include <cmath>

#include "flatarm_test.hpp"
#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

PlantState rk4(const Parameters<double>& p, PlantState x, double (*volts)(double), double t_end, int n) {
  const double h = t_end / n;
  auto f = [&](const PlantState& s, double t) {
    const auto d = flatarm::test::plant_rhs(p, s.theta, s.theta_dot, s.alpha, s.alpha_dot, volts(t));
    return PlantState{d.theta_dot, d.theta_ddot, d.alpha_dot, d.alpha_ddot};
  };
  auto axpy = [](const PlantState& a, double k, const PlantState& d) {
    return PlantState{a.theta + k * d.theta, a.theta_dot + k * d.theta_dot, a.alpha + k * d.alpha,
                      a.alpha_dot + k * d.alpha_dot};
  };
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    const PlantState k1 = f(x, t), k2 = f(axpy(x, h / 2, k1), t + h / 2),
                     k3 = f(axpy(x, h / 2, k2), t + h / 2), k4 = f(axpy(x, h, k3), t + h);
    x = PlantState{x.theta + h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta),
                   x.theta_dot + h / 6 * (k1.theta_dot + 2 * k2.theta_dot + 2 * k3.theta_dot + k4.theta_dot),
                   x.alpha + h / 6 * (k1.alpha + 2 * k2.alpha + 2 * k3.alpha + k4.alpha),
                   x.alpha_dot + h / 6 * (k1.alpha_dot + 2 * k2.alpha_dot + 2 * k3.alpha_dot + k4.alpha_dot)};
  }
  return x;
}

void expect_same(const PlantState& a, const PlantState& b, double tol) {
  EXPECT_NEAR(a.theta, b.theta, tol);
  EXPECT_NEAR(a.theta_dot, b.theta_dot, tol * 20);
  EXPECT_NEAR(a.alpha, b.alpha, tol);
  EXPECT_NEAR(a.alpha_dot, b.alpha_dot, tol * 20);
}

double smooth_volts(double t) { return 3.0 * std::sin(4.0 * t) + 1.0; }
double strong_volts(double) { return 12.0; }

TEST(Plant, MatchesTheIndependentRhsWithoutCoulombFriction) {
  Parameters<double> p = Parameters<double>::table1();
  p.fc = 0;
  p.eta_g = 0.9;  // efficiencies enter the torque
  p.eta_m = 0.8;
  const PlantState x0{0.3, -0.2, 0.05, 0.1};
  Input in{InputKind::Voltage, smooth_volts, {}};
  const Simulation r = simulate(p, in, x0, 0, 2, {});
  ASSERT_TRUE(r.ok()) << r.error->message;
  expect_same(r.samples.back().x, rk4(p, x0, smooth_volts, 2, 20000), 1e-9);
}

TEST(Plant, MatchesTheIndependentRhsWhileSlippingForward) {
  // 12 V keeps the motor running forward throughout: the Coulomb term is +fc all along.
  const Parameters<double> p = Parameters<double>::table1();
  const PlantState x0{0.0, 5.0, 0.0, 0.0};
  const Simulation r = simulate(p, Input{InputKind::Voltage, strong_volts, {}}, x0, 0, 1, {});
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.stats.switches, 0);
  EXPECT_EQ(r.samples.back().mode, FrictionMode::SlipPositive);
  expect_same(r.samples.back().x, rk4(p, x0, strong_volts, 1, 20000), 1e-9);
}

}  // namespace
}  // namespace flatarm::sim
