// The streaming API (SampleStream): the same samples, bit for bit, as the kept ones, none
// retained, a sink that stops the run, checked output times; and allocation failure reported
// as OutOfMemory wherever the input function fails to allocate.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <new>
#include <vector>

#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

const Parameters<double> kTable1 = Parameters<double>::table1();

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_identical(const SimSample& a, const SimSample& b) {
  EXPECT_TRUE(same_bits(a.t, b.t));
  EXPECT_TRUE(same_bits(a.x.theta, b.x.theta)) << a.t;
  EXPECT_TRUE(same_bits(a.x.theta_dot, b.x.theta_dot)) << a.t;
  EXPECT_TRUE(same_bits(a.x.alpha, b.x.alpha)) << a.t;
  EXPECT_TRUE(same_bits(a.x.alpha_dot, b.x.alpha_dot)) << a.t;
  EXPECT_TRUE(same_bits(a.input, b.input)) << a.t;
  EXPECT_TRUE(same_bits(a.friction, b.friction)) << a.t;
  EXPECT_EQ(a.mode, b.mode) << a.t;
}

TEST(Stream, TheSamplesAreThoseKeptBitForBitAndNoneIsRetained) {
  // The paper's move with a hold: slip, then stuck (one switch), 2001 samples at 1 kHz.
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(kTable1, 0.0, 0.06, 0.0, 1.0).ok());
  const Input in = feedforward_input(g);
  const PlantState x0 = test::planned_state(g, 0);
  Options o;
  o.output_times = sample_times(0, 2, 1000);
  const Simulation kept = simulate(kTable1, in, x0, 0, 2, o);
  ASSERT_TRUE(kept.ok()) << kept.error->message;

  std::vector<SimSample> got;
  SampleStream s;
  s.count = o.output_times.size();
  s.time = [&o](std::uint64_t k) { return o.output_times[k]; };
  s.sink = [&got](const SimSample& q) {
    got.push_back(q);
    return true;
  };
  const Simulation streamed = simulate(kTable1, in, x0, 0, 2, Options{}, s);
  ASSERT_TRUE(streamed.ok()) << streamed.error->message;
  EXPECT_TRUE(streamed.samples.empty());
  EXPECT_EQ(streamed.sample_count, kept.samples.size());
  ASSERT_EQ(got.size(), kept.samples.size());
  for (std::size_t k = 0; k < got.size(); ++k) expect_identical(got[k], kept.samples[k]);
  ASSERT_TRUE(streamed.last.has_value());
  expect_identical(*streamed.last, kept.samples.back());
  EXPECT_EQ(streamed.stats.steps, kept.stats.steps);
  EXPECT_EQ(streamed.stats.switches, kept.stats.switches);
}

TEST(Stream, AMillionSamplesRetainNothing) {
  // The output times are a function: nothing of size count is allocated either.
  SampleStream s;
  s.count = 1000001;
  s.time = [](std::uint64_t k) { return std::fmin(static_cast<double>(k) * 1e-6, 1.0); };
  std::uint64_t seen = 0;
  double last_t = -1;
  s.sink = [&](const SimSample& q) {
    EXPECT_GE(q.t, last_t);
    last_t = q.t;
    ++seen;
    return true;
  };
  const Simulation r = simulate(kTable1, zero_voltage(), PlantState{0.5, 0, 0, 0}, 0, 1, Options{}, s);
  ASSERT_TRUE(r.ok()) << r.error->message;
  EXPECT_EQ(seen, s.count);
  EXPECT_EQ(r.sample_count, s.count);
  EXPECT_TRUE(r.samples.empty());
  EXPECT_EQ(r.samples.capacity(), 0u);
  EXPECT_EQ(last_t, 1.0);
}

TEST(Stream, ASinkReturningFalseStopsTheRun) {
  SampleStream s;
  s.count = 1001;
  s.time = [](std::uint64_t k) { return static_cast<double>(k) * 1e-3; };
  int calls = 0;
  s.sink = [&calls](const SimSample&) { return ++calls < 10; };
  const Simulation r = simulate(kTable1, zero_voltage(), PlantState{0.5, 0, 0, 0}, 0, 1, Options{}, s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::Stopped);
  EXPECT_EQ(calls, 10);
  EXPECT_EQ(r.sample_count, 10u);
}

TEST(Stream, OutputTimesAreCheckedBeforeAnythingRuns) {
  int calls = 0;
  SampleStream s;
  s.sink = [&calls](const SimSample&) { return ++calls > 0; };
  s.count = 3;
  for (const auto& times :
       {std::vector<double>{0, 0.5, 0.4}, std::vector<double>{0, 0.5, 2}, std::vector<double>{0, NAN, 1}}) {
    s.time = [times](std::uint64_t k) { return times[k]; };
    const Simulation r = simulate(kTable1, zero_voltage(), PlantState{}, 0, 1, Options{}, s);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->code, ErrorCode::InvalidInput) << r.error->message;
  }
  SampleStream no_sink;
  EXPECT_EQ(simulate(kTable1, zero_voltage(), PlantState{}, 0, 1, Options{}, no_sink).error->code,
            ErrorCode::InvalidInput);
  EXPECT_EQ(calls, 0);
}

TEST(Stream, AllocationFailureIsOutOfMemoryNotAnInputError) {
  // Inside CVODE's right-hand side (t > 0.5) and outside it (the mode decision at t0).
  for (double when : {0.5, -1.0}) {
    const Input in{InputKind::Voltage,
                   [when](double t) -> double {
                     if (t > when) throw std::bad_alloc();
                     return 0.0;
                   },
                   {}};
    const Simulation r = simulate(kTable1, in, PlantState{1, 0, 0, 0}, 0, 1);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error->code, ErrorCode::OutOfMemory) << when << ": " << r.error->message;
    EXPECT_STREQ(describe(r.error->code), "out of memory");
  }
  // A sink that cannot allocate.
  SampleStream s;
  s.sink = [](const SimSample&) -> bool { throw std::bad_alloc(); };
  const Simulation r = simulate(kTable1, zero_voltage(), PlantState{1, 0, 0, 0}, 0, 1, Options{}, s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::OutOfMemory);
}

}  // namespace
}  // namespace flatarm::sim
