// N = 1: the chain plant against the single-link plant flatarm::sim::simulate (an independent
// implementation: the link equation written out, not Newton-Euler): the feed-forward move
// with stick-slip, an open-loop fall that sticks and slips repeatedly, a torque input.

#include <gtest/gtest.h>

#include <cmath>

#include "flatarm/generator.hpp"
#include "flatarm/sim/chain.hpp"
#include "flatarm/sim/sim.hpp"

namespace flatarm::sim {
namespace {

ChainInput as_chain(const Input& in) {
  ChainInput c;
  c.kinds = {in.kind};
  c.value = [f = in.value](double t, double* out) { out[0] = f(t); };
  c.breakpoints = in.breakpoints;
  return c;
}

struct Compared {
  double worst_state{0};
  int single_switches{0}, chain_switches{0};
  int single_sticks{0}, chain_sticks{0};
};

Compared compare(const Parameters<double>& p, const Input& in, const PlantState& x0, double t_end) {
  Options o;
  o.output_times = sample_times(0, t_end, 1000);
  const Simulation a = simulate(p, in, x0, 0, t_end, o);
  const ChainSimulation b = simulate_chain(chain_plant(p), as_chain(in), {x0}, 0, t_end, o);
  EXPECT_TRUE(a.ok()) << a.error->message;
  EXPECT_TRUE(b.ok()) << b.error->message;
  Compared c;
  if (!a.ok() || !b.ok()) return c;
  EXPECT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) {
    const PlantState& x = a.samples[k].x;
    const PlantState& y = b.samples[k].x[0];
    EXPECT_EQ(a.samples[k].t, b.samples[k].t);
    c.worst_state =
        std::fmax(c.worst_state, std::fmax(std::fabs(x.theta - y.theta), std::fabs(x.alpha - y.alpha)));
    c.worst_state = std::fmax(c.worst_state, 1e-2 * std::fmax(std::fabs(x.theta_dot - y.theta_dot),
                                                              std::fabs(x.alpha_dot - y.alpha_dot)));
  }
  c.single_switches = a.stats.switches;
  c.chain_switches = b.stats.switches;
  c.single_sticks = a.stats.sticks;
  c.chain_sticks = b.stats.sticks[0];
  return c;
}

TEST(ChainSingleLink, FeedForwardMoveMatchesTheSingleLinkPlant) {
  const Parameters<double> p = Parameters<double>::table1();
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(p, 0.0, 0.06, 0.0, 1.0).ok());
  Sample<double> s;
  g.sample(0, s);
  const Compared c =
      compare(p, feedforward_input(g), {s.x.theta, s.x.theta_dot, s.x.alpha, s.x.alpha_dot}, 2.0);
  EXPECT_LE(c.worst_state, 1e-9);
  EXPECT_EQ(c.chain_sticks, c.single_sticks);
  EXPECT_GE(c.chain_sticks, 1);
}

TEST(ChainSingleLink, FeedForwardTracksOnTheChainPlant) {
  // The single-link flat feed-forward, exact model, on the chain plant: y = theta + alpha = y*.
  const Parameters<double> p = Parameters<double>::table1();
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(p, 0.0, 0.06, 0.0, 1.0).ok());
  Sample<double> s;
  g.sample(0, s);
  Options o;
  o.output_times = sample_times(0, 2.0, 5000);
  const ChainSimulation r = simulate_chain(chain_plant(p), as_chain(feedforward_input(g)),
                                           {{s.x.theta, s.x.theta_dot, s.x.alpha, s.x.alpha_dot}}, 0, 2.0, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  double worst = 0;
  for (const ChainSample& q : r.samples) {
    g.sample(q.t, s);
    worst = std::fmax(worst, std::fabs(q.x[0].theta + q.x[0].alpha - s.y[0]));
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_EQ(r.samples.back().mode[0], FrictionMode::Stuck);
}

TEST(ChainSingleLink, OpenLoopFallWithStickSlipMatches) {
  // Released from a deflected, moving state with 0 V: the motor sticks and slips repeatedly.
  const Parameters<double> p = Parameters<double>::table1();
  const Compared c = compare(p, zero_voltage(), {0.0, 3.0, 0.4, 0.0}, 3.0);
  EXPECT_LE(c.worst_state, 1e-8);
  EXPECT_EQ(c.chain_sticks, c.single_sticks);
  EXPECT_GE(c.chain_sticks, 1);
}

TEST(ChainSingleLink, TorqueInputWithBreakpointsMatches) {
  const Parameters<double> p = Parameters<double>::table1();
  Input in{InputKind::Torque, [](double t) { return t < 0.5 ? 0.0 : (t < 1.2 ? 2.6 : -2.2); }, {0.5, 1.2}};
  const Compared c = compare(p, in, {0.0, 0.0, 0.0, 0.0}, 2.5);
  EXPECT_LE(c.worst_state, 1e-8);
  EXPECT_EQ(c.chain_sticks, c.single_sticks);
  EXPECT_EQ(c.chain_switches, c.single_switches);
  EXPECT_GE(c.chain_switches, 2);
}

}  // namespace
}  // namespace flatarm::sim
