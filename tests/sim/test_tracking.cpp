// The paper's claim, checked on the reference plant: the feed-forward applied open loop moves
// the arm along y*(t) (Table 1 plant = planner, stick-slip friction, voltage input).

#include <gtest/gtest.h>

#include <cmath>

#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

struct Move {
  double y2, duration;
};

class Tracking : public ::testing::TestWithParam<Method> {
 protected:
  Simulation run(const Generatord& g, double t_end, InputKind kind = InputKind::Voltage) {
    Options o;
    o.method = GetParam();
    o.output_times = sample_times(0, t_end, 10000);  // 10 kHz: also between the plan's samples
    return simulate(Parameters<double>::table1(), feedforward_input(g, kind), test::planned_state(g, 0), 0,
                    t_end, o);
  }
};

TEST_P(Tracking, PaperMoveWithinOneNanoradianAndEndsStuck) {
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok());
  const Simulation r = run(g, 2.0);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_LE(test::max_tracking_error(g, r), 1e-9);
  // Breaks away at t1 at once (slips from the first sample on) and sticks again at t2.
  EXPECT_EQ(r.samples[1].mode, FrictionMode::SlipPositive);
  EXPECT_GT(r.samples[1].x.theta_dot, 0.0);
  const SimSample& last = r.samples.back();
  EXPECT_EQ(last.mode, FrictionMode::Stuck);
  EXPECT_EQ(last.x.theta_dot, 0.0);
  EXPECT_LE(std::fabs(last.x.alpha_dot), 1e-9);
  EXPECT_NEAR(last.x.theta + last.x.alpha, 0.06, 1e-9);
  EXPECT_EQ(r.stats.sticks, 1);
  EXPECT_EQ(r.stats.slips, 1);
}

TEST_P(Tracking, FastMoveWithThetaDotReversalWithinOneNanoradian) {
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 0.3).ok());
  // The plan's motor really runs backwards for a while: two sign changes of theta'.
  const std::vector<double> changes = theta_dot_sign_changes(g);
  ASSERT_EQ(changes.size(), 2u);
  EXPECT_LT(test::planned_state(g, 0.5 * (changes[0] + changes[1])).theta_dot, 0.0);
  EXPECT_GT(test::planned_state(g, 0.5 * changes[0]).theta_dot, 0.0);

  const Simulation r = run(g, 1.3);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_LE(test::max_tracking_error(g, r), 1e-9);
  bool went_back = false;
  for (const SimSample& s : r.samples) went_back = went_back || s.mode == FrictionMode::SlipNegative;
  EXPECT_TRUE(went_back);
  EXPECT_EQ(r.samples.back().mode, FrictionMode::Stuck);
  EXPECT_EQ(r.samples.back().x.theta_dot, 0.0);
}

TEST_P(Tracking, TorqueFeedForwardTracksToo) {
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok());
  const Simulation r = run(g, 2.0, InputKind::Torque);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_LE(test::max_tracking_error(g, r), 1e-9);
}

TEST_P(Tracking, ModelMismatchLeavesAVisibleError) {
  // 10 % more link inertia in the plant than in the plan: the same feed-forward misses.
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok());
  Parameters<double> plant = Parameters<double>::table1();
  plant.JL *= 1.1;
  Options o;
  o.method = GetParam();
  o.output_times = sample_times(0, 2, 1000);
  const Simulation r = simulate(plant, feedforward_input(g), test::planned_state(g, 0), 0, 2, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_GT(test::max_tracking_error(g, r), 1e-5);
}

TEST_P(Tracking, ZeroOrderHoldLagsByHalfASample) {
  // A controller's sample-and-hold at period T delays the voltage by T/2 on average, so y lags
  // y* by about max|y'| T/2 (0.1477 rad/s * 0.5 ms = 7.4e-5 rad for the paper's move).
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 0.06, 0.0, 1.0).ok());
  Options o;
  o.method = GetParam();
  o.output_times = sample_times(0, 2, 1000);
  const double T = 1e-3;
  const Simulation r = simulate(Parameters<double>::table1(), zero_order_hold(feedforward_input(g), 0, T, 2),
                                test::planned_state(g, 0), 0, 2, o);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_GE(r.stats.pieces, 2000);  // a restart at every sample
  double peak_speed = 0;
  for (double t = 0; t <= 1; t += 1e-3) {
    Sample<double> s;
    g.sample(t, s);
    peak_speed = std::fmax(peak_speed, std::fabs(s.y[1]));
  }
  EXPECT_NEAR(test::max_tracking_error(g, r), peak_speed * T / 2, 0.05 * peak_speed * T / 2);
}

INSTANTIATE_TEST_SUITE_P(Methods, Tracking, ::testing::Values(Method::Adams, Method::Bdf),
                         [](const auto& info) { return info.param == Method::Adams ? "Adams" : "Bdf"; });

}  // namespace
}  // namespace flatarm::sim
