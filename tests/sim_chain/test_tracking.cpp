// The chain's flat feed-forward (the core's Newton-Euler in Taylor arithmetic) on the chain
// plant (Newton-Euler in double, CVODE, stick-slip): exact model, so the links follow q*(t).
// Moves where a motor's theta' changes sign inside the move (a joint held at q = const whose
// motor must still move against the coupling torques) are included.

#include <gtest/gtest.h>

#include <cmath>

#include "chain_examples.hpp"
#include "flatarm/sim/chain_feedforward.hpp"

namespace flatarm::sim {
namespace {

template <int N>
struct Tracked {
  double worst{0};
  int reversals{0};  ///< planned theta' sign changes inside the move, all joints
  ChainSimulation sim;
};

template <int N>
Tracked<N> track(const ChainPlant& plant, const std::array<double, N>& from, const std::array<double, N>& to,
                 double t_end, InputKind kind) {
  Tracked<N> out;
  chain::ChainGenerator<double, N> g;
  const Status st = g.plan_rest_to_rest(test::description<N>(plant), from, to, 0.0, 1.0);
  EXPECT_TRUE(st.ok()) << describe(st.result);
  if (!st.ok()) return out;
  const ChainInput in = chain_feedforward_input(g, kind);
  for (double b : in.breakpoints) out.reversals += b > 0 && b < 1;
  Options o;
  o.output_times = sample_times(0, t_end, 2000);
  out.sim = simulate_chain(plant, in, planned_states(g, 0.0), 0, t_end, o);
  EXPECT_TRUE(out.sim.ok()) << out.sim.error->message;
  chain::ChainSample<double, N> s{};
  for (const ChainSample& q : out.sim.samples) {
    g.sample(q.t, s);
    for (int j = 0; j < N; ++j)
      out.worst = std::fmax(out.worst, std::fabs(q.x[static_cast<std::size_t>(j)].theta +
                                                 q.x[static_cast<std::size_t>(j)].alpha - s.y[j][0]));
  }
  return out;
}

TEST(ChainTracking, TwoLinkWithinTenNanoradians) {
  for (InputKind kind : {InputKind::Voltage, InputKind::Torque}) {
    const Tracked<2> r = track<2>(test::two_link(), {-M_PI / 2, 0.0}, {-M_PI / 2 + 0.8, -0.6}, 2.0, kind);
    EXPECT_LE(r.worst, 1e-8);
    // The motors stop with the links and stay held.
    for (FrictionMode m : r.sim.samples.back().mode) EXPECT_EQ(m, FrictionMode::Stuck);
  }
}

TEST(ChainTracking, TwoLinkHeldElbowMotorReverses) {
  // The elbow link stays at q = 0 while the shoulder swings: its motor follows the coupling
  // torque (theta = q + tau_L/Ks) forth and back.
  const Tracked<2> r =
      track<2>(test::two_link(), {-M_PI / 2, 0.0}, {-M_PI / 2 + 1.0, 0.0}, 2.0, InputKind::Voltage);
  EXPECT_GE(r.reversals, 1);
  EXPECT_LE(r.worst, 1e-8);
  EXPECT_GE(r.sim.stats.slips[1], 2);  // the elbow motor slipped both ways
}

TEST(ChainTracking, SixJointWithinTenNanoradians) {
  const Tracked<6> r = track<6>(test::six_joint(), {0.0, -0.3, 0.5, 0.0, 0.2, 0.0},
                                {0.7, 0.2, 0.1, 0.0, -0.4, 0.5}, 1.5, InputKind::Voltage);
  EXPECT_GE(r.reversals, 1);  // joint 3 is held, its motor reverses
  EXPECT_LE(r.worst, 1e-8);
}

}  // namespace
}  // namespace flatarm::sim
