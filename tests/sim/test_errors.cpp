// Bad input and solver failures come back as errors with a message; nothing hangs or throws.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim_test.hpp"

namespace flatarm::sim {
namespace {

const Parameters<double> kTable1 = Parameters<double>::table1();
constexpr PlantState kRest{};

TEST(Errors, InvalidPlantParameterIsNamed) {
  Parameters<double> p = kTable1;
  p.Jh = -1;
  const Simulation r = simulate(p, zero_voltage(), kRest, 0, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::InvalidParameter);
  EXPECT_NE(r.error->message.find("Jh"), std::string::npos) << r.error->message;
}

TEST(Errors, InvalidArgumentsAreRejected) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto code = [](const Simulation& r) {
    return r.ok() ? std::string("ok") : std::string(describe(r.error->code));
  };
  const std::string invalid = describe(ErrorCode::InvalidInput);
  EXPECT_EQ(code(simulate(kTable1, Input{}, kRest, 0, 1)), invalid);
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), kRest, 1, 1)), invalid);
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), kRest, 0, nan)), invalid);
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), PlantState{nan, 0, 0, 0}, 0, 1)), invalid);
  Options o;
  o.rtol = 0;
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), kRest, 0, 1, o)), invalid);
  o = {};
  o.output_times = {0.5, 0.2};
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), kRest, 0, 1, o)), invalid);
  o.output_times = {0.5, 1.5};
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), kRest, 0, 1, o)), invalid);
  o = {};
  o.tanh_velocity = -1;
  EXPECT_EQ(code(simulate(kTable1, zero_voltage(), kRest, 0, 1, o)), invalid);
  Input bad = zero_voltage();
  bad.breakpoints = {nan};
  EXPECT_EQ(code(simulate(kTable1, bad, kRest, 0, 1)), invalid);
}

TEST(Errors, NonFiniteInputStopsWithTheTime) {
  const Input in{InputKind::Voltage, [](double t) { return t < 0.25 ? 0.0 : std::nan(""); }, {}};
  const Simulation r = simulate(kTable1, in, PlantState{1, 0, 0, 0}, 0, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::InputNotFinite);
  EXPECT_NE(r.error->message.find("0.25"), std::string::npos) << r.error->message;
}

TEST(Errors, ThrowingInputIsReported) {
  const Input in{InputKind::Voltage,
                 [](double t) -> double {
                   if (t > 0.5) throw std::runtime_error("sensor unplugged");
                   return 0.0;
                 },
                 {}};
  const Simulation r = simulate(kTable1, in, PlantState{1, 0, 0, 0}, 0, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::InputFailed);
  EXPECT_NE(r.error->message.find("sensor unplugged"), std::string::npos) << r.error->message;
}

TEST(Errors, StepBudgetIsEnforced) {
  Options o;
  o.max_steps = 20;
  const Simulation r = simulate(kTable1, zero_voltage(), PlantState{1, 0, 0, 0}, 0, 10, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::TooManySteps);
  EXPECT_LE(r.stats.steps, 20);
}

TEST(Errors, SwitchBudgetIsEnforced) {
  Generatord g;
  ASSERT_TRUE(g.plan_rest_to_rest(kTable1, 0.0, 0.06, 0.0, 1.0).ok());
  Options o;
  o.max_switches = 0;  // the move needs one (slip -> stuck at t2)
  const Simulation r = simulate(kTable1, feedforward_input(g), test::planned_state(g, 0), 0, 2, o);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::TooManySwitches);
}

TEST(Errors, SolverFailureCarriesCvodesMessage) {
  // A torque that overflows the states: CVODE gives up and says why.
  const Input in{InputKind::Torque, [](double t) { return std::exp(800 * t); }, {}};
  const Simulation r = simulate(kTable1, in, kRest, 0, 2);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.error->code == ErrorCode::SolverFailure || r.error->code == ErrorCode::InputNotFinite)
      << describe(r.error->code) << ": " << r.error->message;
  EXPECT_FALSE(r.error->message.empty());
}

}  // namespace
}  // namespace flatarm::sim
