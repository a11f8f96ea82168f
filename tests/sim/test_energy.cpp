// With a torque input of zero and b = fc = 0 the arm is conservative: its mechanical energy
// (hub, link, spring, gravity m g h cos(theta + alpha)) is a first integral.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "flatarm_test.hpp"
#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

Parameters<double> frictionless() {
  Parameters<double> p = Parameters<double>::table1();
  p.b = 0;
  p.fc = 0;
  return p;
}

TEST(Energy, IsAFirstIntegralOfTheIndependentRhs) {
  // dE/dt along the independent reference RHS, by central differences, vanishes: this checks
  // the sign of the gravity potential against the -m g h sin(y) term of the link equation.
  const Parameters<double> p = frictionless();
  auto g = flatarm::test::rng(7);
  for (int i = 0; i < 50; ++i) {
    const PlantState x{flatarm::test::uniform<double>(g, -3, 3), flatarm::test::uniform<double>(g, -5, 5),
                       flatarm::test::uniform<double>(g, -0.5, 0.5),
                       flatarm::test::uniform<double>(g, -5, 5)};
    // Zero motor torque: the voltage that exactly cancels the back-emf.
    const double V = p.Kg * p.Km * x.theta_dot;
    const auto d = flatarm::test::plant_rhs(p, x.theta, x.theta_dot, x.alpha, x.alpha_dot, V);
    const double h = 1e-6;
    auto moved = [&](double s) {
      return PlantState{x.theta + s * d.theta_dot, x.theta_dot + s * d.theta_ddot, x.alpha + s * d.alpha_dot,
                        x.alpha_dot + s * d.alpha_ddot};
    };
    const double dE = (mechanical_energy(p, moved(h)) - mechanical_energy(p, moved(-h))) / (2 * h);
    const double scale =
        std::fabs(p.Ks * x.alpha * x.alpha_dot) + std::fabs(p.m * p.g * p.h * x.theta_dot) + 1;
    EXPECT_LT(std::fabs(dE), 1e-7 * scale) << "state " << i;
  }
}

TEST(Energy, ConservedToSolverToleranceOverTenSeconds) {
  const Parameters<double> p = frictionless();
  const PlantState x0{1.0, 0.5, 0.1, -1.0};
  for (Method m : {Method::Adams, Method::Bdf}) {
    Options o;
    o.method = m;
    o.output_times = sample_times(0, 10, 100);
    const Simulation r = simulate(p, constant_torque(0.0), x0, 0, 10, o);
    ASSERT_TRUE(r.ok()) << r.error->message;
    const double E0 = mechanical_energy(p, x0);
    double drift = 0;
    for (const SimSample& s : r.samples) drift = std::fmax(drift, std::fabs(mechanical_energy(p, s.x) - E0));
    // Measured at rtol 1e-10: Adams 1.7e-10 J (3863 steps), BDF 1.0e-8 J (15141 steps; lower
    // order, the global error of an undamped swing grows with time), of |E0| = 0.0985 J.
    const double bound = (m == Method::Adams ? 1e-8 : 2e-7) * std::fabs(E0);
    std::printf("method %d: energy drift %.3g J (E0 = %.6f J), %ld steps\n", static_cast<int>(m), drift, E0,
                r.stats.steps);
    EXPECT_LT(drift, bound) << "method " << static_cast<int>(m) << " drift " << drift;
    EXPECT_GT(std::fabs(r.samples.back().x.theta - x0.theta), 0.1);  // it really moved
  }
}

}  // namespace
}  // namespace flatarm::sim
