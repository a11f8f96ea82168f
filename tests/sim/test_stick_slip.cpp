// Stick-slip friction: holding below the breakaway torque, breaking away above it, and the
// work-energy balance through many stick and slip phases.

#include <gtest/gtest.h>

#include <cmath>

#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

// Hanging at rest (g < 0: y = 0 hangs down), so the spring carries nothing.
constexpr PlantState kRest{0.0, 0.0, 0.0, 0.0};

double breakaway_volts(const Parameters<double>& p) {
  return p.fc * p.Rm / (p.eta_g * p.eta_m * p.Kg * p.Km);
}

TEST(StickSlip, AStepBelowBreakawayHoldsTheMotorExactly) {
  const Parameters<double> p = Parameters<double>::table1();
  Options o;
  o.output_times = sample_times(0, 2, 100);
  const Simulation r = simulate(p, voltage_step(0.5, 0.99 * breakaway_volts(p)), kRest, 0, 2, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.stats.switches, 0);
  for (const SimSample& s : r.samples) {
    EXPECT_EQ(s.x.theta, 0.0);
    EXPECT_EQ(s.mode, FrictionMode::Stuck);
    EXPECT_LE(std::fabs(s.friction), p.fc);
  }
  EXPECT_NEAR(r.samples.back().friction, 0.99 * p.fc, 1e-12);  // static friction takes the torque
}

TEST(StickSlip, AStepAboveBreakawaySlipsAtTheStep) {
  const Parameters<double> p = Parameters<double>::table1();
  Options o;
  o.output_times = {0.0, 0.5, 0.5 + 1e-6, 1.0};
  const Simulation r = simulate(p, voltage_step(0.5, 1.2 * breakaway_volts(p)), kRest, 0, 1, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  ASSERT_EQ(r.samples.size(), 4u);
  EXPECT_EQ(r.samples[0].mode, FrictionMode::Stuck);
  EXPECT_EQ(r.samples[2].mode, FrictionMode::SlipPositive);
  // Just after the step: theta'' = (1.2 fc - fc)/Jh, so theta' = 0.2 fc/Jh * 1e-6 (less
  // 7e-5 relative: damping (b + (Kg Km)^2/Rm)/Jh = 136/s already acts within the microsecond).
  EXPECT_NEAR(r.samples[2].x.theta_dot, 0.2 * p.fc / p.Jh * 1e-6, 1e-4 * 0.2 * p.fc / p.Jh * 1e-6);
  EXPECT_GT(r.samples[3].x.theta, 0.0);
}

double wobble(double t) { return 2.5 * std::sin(3.0 * t) + 0.6 * std::sin(17.0 * t); }

TEST(StickSlip, WorkEnergyBalanceThroughStickAndSlip) {
  // dE/dt = (tau - b theta' - F_c) theta': friction only works while slipping.
  const Parameters<double> p = Parameters<double>::table1();
  Options o;
  const double T = 4.0;
  o.output_times = sample_times(0, T, 20000);
  const Simulation r = simulate(p, Input{InputKind::Torque, wobble, {}}, kRest, 0, T, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_GE(r.stats.sticks, 3);
  EXPECT_GE(r.stats.slips, 3);
  double work = 0;
  int stuck = 0, slipping = 0;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const SimSample& s = r.samples[i];
    const double power = (s.torque - p.b * s.x.theta_dot - s.friction) * s.x.theta_dot;
    if (i > 0) {
      const SimSample& q = r.samples[i - 1];
      const double q_power = (q.torque - p.b * q.x.theta_dot - q.friction) * q.x.theta_dot;
      work += 0.5 * (s.t - q.t) * (power + q_power);
    }
    if (s.mode == FrictionMode::Stuck) {
      ++stuck;
      EXPECT_EQ(s.x.theta_dot, 0.0);
      EXPECT_LE(std::fabs(s.friction), p.fc * (1 + 1e-9));
    } else {
      ++slipping;
      const double dir = s.mode == FrictionMode::SlipPositive ? 1.0 : -1.0;
      EXPECT_GE(s.x.theta_dot * dir, -1e-9);
      EXPECT_EQ(s.friction, dir * p.fc);
    }
  }
  EXPECT_GT(stuck, 1000);
  EXPECT_GT(slipping, 1000);
  const double dE = mechanical_energy(p, r.samples.back().x) - mechanical_energy(p, kRest);
  EXPECT_NEAR(dE, work, 1e-6);
}

}  // namespace
}  // namespace flatarm::sim
