// sim::feedforward_input takes any single-link feed-forward: a via-point sequence (joins and
// theta' sign changes as breakpoints) and a replanned move are tracked by the CVODE plant to a
// nanoradian; a float generator's input is its own float feed-forward.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flatarm/replan.hpp"
#include "flatarm/sequence.hpp"
#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

template <class FF>
double max_error(const FF& ff, const Simulation& r) {
  double worst = 0;
  for (const SimSample& q : r.samples) {
    typename FF::SampleType s;
    ff.sample(q.t, s);
    worst = std::fmax(worst, std::fabs(q.x.theta + q.x.alpha - s.y[0]));
  }
  return worst;
}

template <class FF>
Simulation run(const FF& ff, double t_end) {
  Options o;
  o.output_times = sample_times(0, t_end, 5000);
  typename FF::SampleType s;
  ff.sample(0.0, s);
  return simulate(Parameters<double>::table1(), feedforward_input(ff),
                  {s.x.theta, s.x.theta_dot, s.x.alpha, s.x.alpha_dot}, 0, t_end, o);
}

TEST(FeedforwardInput, SequenceIsTrackedWithJoinsAndSignChangesAsBreakpoints) {
  // Short segments: theta' reverses inside each, so the Coulomb term switches there.
  const Via<double> via[3] = {{0.06, 0.3}, {0.0, 0.6}, {0.1, 0.9}};
  Sequence<double, 4> seq;
  ASSERT_TRUE(seq.plan(Parameters<double>::table1(), 0.0, 0.0, via, 3).ok());
  const Input in = feedforward_input(seq);
  for (double t : {0.0, 0.3, 0.6, 0.9})
    EXPECT_NE(std::find(in.breakpoints.begin(), in.breakpoints.end(), t), in.breakpoints.end()) << t;
  EXPECT_GE(in.breakpoints.size(), 4u + 6u);  // two theta' sign changes per segment
  Sample<double> s;
  seq.sample(0.45, s);
  EXPECT_EQ(in.value(0.45), s.x.voltage);
  const Simulation r = run(seq, 1.5);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_LE(max_error(seq, r), 1e-9);
}

TEST(FeedforwardInput, ReplannedMoveIsTrackedAcrossTheSwitch) {
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(Parameters<double>::table1(), 0.0, 1.0, 0.0, 1.0).ok());
  Replanned<double> rp;
  ASSERT_TRUE(replan_to_rest(g, 0.4, -0.5, 1.8, rp).ok());
  const Input in = feedforward_input(rp);
  EXPECT_NE(std::find(in.breakpoints.begin(), in.breakpoints.end(), 0.4), in.breakpoints.end());
  const Simulation r = run(rp, 2.2);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_LE(max_error(rp, r), 1e-9);
}

TEST(FeedforwardInput, FloatGeneratorDrivesWithItsOwnFloatVoltage) {
  Generatorf gf;
  ASSERT_TRUE(gf.plan_rest_to_rest(Parameters<float>::table1(), 0.0f, 0.06f, 0.0f, 1.0f).ok());
  const Input in = feedforward_input(gf, InputKind::Torque);
  EXPECT_EQ(in.kind, InputKind::Torque);
  for (double t : {0.1, 0.37, 0.8}) {
    Sample<float> s;
    gf.sample(static_cast<float>(t), s);
    EXPECT_EQ(in.value(t), static_cast<double>(s.x.torque));
  }
  EXPECT_EQ(in.breakpoints.front(), 0.0);
  EXPECT_EQ(in.breakpoints.back(), 1.0);
}

TEST(FeedforwardInput, SimulatorErrorsMapOntoTheCoreStatus) {
  Parameters<double> bad = Parameters<double>::table1();
  bad.Ks = -1;
  const Simulation r = simulate(bad, zero_voltage(), {}, 0, 1);
  ASSERT_FALSE(r.ok());
  const Status st = to_status(*r.error);
  EXPECT_EQ(st.result, Result::ParameterNotPositive);
  EXPECT_EQ(st.field, Field::Ks);
  EXPECT_EQ(to_status(SimError{ErrorCode::InvalidInput, ""}).result, Result::InvalidInput);
  EXPECT_EQ(to_status(SimError{ErrorCode::InputNotFinite, ""}).result, Result::InputNotFinite);
  EXPECT_EQ(to_status(SimError{ErrorCode::InputFailed, ""}).result, Result::InputFailed);
  EXPECT_EQ(to_status(SimError{ErrorCode::SolverFailure, ""}).result, Result::SolverFailure);
  EXPECT_EQ(to_status(SimError{ErrorCode::TooManySteps, ""}).result, Result::TooManySteps);
  EXPECT_EQ(to_status(SimError{ErrorCode::TooManySwitches, ""}).result, Result::TooManySwitches);
  EXPECT_EQ(to_status(SimError{ErrorCode::OutOfMemory, ""}).result, Result::OutOfMemory);
  EXPECT_EQ(to_status(SimError{ErrorCode::Stopped, ""}).result, Result::Stopped);
  // The texts agree: the simulator's words are the core's.
  EXPECT_STREQ(describe(ErrorCode::TooManySteps), describe(Result::TooManySteps));
  EXPECT_STREQ(describe(ErrorCode::InputNotFinite), describe(Result::InputNotFinite));
}

}  // namespace
}  // namespace flatarm::sim
