// The paper's open-loop experiments: the arm released at theta = 1 rad with 0 V applied.
// Fig. 5 (no friction): it falls to y = 0 in about 2 s. Fig. 6 (Table 1 friction): with
// stick-slip friction the motor never breaks away, because the largest spring torque the
// swinging link puts on it (Ks * 0.228 = 0.37 N m) stays far below fc = 1.734 N m.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

Simulation release(const Parameters<double>& p, double t_end, double rate) {
  Options o;
  o.output_times = sample_times(0, t_end, rate);
  return simulate(p, zero_voltage(), PlantState{1.0, 0.0, 0.0, 0.0}, 0, t_end, o);
}

TEST(OpenLoop, Fig5WithoutFrictionFallsToZeroInAboutTwoSeconds) {
  Parameters<double> p = Parameters<double>::table1();
  p.fc = 0;
  p.b = 0;
  const Simulation r = release(p, 5.0, 1000);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.stats.switches, 0);
  double alpha_min = 0, t_alpha_min = 0, t_below = -1;
  bool monotone = true;
  for (std::size_t i = 0; i < r.samples.size(); ++i) {
    const SimSample& s = r.samples[i];
    const double y = s.x.theta + s.x.alpha;
    if (s.x.alpha < alpha_min) alpha_min = s.x.alpha, t_alpha_min = s.t;
    if (t_below < 0 && y < 0.01) t_below = s.t;
    if (i > 0) monotone = monotone && s.x.theta <= r.samples[i - 1].x.theta;
    EXPECT_EQ(s.mode, FrictionMode::None);
  }
  // Measured: y < 0.01 rad first at t = 2.20 s, y(2 s) = 0.0152 rad; deflection down to
  // -0.134 rad at 0.166 s, then back towards zero; the motor angle falls monotonically.
  EXPECT_NEAR(t_below, 2.2, 0.02);
  const SimSample& at2 = r.samples[2000];
  ASSERT_DOUBLE_EQ(at2.t, 2.0);
  EXPECT_NEAR(at2.x.theta + at2.x.alpha, 0.0152, 0.0005);
  EXPECT_NEAR(alpha_min, -0.134, 0.002);
  EXPECT_NEAR(t_alpha_min, 0.166, 0.005);
  EXPECT_TRUE(monotone);
  const SimSample& last = r.samples.back();
  EXPECT_LT(std::fabs(last.x.theta + last.x.alpha), 1e-4);
  EXPECT_LT(std::fabs(last.x.alpha), 1e-5);
}

TEST(OpenLoop, Fig6WithStickSlipFrictionTheMotorNeverMoves) {
  const Parameters<double> p = Parameters<double>::table1();
  const Simulation r = release(p, 20.0, 200);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.stats.switches, 0);
  EXPECT_EQ(r.stats.sticks, 1);
  double alpha_min = 0, alpha_max = -1, hold_max = 0;
  for (const SimSample& s : r.samples) {
    EXPECT_EQ(s.mode, FrictionMode::Stuck);
    EXPECT_EQ(s.x.theta, 1.0);  // exactly: theta' == 0 is a state of the stuck mode
    EXPECT_EQ(s.x.theta_dot, 0.0);
    alpha_min = std::min(alpha_min, s.x.alpha);
    alpha_max = std::max(alpha_max, s.x.alpha);
    hold_max = std::max(hold_max, std::fabs(s.friction));
  }
  // The link swings undamped about alpha = -0.114 rad (Ks alpha = m g h sin(1 + alpha)) between
  // its release point 0 and -0.228 rad; static friction holds at most Ks * 0.228 = 0.37 N m.
  EXPECT_NEAR(alpha_min, -0.2278, 0.001);
  EXPECT_NEAR(alpha_max, 0.0, 1e-4);
  EXPECT_NEAR(hold_max, p.Ks * 0.2278, 0.002);
  EXPECT_LT(hold_max, p.fc);
}

TEST(OpenLoop, JustEnoughFrictionStillHoldsAndJustTooLittleSlips) {
  // The stick-slip threshold, located: the swing loads the motor with up to |Ks alpha_min|.
  Parameters<double> p = Parameters<double>::table1();
  const double load = p.Ks * 0.2278;
  p.fc = 1.01 * load;
  Simulation r = release(p, 2.0, 200);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.stats.switches, 0);
  p.fc = 0.95 * load;
  r = release(p, 2.0, 200);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_GE(r.stats.switches, 1);
  EXPECT_LT(r.samples.back().x.theta, 1.0);
}

TEST(OpenLoop, Fig6WithSmoothedFrictionTheMotorCreeps) {
  // The paper's "still above 0.5 rad after 5 minutes" is what a smoothed Coulomb term gives:
  // fc tanh(theta'/v) has no static friction, so the gravity load makes the motor creep.
  // Measured: v = 0.03 rad/s gives theta(10 s) = 0.9686 (0.361 at 300 s, docs/simulator.md).
  Options o;
  o.tanh_velocity = 0.03;
  o.method = Method::Bdf;
  o.output_times = sample_times(0, 10, 10);
  const Simulation r =
      simulate(Parameters<double>::table1(), zero_voltage(), PlantState{1.0, 0.0, 0.0, 0.0}, 0, 10, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(r.stats.switches, 0);
  EXPECT_NEAR(r.samples.back().x.theta, 0.9686, 0.0005);
  for (std::size_t i = 1; i < r.samples.size(); ++i)
    EXPECT_LT(r.samples[i].x.theta, r.samples[i - 1].x.theta);
}

}  // namespace
}  // namespace flatarm::sim
