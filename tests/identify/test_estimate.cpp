// Recovery of known parameters from recordings the CVODE plant makes with the excitation:
// exact data (the method's own error), 4096-count encoders at 1 kHz on plants up to 30 % off,
// the same data stored as float, a non-uniform time grid; and the excitation's bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "plant.hpp"
#include "simulated.hpp"
#include "strategy.hpp"
#include "study.hpp"

namespace flatarm::identify::testing {
namespace {

void expect_recovered(const Estimate& e, const Parameters<double>& plant, double tight, double loose) {
  for (std::size_t k = 0; k < kEstimated.size(); ++k) {
    const double truth = field_value(plant, kEstimated[k]);
    const double tol = k < 3 ? tight : loose;  // Ks, JL, m; then Jh, b, fc
    EXPECT_NEAR(e.value[k] / truth, 1.0, tol)
        << field_name(kEstimated[k]) << " = " << e.value[k] << ", plant " << truth;
    EXPECT_GT(e.std_error[k], 0.0);
    const double written = field_value(e.params, kEstimated[k]);
    EXPECT_EQ(written, e.value[k]);
  }
  EXPECT_EQ(e.params.h, Parameters<double>{}.h);  // kept from the nominal file
  EXPECT_EQ(e.params.Km, Parameters<double>{}.Km);
}

TEST(IdentifyEstimate, ExactDataRecoversThePlantToTheMethodsPrecision) {
  const Parameters<double> nominal;
  const double e[6] = {0.2, -0.15, 0.1, 0.25, -0.2, 0.1};
  const Parameters<double> plant = perturbed(nominal, e);
  const Recording r = simulated_recording(nominal, plant, 6.0, 1000, 0.0);
  Estimate est;
  std::string error;
  ASSERT_TRUE(estimate(r, nominal, est, error)) << error;
  expect_recovered(est, plant, 1e-4, 1e-4);
}

// A plant with little friction (fc, b 30 % low, Jh 30 % high) under bangs of 12.96 V (the
// previous excitation's low amplitude): the link drags the motor into short sticks, some in
// the middle of a bang, that the filtered speed does not show. Rows over such a stick carry
// static friction as if it were +-fc; the simulated stick times leave them out (without that,
// fc came out 0.15 % low from these exact data).
TEST(IdentifyEstimate, ExactDataWithShortSticks) {
  const Parameters<double> nominal;
  const double e[6] = {0.2, -0.3, -0.1, 0.3, -0.3, -0.3};
  const Parameters<double> plant = perturbed(nominal, e);
  const double G = nominal.Kg * nominal.Km / nominal.Rm, low = 0.5 * (kVmax + 1.3 * nominal.fc / G);
  const double w_high = (G * kVmax - 0.7 * nominal.fc) / (0.7 * nominal.b + G * nominal.Kg * nominal.Km);
  const double w_low = (G * low - 0.7 * nominal.fc) / (0.7 * nominal.b + G * nominal.Kg * nominal.Km);
  const double blocks[4][2] = {
      {kVmax, 0.45 / w_high}, {low, 0.45 / w_low}, {-kVmax, 0.45 / w_high}, {-low, 0.45 / w_low}};
  Recording r;  // 12 periods of the four blocks +A T, -A 2T, +A T, 0 V 0.3 s, at 1 kHz
  for (int period = 0; period < 12; ++period)
    for (const auto& b : blocks)
      for (const auto& [v, length] : {std::pair{b[0], b[1]}, {-b[0], 2 * b[1]}, {b[0], b[1]}, {0.0, 0.3}})
        for (long k = std::lround(length * 1000); k > 0; --k) {
          r.t.push_back(double(r.t.size()) * 1e-3);
          r.voltage.push_back(v);
        }
  sim::Options opt;
  opt.output_times = r.t;
  opt.rtol = 1e-9;
  opt.atol = 1e-11;
  const sim::Simulation s = sim::simulate(plant, recorded_voltage(r), {}, 0.0, r.t.back(), opt);
  ASSERT_TRUE(s.ok()) << s.error->message;
  int mid_bang_sticks = 0;
  for (std::size_t k = 1; k < s.samples.size(); ++k)
    mid_bang_sticks += s.samples[k].mode == sim::FrictionMode::Stuck &&
                       s.samples[k - 1].mode != sim::FrictionMode::Stuck && r.voltage[k] != 0;
  EXPECT_GT(mid_bang_sticks, 0);  // the case this test is about
  for (const sim::SimSample& q : s.samples) r.theta.push_back(q.x.theta), r.alpha.push_back(q.x.alpha);
  Estimate est;
  std::string error;
  ASSERT_TRUE(estimate(r, nominal, est, error)) << error;
  expect_recovered(est, plant, 1e-4, 1e-4);
}

/// Residual vibration of the comparison's 0.5 s move (0 -> 0.06 rad), the flat feed-forward
/// planned with `planner` and run open loop on the CVODE plant `plant`.
double fast_move_residual(const Parameters<double>& planner, const Parameters<double>& plant) {
  compare::Move mv;
  EXPECT_TRUE(compare::find_move("fast", mv));
  const compare::Strategy s(compare::StrategyKind::Flat, planner, mv, compare::default_gains(planner));
  const compare::RunOptions opt;
  const compare::Trace tr = compare::simulate(s, plant, mv.y1, s.end_time() + opt.window, opt);
  return compare::measure(tr, s.end_time(), mv.y2).residual;
}

struct Case {
  double e[6];
};

class QuantizedPlants : public ::testing::TestWithParam<Case> {};

// Ks, JL and m within 1 %; Jh, b and fc within 5 % (the targets), from the default experiment.
TEST_P(QuantizedPlants, TargetsMet) {
  const Parameters<double> nominal;
  const Parameters<double> plant = perturbed(nominal, GetParam().e);
  const Recording r = simulated_recording(nominal, plant, kDefaultDuration);
  Estimate est;
  std::string error;
  ASSERT_TRUE(estimate(r, nominal, est, error)) << error;
  expect_recovered(est, plant, 0.01, 0.05);
  // fc is what the feed-forward needs most precisely: the 0.5 s move's residual vibration
  // grows by ~3e-4 rad per 0.1 % of fc error. The estimator's error is ~0.02 % here.
  EXPECT_NEAR(est.value[5] / plant.fc, 1.0, 1e-3);
  // The target itself: the move planned with the identified file leaves at most 1e-4 rad of
  // residual vibration on the plant (2.4e-5 rad at most on these three).
  EXPECT_LE(fast_move_residual(est.params, plant), 1e-4);
  EXPECT_GT(est.fit.motor_positive, 0u);
  EXPECT_GT(est.fit.motor_negative, 0u);
  EXPECT_LT(est.fit.motor_rows, est.fit.link_rows);  // stuck phases are left out
}

INSTANTIATE_TEST_SUITE_P(Identify, QuantizedPlants,
                         ::testing::Values(Case{{0.3, -0.3, 0.3, -0.3, 0.3, -0.3}},
                                           Case{{-0.3, 0.3, -0.3, 0.3, -0.3, 0.3}},
                                           Case{{-0.2, 0.1, 0.25, -0.15, 0.3, 0.3}}),
                         [](const auto& info) { return "plant" + std::to_string(info.index); });

// The same recording written in single precision (a float logger): the targets still hold.
TEST(IdentifyEstimate, FloatRecording) {
  const Parameters<double> nominal;
  const double e[6] = {0.2, -0.3, -0.1, 0.3, -0.3, -0.3};
  const Parameters<double> plant = perturbed(nominal, e);
  Recording r = simulated_recording(nominal, plant, kDefaultDuration);
  for (std::size_t k = 0; k < r.size(); ++k) {
    r.t[k] = static_cast<float>(r.t[k]);
    r.voltage[k] = static_cast<float>(r.voltage[k]);
    r.theta[k] = static_cast<float>(r.theta[k]);
    r.alpha[k] = static_cast<float>(r.alpha[k]);
  }
  Estimate est;
  std::string error;
  ASSERT_TRUE(estimate(r, nominal, est, error)) << error;
  expect_recovered(est, plant, 0.01, 0.05);
}

// Samples jittered by up to +-0.3 ms around the 1 kHz grid (exact angles, the voltage held
// from each sample): the filter integrates over the actual spacing.
TEST(IdentifyEstimate, NonUniformTime) {
  const Parameters<double> nominal;
  Recording grid;
  std::string error;
  ASSERT_TRUE(design_experiment(nominal, kVmax, 6.0, 1000, grid.t, grid.voltage, error)) << error;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-3e-4, 3e-4);
  for (std::size_t k = 1; k + 1 < grid.size(); ++k) grid.t[k] += jitter(rng);
  const double e[6] = {-0.1, 0.2, 0.1, -0.2, 0.1, 0.2};
  const Parameters<double> plant = perturbed(nominal, e);
  sim::Options opt;
  opt.output_times = grid.t;
  const sim::Simulation s = sim::simulate(plant, recorded_voltage(grid), {}, 0.0, grid.t.back(), opt);
  ASSERT_TRUE(s.ok()) << s.error->message;
  for (const sim::SimSample& q : s.samples) grid.theta.push_back(q.x.theta), grid.alpha.push_back(q.x.alpha);
  Estimate est;
  ASSERT_TRUE(estimate(grid, nominal, est, error)) << error;
  expect_recovered(est, plant, 0.01, 0.05);
}

// |V| <= vmax, the motor slides both ways, and the link stays within pi/2 of its start on the
// nominal plant and on the fastest and slowest plants 30 % off.
TEST(IdentifyExperiment, BoundsOnNominalAndOffPlants) {
  const Parameters<double> nominal;
  const double corners[][6] = {{0, 0, 0, 0, 0, 0},
                               {-0.3, -0.3, -0.3, -0.3, -0.3, -0.3},
                               {0.3, 0.3, 0.3, 0.3, 0.3, 0.3},
                               {-0.3, 0.3, -0.3, -0.3, -0.3, -0.3}};
  for (const auto& e : corners) {
    const Recording r = simulated_recording(nominal, perturbed(nominal, e), kDefaultDuration, 1000, 0.0);
    double ymax = 0, vmax = 0, thmin = 0, thmax = 0;
    for (std::size_t k = 0; k < r.size(); ++k) {
      ymax = std::fmax(ymax, std::fabs(r.theta[k] + r.alpha[k]));
      vmax = std::fmax(vmax, std::fabs(r.voltage[k]));
      thmin = std::fmin(thmin, r.theta[k]);
      thmax = std::fmax(thmax, r.theta[k]);
    }
    EXPECT_LT(ymax, 3.14159265358979 / 2) << "plant Ks " << e[0];
    EXPECT_LE(vmax, kVmax);
    EXPECT_GT(thmax, 0.1);
    EXPECT_LT(thmin, -0.1);
  }
}

TEST(IdentifyExperiment, RejectsUnusableSettings) {
  Parameters<double> p;
  std::vector<double> t, v;
  std::string error;
  EXPECT_FALSE(design_experiment(p, kVmax, 0.0, 1000, t, v, error));
  EXPECT_FALSE(design_experiment(p, kVmax, 10.0, 10, t, v, error));
  EXPECT_FALSE(design_experiment(p, 8.0, 10.0, 1000, t, v, error));  // 8 V: below what fc needs to break away
  EXPECT_NE(error.find("vmax"), std::string::npos) << error;
}

}  // namespace
}  // namespace flatarm::identify::testing
