// Break-away from the edge of the friction band: the stick -> slip decision must follow the
// sign of the first non-vanishing time derivative of the net motor torque, however flat the
// excess starts (t, t^2, t^3, t^5), from either edge; an excess that touches the edge and
// turns back must not break away. The slipping motion is checked against an RK4 integration
// of the paper's equations with the Coulomb torque fixed at +-fc, written here independently.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

constexpr double kT = 0.1;  ///< the excess reaches fc at this time

/// Motor slipping with Coulomb torque dir fc, torque input tau(t):
///   Jh theta'' = tau - b theta' - dir fc + Ks alpha,  JL (theta'' + alpha'') = m g h sin(y) - Ks alpha.
PlantState rk4_slipping(const Parameters<double>& p, PlantState x, const std::function<double(double)>& tau,
                        double dir, double t_end, int n) {
  auto f = [&](const PlantState& s, double t) {
    const double th_dd = (tau(t) - p.b * s.theta_dot - dir * p.fc + p.Ks * s.alpha) / p.Jh;
    const double y_dd = (p.m * p.g * p.h * std::sin(s.theta + s.alpha) - p.Ks * s.alpha) / p.JL;
    return PlantState{s.theta_dot, th_dd, s.alpha_dot, y_dd - th_dd};
  };
  auto axpy = [](const PlantState& a, double k, const PlantState& d) {
    return PlantState{a.theta + k * d.theta, a.theta_dot + k * d.theta_dot, a.alpha + k * d.alpha,
                      a.alpha_dot + k * d.alpha_dot};
  };
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    const double t = i * h;
    const PlantState k1 = f(x, t), k2 = f(axpy(x, h / 2, k1), t + h / 2),
                     k3 = f(axpy(x, h / 2, k2), t + h / 2), k4 = f(axpy(x, h, k3), t + h);
    x = axpy(axpy(axpy(axpy(x, h / 6, k1), h / 3, k2), h / 3, k3), h / 6, k4);
  }
  return x;
}

struct Excess {
  int power;
  double edge;  ///< +1: net torque starts at +fc, -1: at -fc
};

std::string excess_name(const ::testing::TestParamInfo<Excess>& i) {
  return "t" + std::to_string(i.param.power) + (i.param.edge > 0 ? "_upper" : "_lower");
}

class BreakAway : public ::testing::TestWithParam<Excess> {};

// Hanging at rest (y = 0): the held link stays at rest, so the net torque is the input alone,
// exactly edge fc at t = 0, and the excess edge fc (t/kT)^k grows outward.
TEST_P(BreakAway, AnExcessGrowingLikeAPowerOfTBreaksAwayAtOnce) {
  const Parameters<double> p = Parameters<double>::table1();
  const auto [k, edge] = GetParam();
  const std::function<double(double)> tau = [&p, k = k, edge = edge](double t) {
    return edge * p.fc * (1.0 + std::pow(t / kT, k));
  };
  Options o;
  o.output_times = sample_times(0, kT, 1000);
  const Simulation r = simulate(p, Input{InputKind::Torque, tau, {}}, PlantState{}, 0, kT, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  const FrictionMode slip = edge > 0 ? FrictionMode::SlipPositive : FrictionMode::SlipNegative;
  EXPECT_EQ(r.stats.slips, 1);
  EXPECT_EQ(r.stats.sticks, 0);
  for (std::size_t i = 1; i < r.samples.size(); ++i) {
    EXPECT_EQ(r.samples[i].mode, slip) << "t = " << r.samples[i].t;
    EXPECT_GT(edge * r.samples[i].x.theta_dot, 0.0) << "t = " << r.samples[i].t;
  }
  // The slip from t = 0 on, integrated independently (RK4, 1e5 steps: error ~1e-15 rad).
  const PlantState ref = rk4_slipping(p, PlantState{}, tau, edge, kT, 100000);
  const PlantState& x = r.samples.back().x;
  const double scale = std::fabs(ref.theta);
  ASSERT_GT(scale, 0.0);
  EXPECT_NEAR(x.theta, ref.theta, 1e-7 * scale);
  EXPECT_NEAR(x.theta_dot, ref.theta_dot, 1e-7 * std::fabs(ref.theta_dot));
  EXPECT_NEAR(x.alpha, ref.alpha, 1e-7 * scale);
}

INSTANTIATE_TEST_SUITE_P(Sim, BreakAway,
                         ::testing::Values(Excess{1, 1}, Excess{2, 1}, Excess{3, 1}, Excess{5, 1},
                                           Excess{1, -1}, Excess{2, -1}, Excess{3, -1}, Excess{5, -1}),
                         excess_name);

TEST(BreakAwayEdge, AnExcessThatTouchesTheEdgeAndTurnsBackHolds) {
  // net = +-fc (1 - (t/kT)^2) and +-fc (1 - (t/kT)^3): on the edge at t = 0, then inside.
  const Parameters<double> p = Parameters<double>::table1();
  for (int k : {2, 3})
    for (double edge : {1.0, -1.0}) {
      SCOPED_TRACE("k = " + std::to_string(k) + ", edge = " + std::to_string(edge));
      const auto tau = [&p, k, edge](double t) { return edge * p.fc * (1.0 - std::pow(t / kT, k)); };
      Options o;
      o.output_times = sample_times(0, kT, 1000);
      const Simulation r = simulate(p, Input{InputKind::Torque, tau, {}}, PlantState{}, 0, kT, o);
      ASSERT_TRUE(r.ok()) << r.error->message;
      EXPECT_EQ(r.stats.slips, 0);
      for (const SimSample& s : r.samples) {
        EXPECT_EQ(s.mode, FrictionMode::Stuck);
        EXPECT_EQ(s.x.theta, 0.0);
        EXPECT_EQ(s.x.theta_dot, 0.0);
        EXPECT_LE(std::fabs(s.friction), p.fc);
      }
    }
}

TEST(BreakAwayEdge, TheHeldLinkDecidesWhenTheInputIsConstant) {
  // The link starts deflected by a0 > 0 at rest with y = 0: held, alpha'' = -Ks a0/JL < 0, so
  // the spring's share Ks alpha of the net torque falls like t^2. On the upper edge (net = fc)
  // that is inward: the motor holds. On the lower edge (net = -fc) it is outward: it slips back.
  const Parameters<double> p = Parameters<double>::table1();
  const double a0 = 1e-3;
  const PlantState x0{-a0, 0.0, a0, 0.0};
  for (double edge : {1.0, -1.0}) {
    SCOPED_TRACE("edge = " + std::to_string(edge));
    const double u = edge * p.fc - p.Ks * a0;
    Options o;
    o.output_times = sample_times(0, 0.01, 1000);
    const Simulation r = simulate(p, Input{InputKind::Torque, [u](double) { return u; }, {}}, x0, 0, 0.01, o);
    ASSERT_TRUE(r.ok()) << r.error->message;
    const SimSample& s = r.samples[1];  // t = 1 ms
    if (edge > 0) {
      EXPECT_EQ(s.mode, FrictionMode::Stuck);
      EXPECT_EQ(s.x.theta, -a0);
    } else {
      EXPECT_EQ(s.mode, FrictionMode::SlipNegative);
      EXPECT_LT(s.x.theta_dot, 0.0);
      const PlantState ref = rk4_slipping(
          p, x0, [u](double) { return u; }, -1.0, s.t, 10000);
      // theta' ~ t^3 here: a break-away late by d would be off by ~3 d/t relative, so 1e-4
      // allows d < 3e-8 s (CVODE's atol of 1e-12 rad/s is 3e-5 of theta' at 1 ms).
      EXPECT_NEAR(s.x.theta_dot, ref.theta_dot, 1e-4 * std::fabs(ref.theta_dot));
    }
  }
}

}  // namespace
}  // namespace flatarm::sim
