// Bad input through the library API (float and double): every refusal is the documented
// status code, names the field where there is one, and leaves the generator as it was.

#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "flatarm/flatarm.hpp"
#include "flatarm_test.hpp"

namespace {

using namespace flatarm;

template <class S>
class BadInputApi : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(BadInputApi, Scalars);

template <class S>
Generator<S> planned() {
  Generator<S> g;
  EXPECT_TRUE(g.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  return g;
}

/// The generator still answers exactly as the paper's move planned before.
template <class S>
void expect_unchanged(const Generator<S>& g) {
  const Generator<S> ref = planned<S>();
  EXPECT_EQ(std::memcmp(&g.polynomial().coefficients(), &ref.polynomial().coefficients(),
                        sizeof(ref.polynomial().coefficients())),
            0);
  Sample<S> a{}, b{};
  g.sample(S(0.3), a);
  ref.sample(S(0.3), b);
  EXPECT_EQ(a.x.voltage, b.x.voltage);
}

TYPED_TEST(BadInputApi, EveryRuleViolationNamesItsField) {
  using S = TypeParam;
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  struct Bad {
    Field field;
    S value;
    Result error;
  };
  const Bad bad[] = {
      {Field::m, S(-0.4), Result::ParameterNotPositive},
      {Field::Ks, S(0), Result::ParameterNotPositive},
      {Field::h, inf, Result::ParameterNotFinite},
      {Field::Km, nan, Result::ParameterNotFinite},
      {Field::Kg, S(-0.0), Result::ParameterNotPositive},
      {Field::Jh, -inf, Result::ParameterNotFinite},
      {Field::JL, S(-1e-30), Result::ParameterNotPositive},
      {Field::Rm, S(0), Result::ParameterNotPositive},
      {Field::b, S(-1e-9), Result::ParameterNegative},
      {Field::fc, nan, Result::ParameterNotFinite},
      {Field::g, -inf, Result::ParameterNotFinite},
      {Field::eta_g, S(1.0001), Result::ParameterNotEfficiency},
      {Field::eta_m, S(0), Result::ParameterNotEfficiency},
  };
  for (const auto& c : bad) {
    SCOPED_TRACE(field_name(c.field));
    auto p = Parameters<S>::table1();
    field_ref(p, c.field) = c.value;
    Generator<S> g = planned<S>();
    const Status st = g.plan_rest_to_rest(p, S(0), S(0.06), S(0), S(1));
    EXPECT_EQ(st.result, c.error);
    EXPECT_EQ(st.field, c.field);
    EXPECT_TRUE(is_parameter_error(st.result));
    EXPECT_FALSE(st.ok());
    expect_unchanged(g);
  }
  // The amplifier's limits are not the generator's input; they are validated with the limits.
  for (const auto& c : {Bad{Field::vmax, S(0), Result::ParameterNotPositive},
                        Bad{Field::imax, S(-3), Result::ParameterNotPositive}}) {
    ParameterSet<S> set{};
    field_ref(set, c.field) = c.value;
    const Status st = validate(set);
    EXPECT_EQ(st.result, c.error);
    EXPECT_EQ(st.field, c.field);
  }
}

TYPED_TEST(BadInputApi, BadTimesAndBoundaries) {
  using S = TypeParam;
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  const auto p = Parameters<S>::table1();
  struct Bad {
    const char* what;
    S y2, t1, t2;
    Result want;
  };
  const Bad bad[] = {
      {"t1 NaN", S(0.06), nan, S(1), Result::NonFiniteTime},
      {"t2 inf", S(0.06), S(0), inf, Result::NonFiniteTime},
      {"t1 -inf", S(0.06), -inf, S(1), Result::NonFiniteTime},
      {"t2 == t1", S(0.06), S(1), S(1), Result::EmptyInterval},
      {"t2 < t1", S(0.06), S(2), S(1), Result::EmptyInterval},
      {"y2 NaN", nan, S(0), S(1), Result::NonFiniteBoundary},
      {"y2 inf", inf, S(0), S(1), Result::NonFiniteBoundary},
      {"t2 - t1 overflows", S(0.06), -std::numeric_limits<S>::max(), std::numeric_limits<S>::max(),
       Result::EmptyInterval},
  };
  for (const auto& c : bad) {
    SCOPED_TRACE(c.what);
    Generator<S> g = planned<S>();
    EXPECT_EQ(g.plan_rest_to_rest(p, S(0), c.y2, c.t1, c.t2).result, c.want);
    expect_unchanged(g);
  }
}

TYPED_TEST(BadInputApi, DerivativeThatOverflowsAfterScalingIsRefused) {
  using S = TypeParam;
  // y'''' = 1e30 (float) / 1e300 (double) over a long move: T^4 y'''' is not representable, and the
  // Status says it is the polynomial (every input is finite).
  typename Generator<S>::Boundary from{}, to{};
  from[4] = std::is_same_v<S, float> ? S(1e30) : S(1e300);
  Generator<S> g = planned<S>();
  EXPECT_EQ(g.plan(Parameters<S>::table1(), from, to, S(0), S(1e3)).result, Result::PolynomialOutOfRange);
  expect_unchanged(g);
}

TYPED_TEST(BadInputApi, NonFiniteSampleTimeIsFlagged) {
  using S = TypeParam;
  const Generator<S> g = planned<S>();
  Sample<S> s{};
  EXPECT_EQ(g.sample(std::numeric_limits<S>::quiet_NaN(), s), Phase::InvalidTime);
  EXPECT_EQ(s.phase, Phase::InvalidTime);
  EXPECT_EQ(s.y, g.polynomial().start_jet());
  EXPECT_EQ(g.sample(-std::numeric_limits<S>::infinity(), s), Phase::InvalidTime);
}

}  // namespace
