// The generator: validation with the bad field named, unchanged on failure, the paper's move,
// and no heap allocation in plan() and sample().

#include <vector>

#include "alloc_counter.hpp"
#include "flatarm/generator.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

template <class Scalar>
class GeneratorTest : public ::testing::Test {};
using Scalars = ::testing::Types<double, float>;
TYPED_TEST_SUITE(GeneratorTest, Scalars);

TYPED_TEST(GeneratorTest, PlanAndSampleNeverAllocate) {
  using S = TypeParam;
  Generator<S> gen;
  Sample<S> s{};
  BoundaryJet<S, 4> a{S(0.1), S(0.2), S(-0.3), S(0.4), S(0)}, b{S(1), S(0), S(0.5), S(0), S(0)};
  const long before = test::allocations();
  S sum = 0;
  for (int i = 0; i < 100; ++i) {
    (void)gen.plan(Parameters<S>::table1(), a, b, S(0), S(1 + i % 3));
    for (int k = -10; k < 1100; ++k) {
      gen.sample(S(k) / S(1000), s);
      sum += s.x.voltage;
    }
  }
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
  // The counter works: a vector allocates.
  {
    std::vector<int> v(10);
    (void)v;
  }
  EXPECT_GT(test::allocations() - before, 0);
}

TYPED_TEST(GeneratorTest, InvalidParametersAreNamedAndLeaveThePlanUnchanged) {
  using S = TypeParam;
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  struct Case {
    Field field;
    S value;
    Result error;
  };
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const Case cases[] = {
      {Field::m, S(0), Result::ParameterNotPositive},
      {Field::Ks, S(-1), Result::ParameterNotPositive},
      {Field::Km, S(0), Result::ParameterNotPositive},
      {Field::Kg, S(-70), Result::ParameterNotPositive},
      {Field::Jh, S(0), Result::ParameterNotPositive},
      {Field::JL, S(0), Result::ParameterNotPositive},
      {Field::Rm, S(0), Result::ParameterNotPositive},
      {Field::b, S(-0.1), Result::ParameterNegative},
      {Field::fc, S(-1), Result::ParameterNegative},
      {Field::g, nan, Result::ParameterNotFinite},
      {Field::h, std::numeric_limits<S>::infinity(), Result::ParameterNotFinite},
      {Field::eta_g, S(1.5), Result::ParameterNotEfficiency},
      {Field::eta_m, S(0), Result::ParameterNotEfficiency},
  };
  for (const Case& c : cases) {
    Parameters<S> p = Parameters<S>::table1();
    field_ref(p, c.field) = c.value;
    const Status st = gen.plan_rest_to_rest(p, S(0), S(1), S(0), S(2));
    EXPECT_EQ(st.result, c.error) << field_name(c.field);
    EXPECT_EQ(st.field, c.field) << field_name(c.field);
    EXPECT_TRUE(is_parameter_error(st.result));
    EXPECT_EQ(gen.polynomial().t2(), S(1));
    EXPECT_EQ(gen.polynomial().end_jet()[0], S(0.06));
  }
  // Zero friction and negative h are physical.
  Parameters<S> p = Parameters<S>::table1();
  p.b = p.fc = S(0);
  p.h = S(-0.06);
  EXPECT_TRUE(gen.plan_rest_to_rest(p, S(0), S(1), S(0), S(2)).ok());
}

// The model of the last plan made from parameters is reused when the parameters are the same
// bits; any other parameters, or a plan from a model in between, make the model anew. The
// model after each plan must equal Model::make of that plan's parameters, field by field.
TYPED_TEST(GeneratorTest, ModelIsReusedOnlyForTheSameParameters) {
  using S = TypeParam;
  auto same_model = [](const Model<S>& a, const Model<S>& b) {
    return a.mgh == b.mgh && a.Ks == b.Ks && a.inv_Ks == b.inv_Ks && a.JL == b.JL && a.Jh == b.Jh &&
           a.b == b.b && a.fc == b.fc && a.k_emf == b.k_emf && a.amps_per_nm == b.amps_per_nm &&
           a.Rm == b.Rm && a.alpha_per_sin == b.alpha_per_sin && a.alpha_per_yddot == b.alpha_per_yddot &&
           a.volts_per_nm == b.volts_per_nm && a.range_gain == b.range_gain;
  };
  auto made = [](const Parameters<S>& p) {
    Model<S> m{};
    EXPECT_TRUE(Model<S>::make(p, m).ok());
    return m;
  };
  Generator<S> gen;
  const Parameters<S> p1 = Parameters<S>::table1();
  Parameters<S> p2 = p1;
  p2.fc = S(1.5);
  ASSERT_TRUE(gen.plan_rest_to_rest(p1, S(0), S(0.06), S(0), S(1)).ok());
  EXPECT_TRUE(same_model(gen.model(), made(p1)));
  ASSERT_TRUE(gen.plan_rest_to_rest(p2, S(0), S(0.06), S(0), S(1)).ok());
  EXPECT_TRUE(same_model(gen.model(), made(p2)));
  EXPECT_EQ(gen.model().fc, S(1.5));
  // Same bits again: reused, and the plan is the one a fresh generator makes.
  ASSERT_TRUE(gen.plan_rest_to_rest(p2, S(0), S(0.5), S(0), S(2)).ok());
  Generator<S> fresh;
  ASSERT_TRUE(fresh.plan_rest_to_rest(p2, S(0), S(0.5), S(0), S(2)).ok());
  EXPECT_TRUE(same_model(gen.model(), fresh.model()));
  Sample<S> a{}, b{};
  for (int k = 0; k <= 20; ++k) {
    gen.sample(S(k) / S(10), a);
    fresh.sample(S(k) / S(10), b);
    EXPECT_EQ(a.x.voltage, b.x.voltage) << k;
  }
  // -0 and +0 are different bits: a new model (b = -0 is valid), still equal to make's.
  Parameters<S> p3 = p2;
  p3.b = S(0);
  ASSERT_TRUE(gen.plan_rest_to_rest(p3, S(0), S(0.06), S(0), S(1)).ok());
  p3.b = -S(0);
  ASSERT_TRUE(gen.plan_rest_to_rest(p3, S(0), S(0.06), S(0), S(1)).ok());
  EXPECT_TRUE(same_model(gen.model(), made(p3)));
  EXPECT_TRUE(std::signbit(gen.model().b));
  // A plan from another model in between: the parameters of before no longer describe it.
  ASSERT_TRUE(gen.plan(made(p1), at_rest<S, 4>(S(0)), at_rest<S, 4>(S(0.06)), S(0), S(1)).ok());
  EXPECT_TRUE(same_model(gen.model(), made(p1)));
  ASSERT_TRUE(gen.plan_rest_to_rest(p3, S(0), S(0.06), S(0), S(1)).ok());
  EXPECT_TRUE(same_model(gen.model(), made(p3)));
  // A failed plan (bad times) with new parameters leaves model and reuse as they were.
  EXPECT_FALSE(gen.plan_rest_to_rest(p1, S(0), S(0.06), S(1), S(1)).ok());
  EXPECT_TRUE(same_model(gen.model(), made(p3)));
  // Invalid parameters are refused even right after a plan with valid ones.
  Parameters<S> bad = p3;
  bad.Ks = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(gen.plan_rest_to_rest(bad, S(0), S(0.06), S(0), S(1)).result, Result::ParameterNotFinite);
  EXPECT_TRUE(same_model(gen.model(), made(p3)));
}

TEST(Parameters, NamesRoundTrip) {
  for (const auto& f : kFields) EXPECT_EQ(field_from_name(f.name), f.field);
  EXPECT_EQ(field_from_name("mass"), Field::none);
  EXPECT_EQ(field_from_name(""), Field::none);
  EXPECT_STREQ(field_name(Field::fc), "fc");
}

TEST(Generator, PaperMoveEndsAtTheTargetHoldingGravity) {
  Generatord gen;
  const auto p = Parameters<double>::table1();
  ASSERT_TRUE(gen.plan_rest_to_rest(p, 0.0, 0.06, 0.0, 1.0).ok());
  Sample<double> s{};
  EXPECT_EQ(gen.sample(0.5, s), Phase::Moving);
  EXPECT_NEAR(s.y[0], 0.03, 1e-15);  // the rest-to-rest polynomial is point-symmetric
  EXPECT_EQ(gen.sample(2.0, s), Phase::After);
  EXPECT_EQ(s.y[0], 0.06);
  EXPECT_EQ(s.x.theta_dot, 0.0);
  EXPECT_NEAR_REL(s.x.torque, -p.m * p.g * p.h * std::sin(0.06), 1e-14);
  EXPECT_EQ(gen.sample(-1.0, s), Phase::Before);
  EXPECT_EQ(s.x.voltage, 0.0);
  // Coulomb friction alone costs fc Rm/(Kg Km) = 8.4 V while the motor turns.
  gen.sample(0.5, s);
  EXPECT_GT(s.x.voltage, p.fc * p.Rm / (p.Kg * p.Km));
}

}  // namespace
}  // namespace flatarm
