// The chain plant's failures are reported, never a hang: bad plant and run arguments, a
// throwing or non-finite input, a singular mass matrix, the step and switch budgets.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "chain_examples.hpp"

namespace flatarm::sim {
namespace {

std::vector<PlantState> rest() { return {{-M_PI / 2, 0, 0, 0}, {0, 0, 0, 0}}; }

ChainInput wobble() {
  ChainInput in;
  in.kinds = {InputKind::Torque, InputKind::Torque};
  in.value = [](double t, double* u) {
    u[0] = 3.0 * std::sin(7.0 * t);
    u[1] = 1.5 * std::sin(11.0 * t);
  };
  return in;
}

ErrorCode code_of(const ChainSimulation& r) { return r.error ? r.error->code : ErrorCode::SolverFailure; }

TEST(ChainErrors, BadPlantIsInvalidParameterNamingTheJoint) {
  ChainPlant p = test::two_link();
  p.drives[1].Ks = 0;
  const ChainSimulation r = simulate_chain(p, wobble(), rest(), 0, 1);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error->code, ErrorCode::InvalidParameter);
  EXPECT_NE(r.error->message.find("joint 1: Ks"), std::string::npos) << r.error->message;
  p = test::two_link();
  p.joints[0].axis = Eigen::Vector3d(0, 2, 0);
  EXPECT_EQ(code_of(simulate_chain(p, wobble(), rest(), 0, 1)), ErrorCode::InvalidParameter);
}

TEST(ChainErrors, BadRunArgumentsAreInvalidInput) {
  const ChainPlant p = test::two_link();
  EXPECT_EQ(code_of(simulate_chain(p, wobble(), {{0, 0, 0, 0}}, 0, 1)), ErrorCode::InvalidInput);
  ChainInput one_kind = wobble();
  one_kind.kinds.pop_back();
  EXPECT_EQ(code_of(simulate_chain(p, one_kind, rest(), 0, 1)), ErrorCode::InvalidInput);
  EXPECT_EQ(code_of(simulate_chain(p, wobble(), rest(), 1, 1)), ErrorCode::InvalidInput);
  Options o;
  o.output_times = {0.5, 0.2};
  EXPECT_EQ(code_of(simulate_chain(p, wobble(), rest(), 0, 1, o)), ErrorCode::InvalidInput);
  ChainInput none = wobble();
  none.value = nullptr;
  EXPECT_EQ(code_of(simulate_chain(p, none, rest(), 0, 1)), ErrorCode::InvalidInput);
}

TEST(ChainErrors, InputFailuresAreReported) {
  const ChainPlant p = test::two_link();
  ChainInput nan = wobble();
  nan.value = [](double t, double* u) {
    u[0] = t > 0.3 ? std::nan("") : 0.0;
    u[1] = 0;
  };
  const ChainSimulation a = simulate_chain(p, nan, rest(), 0, 1);
  EXPECT_EQ(code_of(a), ErrorCode::InputNotFinite);
  ChainInput throws = wobble();
  throws.value = [](double t, double*) {
    if (t > 0.3) throw std::runtime_error("sensor gone");
  };
  const ChainSimulation b = simulate_chain(p, throws, rest(), 0, 1);
  ASSERT_EQ(code_of(b), ErrorCode::InputFailed);
  EXPECT_NE(b.error->message.find("sensor gone"), std::string::npos) << b.error->message;
}

TEST(ChainErrors, SingularMassMatrixIsASolverFailure) {
  ChainPlant p = test::two_link();
  p.links[1].mass = 0;
  p.links[1].inertia.setZero();  // the elbow moves nothing: M is singular
  const ChainSimulation r = simulate_chain(p, wobble(), rest(), 0, 1);
  ASSERT_EQ(code_of(r), ErrorCode::SolverFailure);
  EXPECT_NE(r.error->message.find("mass matrix"), std::string::npos) << r.error->message;
}

TEST(ChainErrors, StepAndSwitchBudgetsEndTheRun) {
  const ChainPlant p = test::two_link();
  Options o;
  o.max_steps = 50;
  const ChainSimulation a = simulate_chain(p, wobble(), rest(), 0, 3, o);
  EXPECT_EQ(code_of(a), ErrorCode::TooManySteps);
  EXPECT_LE(a.stats.steps, 50);
  Options s;
  s.max_switches = 3;
  const ChainSimulation b = simulate_chain(p, wobble(), rest(), 0, 3, s);
  EXPECT_EQ(code_of(b), ErrorCode::TooManySwitches);
  EXPECT_EQ(b.stats.switches, 4);
  // Without the budgets the same runs complete, switching more often.
  const ChainSimulation c = simulate_chain(p, wobble(), rest(), 0, 3);
  ASSERT_TRUE(c.ok()) << c.error->message;
  EXPECT_GT(c.stats.switches, 3);
}

}  // namespace
}  // namespace flatarm::sim
