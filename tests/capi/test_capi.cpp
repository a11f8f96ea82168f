// The C API (include/flatarm/c/flatarm.h): the same numbers as flatarm::Generator, bit for bit,
// for float and double; bad input rejected with the C++ codes; no allocation.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "alloc_counter.hpp"
#include "flatarm/c/flatarm.h"
#include "flatarm/generator.hpp"
#include "flatarm_test.hpp"

namespace flatarm {
namespace {

// The C names of one scalar, so that the tests are written once.
template <class S>
struct C;
template <>
struct C<float> {
  using Gen = flatarm_generator_f;
  using Params = flatarm_params_f;
  using Values = flatarm_values_f;
  static constexpr auto params_default = flatarm_params_default_f;
  static constexpr auto validate = flatarm_params_validate_f;
  static constexpr auto init = flatarm_generator_init_f;
  static constexpr auto plan = flatarm_plan_f;
  static constexpr auto rest_to_rest = flatarm_plan_rest_to_rest_f;
  static constexpr auto sample = flatarm_sample_f;
};
template <>
struct C<double> {
  using Gen = flatarm_generator_d;
  using Params = flatarm_params_d;
  using Values = flatarm_values_d;
  static constexpr auto params_default = flatarm_params_default_d;
  static constexpr auto validate = flatarm_params_validate_d;
  static constexpr auto init = flatarm_generator_init_d;
  static constexpr auto plan = flatarm_plan_d;
  static constexpr auto rest_to_rest = flatarm_plan_rest_to_rest_d;
  static constexpr auto sample = flatarm_sample_d;
};

// The C struct's member for a field, by the same order as flatarm::Field.
template <class P>
auto& member(P& p, Field f) {
  switch (f) {
    case Field::m: return p.m;
    case Field::Ks: return p.Ks;
    case Field::h: return p.h;
    case Field::Km: return p.Km;
    case Field::Kg: return p.Kg;
    case Field::Jh: return p.Jh;
    case Field::JL: return p.JL;
    case Field::Rm: return p.Rm;
    case Field::b: return p.b;
    case Field::fc: return p.fc;
    case Field::g: return p.g;
    case Field::eta_g: return p.eta_g;
    case Field::eta_m: return p.eta_m;
    case Field::vmax: return p.vmax;
    case Field::imax: return p.imax;
    case Field::none: break;
  }
  ADD_FAILURE() << "no member for field none";
  return p.m;
}

template <class S>
auto bits(S v) {
  using U = std::conditional_t<sizeof(S) == 4, std::uint32_t, std::uint64_t>;
  U u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// Every value of a C sample equals the C++ sample's, bit for bit.
template <class S>
void expect_same(const typename C<S>::Values& c, const Sample<S>& s) {
  EXPECT_EQ(bits(c.t), bits(s.t));
  for (int r = 0; r < FLATARM_JET_SIZE; ++r) EXPECT_EQ(bits(c.y[r]), bits(s.y[r])) << "y" << r;
  EXPECT_EQ(bits(c.theta), bits(s.x.theta));
  EXPECT_EQ(bits(c.theta_dot), bits(s.x.theta_dot));
  EXPECT_EQ(bits(c.alpha), bits(s.x.alpha));
  EXPECT_EQ(bits(c.alpha_dot), bits(s.x.alpha_dot));
  EXPECT_EQ(bits(c.theta_ddot), bits(s.x.theta_ddot));
  EXPECT_EQ(bits(c.alpha_ddot), bits(s.x.alpha_ddot));
  EXPECT_EQ(bits(c.torque), bits(s.x.torque));
  EXPECT_EQ(bits(c.current), bits(s.x.current));
  EXPECT_EQ(bits(c.voltage), bits(s.x.voltage));
  EXPECT_EQ(static_cast<int>(c.phase), static_cast<int>(s.phase));
}

// Two C samples are equal member by member (memcmp would read the padding after phase).
template <class V>
void expect_same_values(const V& a, const V& b) {
  EXPECT_EQ(bits(a.t), bits(b.t));
  for (int r = 0; r < FLATARM_JET_SIZE; ++r) EXPECT_EQ(bits(a.y[r]), bits(b.y[r]));
  for (auto m : {&V::theta, &V::theta_dot, &V::alpha, &V::alpha_dot, &V::theta_ddot, &V::alpha_ddot,
                 &V::torque, &V::current, &V::voltage})
    EXPECT_EQ(bits(a.*m), bits(b.*m));
  EXPECT_EQ(a.phase, b.phase);
}

template <class S>
class CApiTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CApiTest, Scalars);

TYPED_TEST(CApiTest, DefaultParametersAreTable1) {
  using S = TypeParam;
  typename C<S>::Params p;
  std::memset(&p, 0xff, sizeof p);
  C<S>::params_default(&p);
  const ParameterSet<S> t{};  // Table 1 and the amplifier
  for (const auto& info : kFields)
    EXPECT_EQ(bits(member(p, info.field)), bits(field_value(t, info.field))) << info.name;
  flatarm_param_check bad{FLATARM_FIELD_M, FLATARM_PARAM_NOT_FINITE};
  EXPECT_EQ(C<S>::validate(&p, &bad), FLATARM_OK);
  EXPECT_EQ(bad.field, FLATARM_FIELD_NONE);
  EXPECT_EQ(bad.error, FLATARM_PARAM_OK);
}

TYPED_TEST(CApiTest, PapersMoveGivesTheGeneratorsNumbers) {
  using S = TypeParam;
  typename C<S>::Gen cg;
  typename C<S>::Params cp;
  C<S>::params_default(&cp);
  C<S>::init(&cg);
  ASSERT_EQ(C<S>::rest_to_rest(&cg, &cp, S(0), S(0.06), S(0), S(1), nullptr), FLATARM_OK);
  Generator<S> gen;
  ASSERT_TRUE(gen.plan_rest_to_rest(Parameters<S>::table1(), S(0), S(0.06), S(0), S(1)).ok());
  typename C<S>::Values v;
  Sample<S> s;
  for (int k = -20; k <= 1020; ++k) {
    const S t = S(k) * S(1e-3);
    const flatarm_phase phase = C<S>::sample(&cg, t, &v);
    gen.sample(t, s);
    EXPECT_EQ(phase, v.phase);
    expect_same<S>(v, s);
  }
  // The phases outside the interval, and a non-finite time.
  EXPECT_EQ(C<S>::sample(&cg, S(-1), &v), FLATARM_PHASE_BEFORE);
  EXPECT_EQ(C<S>::sample(&cg, S(0.5), &v), FLATARM_PHASE_MOVING);
  EXPECT_NEAR_REL(v.y[0], S(0.03), test::Tol<S>::ulp4);
  EXPECT_EQ(C<S>::sample(&cg, S(2), &v), FLATARM_PHASE_AFTER);
  EXPECT_EQ(v.y[0], S(0.06));
  EXPECT_EQ(C<S>::sample(&cg, std::numeric_limits<S>::quiet_NaN(), &v), FLATARM_PHASE_INVALID_TIME);
}

TYPED_TEST(CApiTest, GeneralBoundariesGiveTheGeneratorsNumbers) {
  using S = TypeParam;
  const S from[FLATARM_BOUNDARY_SIZE] = {S(0.1), S(0.2), S(-0.3), S(0.4), S(0)};
  const S to[FLATARM_BOUNDARY_SIZE] = {S(1), S(0), S(0.5), S(0), S(-2)};
  typename C<S>::Gen cg;
  typename C<S>::Params cp;
  C<S>::params_default(&cp);
  cp.fc = S(0.5);
  cp.eta_g = S(0.9);
  C<S>::init(&cg);
  ASSERT_EQ(C<S>::plan(&cg, &cp, from, to, S(0.5), S(2.5), nullptr), FLATARM_OK);
  Parameters<S> p = Parameters<S>::table1();
  p.fc = S(0.5);
  p.eta_g = S(0.9);
  Generator<S> gen;
  BoundaryJet<S, 4> a{}, b{};
  for (int r = 0; r < FLATARM_BOUNDARY_SIZE; ++r) {
    a[r] = from[r];
    b[r] = to[r];
  }
  ASSERT_TRUE(gen.plan(p, a, b, S(0.5), S(2.5)).ok());
  typename C<S>::Values v;
  Sample<S> s;
  for (int k = 0; k <= 300; ++k) {
    const S t = S(k) * S(0.01);
    C<S>::sample(&cg, t, &v);
    gen.sample(t, s);
    expect_same<S>(v, s);
  }
}

TYPED_TEST(CApiTest, InvalidParametersAreNamedAndLeaveThePlanUnchanged) {
  using S = TypeParam;
  typename C<S>::Gen cg;
  typename C<S>::Params good;
  C<S>::params_default(&good);
  C<S>::init(&cg);
  ASSERT_EQ(C<S>::rest_to_rest(&cg, &good, S(0), S(0.06), S(0), S(1), nullptr), FLATARM_OK);
  typename C<S>::Values before, after;
  C<S>::sample(&cg, S(0.3), &before);
  for (const auto& info : kFields) {
    // NaN is rejected everywhere; so is each rule's first bad value.
    struct Case {
      S value;
      flatarm_param_error error;
    };
    std::vector<Case> cases{{std::numeric_limits<S>::quiet_NaN(), FLATARM_PARAM_NOT_FINITE},
                            {std::numeric_limits<S>::infinity(), FLATARM_PARAM_NOT_FINITE}};
    if (info.rule == Rule::Positive) cases.push_back({S(0), FLATARM_PARAM_NOT_POSITIVE});
    if (info.rule == Rule::NonNegative) cases.push_back({S(-1e-3), FLATARM_PARAM_NEGATIVE});
    if (info.rule == Rule::Efficiency) cases.push_back({S(1.5), FLATARM_PARAM_NOT_EFFICIENCY});
    for (const Case& c : cases) {
      typename C<S>::Params p = good;
      member(p, info.field) = c.value;
      flatarm_param_check bad{};
      EXPECT_EQ(C<S>::validate(&p, &bad), FLATARM_INVALID_PARAMETER) << info.name;
      EXPECT_EQ(bad.field, static_cast<flatarm_field>(info.field)) << info.name;
      EXPECT_EQ(bad.error, c.error) << info.name;
      bad = {};
      EXPECT_EQ(C<S>::rest_to_rest(&cg, &p, S(0), S(1), S(0), S(2), &bad), FLATARM_INVALID_PARAMETER)
          << info.name;
      EXPECT_EQ(bad.field, static_cast<flatarm_field>(info.field)) << info.name;
      EXPECT_EQ(bad.error, c.error) << info.name;
      EXPECT_STREQ(flatarm_field_name(bad.field), info.name);
    }
  }
  C<S>::sample(&cg, S(0.3), &after);
  expect_same_values(before, after);
}

TYPED_TEST(CApiTest, BadTimesBoundariesAndPointersAreRejected) {
  using S = TypeParam;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  const S inf = std::numeric_limits<S>::infinity();
  typename C<S>::Gen cg;
  typename C<S>::Params p;
  C<S>::params_default(&p);
  C<S>::init(&cg);
  ASSERT_EQ(C<S>::rest_to_rest(&cg, &p, S(0), S(0.06), S(0), S(1), nullptr), FLATARM_OK);
  typename C<S>::Values before, after;
  C<S>::sample(&cg, S(0.7), &before);

  EXPECT_EQ(C<S>::rest_to_rest(&cg, &p, S(0), S(1), S(1), S(1), nullptr), FLATARM_EMPTY_INTERVAL);
  EXPECT_EQ(C<S>::rest_to_rest(&cg, &p, S(0), S(1), S(2), S(1), nullptr), FLATARM_EMPTY_INTERVAL);
  EXPECT_EQ(C<S>::rest_to_rest(&cg, &p, S(0), S(1), nan, S(1), nullptr), FLATARM_NONFINITE_TIME);
  EXPECT_EQ(C<S>::rest_to_rest(&cg, &p, S(0), S(1), S(0), inf, nullptr), FLATARM_NONFINITE_TIME);
  EXPECT_EQ(C<S>::rest_to_rest(&cg, &p, nan, S(1), S(0), S(1), nullptr), FLATARM_NONFINITE_BOUNDARY);
  for (int r = 0; r < FLATARM_BOUNDARY_SIZE; ++r) {
    S from[FLATARM_BOUNDARY_SIZE] = {};
    S to[FLATARM_BOUNDARY_SIZE] = {S(1)};
    to[r] = inf;
    flatarm_param_check bad{FLATARM_FIELD_M, FLATARM_PARAM_NEGATIVE};
    EXPECT_EQ(C<S>::plan(&cg, &p, from, to, S(0), S(1), &bad), FLATARM_NONFINITE_BOUNDARY) << r;
    EXPECT_EQ(bad.field, FLATARM_FIELD_NONE);  // not a parameter problem
    EXPECT_EQ(bad.error, FLATARM_PARAM_OK);
  }
  const S zero[FLATARM_BOUNDARY_SIZE] = {};
  EXPECT_EQ(C<S>::plan(nullptr, &p, zero, zero, S(0), S(1), nullptr), FLATARM_NULL_ARGUMENT);
  EXPECT_EQ(C<S>::plan(&cg, nullptr, zero, zero, S(0), S(1), nullptr), FLATARM_NULL_ARGUMENT);
  EXPECT_EQ(C<S>::plan(&cg, &p, nullptr, zero, S(0), S(1), nullptr), FLATARM_NULL_ARGUMENT);
  EXPECT_EQ(C<S>::plan(&cg, &p, zero, nullptr, S(0), S(1), nullptr), FLATARM_NULL_ARGUMENT);
  EXPECT_EQ(C<S>::rest_to_rest(nullptr, &p, S(0), S(1), S(0), S(1), nullptr), FLATARM_NULL_ARGUMENT);
  EXPECT_EQ(C<S>::validate(nullptr, nullptr), FLATARM_NULL_ARGUMENT);
  C<S>::params_default(nullptr);  // ignored, not a crash
  C<S>::init(nullptr);

  C<S>::sample(&cg, S(0.7), &after);
  expect_same_values(before, after);
}

TYPED_TEST(CApiTest, PlanAndSampleNeverAllocate) {
  using S = TypeParam;
  typename C<S>::Gen cg;
  typename C<S>::Params p;
  typename C<S>::Values v;
  const long before = test::allocations();
  C<S>::params_default(&p);
  C<S>::init(&cg);
  S sum = 0;
  for (int i = 0; i < 20; ++i) {
    (void)C<S>::rest_to_rest(&cg, &p, S(0), S(0.06 * i), S(0), S(1 + i % 3), nullptr);
    for (int k = -10; k < 1100; k += 7) {
      C<S>::sample(&cg, S(k) / S(1000), &v);
      sum += v.voltage;
    }
  }
  EXPECT_EQ(test::allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(CApi, CodesHaveTheCppText) {
  EXPECT_STREQ(flatarm_result_name(FLATARM_OK), describe(Result::Ok));
  EXPECT_STREQ(flatarm_result_name(FLATARM_EMPTY_INTERVAL), describe(Result::EmptyInterval));
  EXPECT_STREQ(flatarm_result_name(FLATARM_NULL_ARGUMENT), "null argument");
  EXPECT_STREQ(flatarm_param_error_name(FLATARM_PARAM_NOT_EFFICIENCY),
               describe(Result::ParameterNotEfficiency));
  EXPECT_STREQ(flatarm_field_name(FLATARM_FIELD_ETA_M), "eta_m");
  EXPECT_STREQ(flatarm_field_name(FLATARM_FIELD_NONE), "none");
}

}  // namespace
}  // namespace flatarm
