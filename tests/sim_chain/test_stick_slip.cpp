// Stick-slip at each motor independently, in a two-link arm where one motor keeps slipping
// (a large constant torque spins its joint) while the other is held, breaks away under a ramp
// and sticks again: the break-away time against the run with that motor held for good, the
// band |tau + Ks alpha| <= fc while stuck, the spinning motor never stuck.

#include <gtest/gtest.h>

#include <cmath>

#include "chain_examples.hpp"

namespace flatarm::sim {
namespace {

struct Case {
  int held;     ///< the motor that sticks, breaks away and sticks again
  double spin;  ///< constant torque on the other motor [N m]
  double fc;    ///< Coulomb friction of the held motor [N m]
  double ramp;  ///< held motor's torque A t until t_off, then 0 [N m/s]
  double t_off;
  double b_spin;  ///< viscous friction of the spinning motor: keeps its speed (and reactions) moderate
};

class ChainStickSlip : public ::testing::TestWithParam<Case> {};

ChainInput input_for(const Case& c) {
  ChainInput in;
  in.kinds = {InputKind::Torque, InputKind::Torque};
  in.value = [c](double t, double* u) {
    u[c.held] = t < c.t_off ? c.ramp * t : 0.0;
    u[1 - c.held] = c.spin;
  };
  in.breakpoints = {c.t_off};
  return in;
}

std::vector<PlantState> hanging() {
  // Hanging straight down (q0 = -pi/2), at rest: the springs carry nothing... link 1's
  // centre of mass is slightly off its axis, so that spring is preloaded by its gravity torque.
  return {{-M_PI / 2, 0, 0, 0}, {0, 0, 0, 0}};
}

TEST_P(ChainStickSlip, OneMotorBreaksAwayAndSticksWhileTheOtherSlips) {
  const Case c = GetParam();
  const int h = c.held, s = 1 - c.held;
  ChainPlant plant = test::two_link();
  plant.drives[static_cast<std::size_t>(h)].fc = c.fc;
  plant.drives[static_cast<std::size_t>(s)].b = c.b_spin;
  const double t_end = 1.5;
  Options o;
  o.output_times = sample_times(0, t_end, 20000);
  const ChainSimulation r = simulate_chain(plant, input_for(c), hanging(), 0, t_end, o);
  ASSERT_TRUE(r.ok()) << r.error->message;

  // The same plant with the held motor unable to move (fc huge): identical until break-away.
  ChainPlant held = plant;
  held.drives[static_cast<std::size_t>(h)].fc = 1e9;
  const ChainSimulation ref = simulate_chain(held, input_for(c), hanging(), 0, t_end, o);
  ASSERT_TRUE(ref.ok()) << ref.error->message;
  ASSERT_EQ(ref.stats.slips[static_cast<std::size_t>(h)], 0);

  const auto& dh = plant.drives[static_cast<std::size_t>(h)];
  auto net = [&](const ChainSample& q) {
    return q.input[static_cast<std::size_t>(h)] + dh.Ks * q.x[static_cast<std::size_t>(h)].alpha;
  };
  // Break-away in the held run: first sample where |net| > fc (linear interpolation between).
  std::size_t k_break = 0;
  while (k_break < ref.samples.size() && std::fabs(net(ref.samples[k_break])) <= c.fc) ++k_break;
  ASSERT_GT(k_break, 0u);
  ASSERT_LT(k_break, ref.samples.size()) << "never breaks away";
  const double n0 = std::fabs(net(ref.samples[k_break - 1])), n1 = std::fabs(net(ref.samples[k_break]));
  const double t_star = ref.samples[k_break - 1].t +
                        (c.fc - n0) / (n1 - n0) * (ref.samples[k_break].t - ref.samples[k_break - 1].t);

  bool slipped = false, stuck_again = false;
  double t_slip = 0;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const ChainSample& q = r.samples[k];
    const FrictionMode mh = q.mode[static_cast<std::size_t>(h)];
    const PlantState& xh = q.x[static_cast<std::size_t>(h)];
    // The spinning motor slips forward throughout (after its first instant).
    EXPECT_EQ(q.mode[static_cast<std::size_t>(s)], FrictionMode::SlipPositive) << "t = " << q.t;
    if (!slipped && mh != FrictionMode::Stuck) slipped = true, t_slip = q.t;
    if (!slipped) {
      // Identical to the held run before break-away.
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(q.x[static_cast<std::size_t>(j)].alpha,
                    ref.samples[k].x[static_cast<std::size_t>(j)].alpha, 1e-9);
        EXPECT_NEAR(q.x[static_cast<std::size_t>(j)].theta,
                    ref.samples[k].x[static_cast<std::size_t>(j)].theta, 1e-9);
      }
    }
    if (slipped && mh == FrictionMode::Stuck) stuck_again = true;
    if (mh == FrictionMode::Stuck) {
      EXPECT_EQ(xh.theta_dot, 0.0);
      EXPECT_LE(std::fabs(net(q)), c.fc * (1 + 1e-7)) << "t = " << q.t;
    }
  }
  ASSERT_TRUE(slipped);
  // Break-away within one output interval of the held run's band exit (0.05 ms).
  EXPECT_NEAR(t_slip, t_star, 1.0 / 20000 + 1e-9);
  EXPECT_GE(t_slip, t_star);
  EXPECT_TRUE(stuck_again);
  EXPECT_EQ(r.samples.back().mode[static_cast<std::size_t>(h)], FrictionMode::Stuck);
  EXPECT_GE(r.stats.sticks[static_cast<std::size_t>(h)], 2);  // at t0 and after the move
  EXPECT_GE(r.stats.slips[static_cast<std::size_t>(h)], 1);
  EXPECT_EQ(r.stats.sticks[static_cast<std::size_t>(s)], 0);
  EXPECT_EQ(r.stats.slips[static_cast<std::size_t>(s)], 1);
}

TEST(ChainStickSlipEdge, NetTorqueStartingOnTheEdgeAndGrowingBreaksAwayAtOnce) {
  // tau = fc + c t^p from rest: the net torque starts exactly at fc and leaves the band at once,
  // however flat (a fixed 100 ns look-ahead would see c 1e-21 for p = 3, below one ulp of fc).
  // Released the other way (tau = fc - c t^p) the motor stays held.
  for (int p : {1, 3, 5}) {
    for (double sign : {1.0, -1.0}) {
      ChainPlant plant = test::two_link();
      plant.gravity.setZero();  // at rest with alpha = 0 an equilibrium: only the input moves the net torque
      const double fc = plant.drives[0].fc;
      ChainInput in;
      in.kinds = {InputKind::Torque, InputKind::Torque};
      in.value = [fc, p, sign](double t, double* u) {
        u[0] = fc + sign * std::pow(t, p);
        u[1] = 0;
      };
      Options o;
      o.output_times = {0.0, 0.002, 0.05};
      const ChainSimulation r = simulate_chain(plant, in, {{0, 0, 0, 0}, {0, 0, 0, 0}}, 0, 0.05, o);
      ASSERT_TRUE(r.ok()) << r.error->message;
      if (sign > 0) {
        EXPECT_EQ(r.samples[0].mode[0], FrictionMode::SlipPositive) << "p = " << p;
        EXPECT_GT(r.samples[1].x[0].theta_dot, 0.0) << "p = " << p;
        EXPECT_EQ(r.stats.slips[0], 1) << "p = " << p;
        EXPECT_EQ(r.stats.sticks[0], 0) << "p = " << p;
      } else {
        for (const ChainSample& q : r.samples) EXPECT_EQ(q.mode[0], FrictionMode::Stuck) << "p = " << p;
        EXPECT_EQ(r.stats.slips[0], 0) << "p = " << p;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EachMotor, ChainStickSlip,
                         ::testing::Values(Case{0, 1.5, 3.0, 12.0, 0.6, 2.0},
                                           Case{1, 12.0, 1.5, 6.0, 0.6, 0.3}));

}  // namespace
}  // namespace flatarm::sim
